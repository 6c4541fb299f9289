// SPDX-License-Identifier: Apache-2.0
#pragma once

// Loading the scene a command names, with its overrides, reporting errors with exit codes.

#include <optional>

#include "illum/app/render_command.h"
#include "illum/scene/scene_description.h"

namespace illum::app {

/// The scene description `flags` name (the embedded figure when none), overrides applied.
/// On error prints the diagnostic and sets `exitCode` (1 bad file, 2 bad override).
std::optional<SceneDescription> loadScene(const SceneFlags& flags, const char* command,
                                          int& exitCode);

}  // namespace illum::app
