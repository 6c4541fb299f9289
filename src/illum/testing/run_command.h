// SPDX-License-Identifier: Apache-2.0
#pragma once

// Test helper: runs a command line through the shell and captures its output and exit code.

#include <string>

namespace illum::testing {

struct CommandResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};

/// Runs `command` with /bin/sh, stdout and stderr captured separately.
CommandResult runCommand(const std::string& command);

/// The `illum` CLI under test, followed by `args`.
CommandResult runIllum(const std::string& args);

}  // namespace illum::testing
