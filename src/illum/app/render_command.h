// SPDX-License-Identifier: Apache-2.0
#pragma once

// `illum render`: a scene file (or the embedded sphere grid) to an image.

#include <CLI/CLI.hpp>

#include "illum/app/render_flags.h"

namespace illum::app {

/// Adds --set, --width, --height, --samples and the positional scene to `cmd`.
void addSceneFlags(CLI::App& cmd, SceneFlags& flags);
/// Adds --time T (an animated scene's instant) to `cmd`.
void addTimeFlag(CLI::App& cmd, SceneFlags& flags);

CLI::App* addRenderCommand(CLI::App& app, RenderFlags& flags);
int runRender(const RenderFlags& flags);

}  // namespace illum::app
