// SPDX-License-Identifier: Apache-2.0
#pragma once

// `illum explain`: why one pixel has its colour, every term with its numbers.

#include <CLI/CLI.hpp>

#include "illum/app/render_command.h"

namespace illum::app {

struct ExplainFlags {
    SceneFlags scene;
    std::string pixel;  ///< "X,Y"
    bool json = false;
    std::string lang;  ///< --lang: "en", "pt" or "" (the environment's)
};

CLI::App* addExplainCommand(CLI::App& app, ExplainFlags& flags);
int runExplain(const ExplainFlags& flags);

}  // namespace illum::app
