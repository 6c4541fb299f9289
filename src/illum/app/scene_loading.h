// SPDX-License-Identifier: Apache-2.0
#pragma once

// Loading the scene a command names, with its overrides, reporting errors with exit codes.

#include <optional>

#include "illum/app/render_flags.h"
#include "illum/io/animated_scene.h"
#include "illum/scene/scene_description.h"

namespace illum::app {

/// The scene `flags` name (the embedded figure when none), overrides applied, with its keys
/// (docs/animation.md). On error prints the
/// diagnostic and sets `exitCode` (1 bad file, 2 bad override).
std::optional<AnimatedScene> loadAnimatedScene(const SceneFlags& flags, const char* command,
                                               int& exitCode, std::string* message = nullptr);

/// The scene description at `--time` (0 without it), as loadAnimatedScene reports errors; a
/// time outside the animation is a usage error (2).
std::optional<SceneDescription> loadScene(const SceneFlags& flags, const char* command,
                                          int& exitCode);

/// The scene loaded from `flags` at `time`, or nullopt with the error printed and `exitCode`
/// set as loadAnimatedScene sets it (2 for a time outside the animation); `warn`: prints what
/// loading approximated or ignored. With `message`, an error's message goes there instead of
/// to standard error (illum-mpi's ranks other than 0).
std::optional<SceneDescription> sceneAt(const AnimatedScene& scene, const SceneFlags& flags,
                                        double time, const char* command, int& exitCode, bool warn,
                                        std::string* message = nullptr);

}  // namespace illum::app
