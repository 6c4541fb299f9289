// SPDX-License-Identifier: Apache-2.0
#pragma once

// A pixel's explanation as `illum explain` prints it: text in the lecture's notation with the
// numbers substituted, or JSON. Shared by the command line, the library API and the viewer.

#include <string>

#include <nlohmann/json.hpp>

#include "illum/i18n/catalog.h"
#include "illum/render/explain.h"

namespace illum {

/// The text `illum explain` prints, in `lang` (the notation is the lecture's in both).
std::string explanationText(const SceneDescription& scene, const PixelExplanation& e,
                            i18n::Lang lang = i18n::Lang::en);
/// The JSON `illum explain --json` prints.
nlohmann::json explanationJson(const SceneDescription& scene, const PixelExplanation& e);

}  // namespace illum
