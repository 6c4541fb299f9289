// SPDX-License-Identifier: Apache-2.0
#pragma once

// `illum serve`: the interactive viewer in the browser (docs/serve.md).

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace illum::app {

struct ServeFlags {
    std::string scene;  ///< empty: the lecture's sphere grid; or an .obj
    std::vector<std::string> overrides;
    std::string host = "127.0.0.1";
    int port = 8080;
    int maxSize = 4096;
    std::string lang;  ///< --lang: the page's language where its address names none
};

CLI::App* addServeCommand(CLI::App& app, ServeFlags& flags);
int runServe(const ServeFlags& flags);

}  // namespace illum::app
