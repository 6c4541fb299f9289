// SPDX-License-Identifier: Apache-2.0
#pragma once

// Scene files (docs/scene-format.md): YAML into a validated SceneDescription, with
// `--set key.path=value` overrides applied to the tree first so that they are checked the same
// way. Every error is an Error with file:line:col; one caused by an override names it
// ("--set materials.shiny.n=-1:1:1: error: ...").

#include <string>
#include <vector>

#include "illum/scene/scene_description.h"

namespace illum {

/// Reads a scene file, applying `overrides` ("path=value") in order.
SceneDescription loadSceneFile(const std::string& path,
                               const std::vector<std::string>& overrides = {});
/// The same from text; `name` stands for the file in diagnostics.
SceneDescription loadSceneString(const std::string& text, const std::string& name,
                                 const std::vector<std::string>& overrides = {});

/// A scene from generated `defaults` (YAML text; `defaultsName` names it in diagnostics)
/// under an optional overlay file: the overlay's mappings win key by key, its other values
/// replace the defaults', and its `objects` are added after the defaults' objects.
SceneDescription loadSceneWithDefaults(const std::string& defaults, const std::string& defaultsName,
                                       const std::string& overlayPath,
                                       const std::vector<std::string>& overrides = {});

/// The scene as YAML text with `overrides` applied and relative file paths (meshes, textures)
/// made absolute: text that loads to the same scene from wherever it is saved (a viewer's
/// "download the scene"). Checks only the syntax and the overrides' paths; load the result to
/// validate it.
std::string exportSceneString(const std::string& text, const std::string& name,
                              const std::vector<std::string>& overrides = {});
std::string exportSceneFile(const std::string& path,
                            const std::vector<std::string>& overrides = {});
/// The same for loadSceneWithDefaults.
std::string exportSceneWithDefaults(const std::string& defaults, const std::string& defaultsName,
                                    const std::string& overlayPath,
                                    const std::vector<std::string>& overrides = {});

/// Why `path` ("materials.shiny.ks") names no place for a value in the scene YAML `text`, or
/// an empty string when it does: every mapping and numbered entry on its way must be in the
/// tree (a top-level section, such as `model`, may be absent: its keys are checked when it is
/// read), so that an override does not quietly add an unused material or light. The key
/// itself is checked by loading the scene with the override.
std::string overridePathProblem(const std::string& text, const std::string& path);

/// True when `error` was caused by an override (a usage error rather than a bad file).
bool isOverrideError(const Error& error);

/// The lecture's sphere grid (examples/lecture/phong-grid.yaml), embedded in the library.
const std::string& defaultSceneText();

}  // namespace illum
