// SPDX-License-Identifier: Apache-2.0
#include "illum/testing/run_command.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace illum::testing {

namespace {
std::string slurp(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}
}  // namespace

CommandResult runCommand(const std::string& command) {
    const auto dir = std::filesystem::temp_directory_path();
    const std::string stem =
        "illum-test-" + std::to_string(::getpid()) + "-" + std::to_string(std::rand());
    const auto outPath = dir / (stem + ".out");
    const auto errPath = dir / (stem + ".err");
    const std::string full =
        command + " >" + outPath.string() + " 2>" + errPath.string() + " </dev/null";
    const int status = std::system(full.c_str());
    CommandResult result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    result.out = slurp(outPath);
    result.err = slurp(errPath);
    std::filesystem::remove(outPath);
    std::filesystem::remove(errPath);
    return result;
}

CommandResult runIllum(const std::string& args) {
    return runCommand(std::string(ILLUM_CLI_PATH) + " " + args);
}

}  // namespace illum::testing
