// SPDX-License-Identifier: Apache-2.0
#pragma once

// The scene as the page's controls need it (GET /api/scene). Internal to serve.

#include <nlohmann/json.hpp>

#include "illum/illum.h"

namespace illum::serve {

/// Every value of `scene` (the document's scene at `time` seconds) with the path `--set`
/// reaches it by; the choices the page offers, the animation, the objects' bounds and the
/// warnings (docs/serve.md).
nlohmann::json sceneJson(const SceneDocument& doc, const Scene& scene, double time);

}  // namespace illum::serve
