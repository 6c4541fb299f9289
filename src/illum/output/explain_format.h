// SPDX-License-Identifier: Apache-2.0
#pragma once

// A pixel's explanation as `illum explain` prints it: text in the lecture's notation with the
// numbers substituted, or JSON. Shared by the command line, the library API and the viewer.

#include <string>

#include <nlohmann/json.hpp>

#include "illum/render/explain.h"

namespace illum {

/// The text `illum explain` prints.
std::string explanationText(const SceneDescription& scene, const PixelExplanation& e);
/// The JSON `illum explain --json` prints.
nlohmann::json explanationJson(const SceneDescription& scene, const PixelExplanation& e);

}  // namespace illum
