// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <CLI/CLI.hpp>

namespace illum::app {

/// What every program's command line has: --version, and exactly one command.
void addProgramFlags(CLI::App& app);

/// The `illum` command line; returns the process exit code (docs/cli.md).
int run(int argc, char** argv);

}  // namespace illum::app
