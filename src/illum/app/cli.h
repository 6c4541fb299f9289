// SPDX-License-Identifier: Apache-2.0
#pragma once

namespace illum::app {

/// The `illum` command line; returns the process exit code (docs/cli.md).
int run(int argc, char** argv);

}  // namespace illum::app
