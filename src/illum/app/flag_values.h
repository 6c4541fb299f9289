// SPDX-License-Identifier: Apache-2.0
#pragma once

// Values written on the command line: "X,Y,Z", a scalar or "R,G,B", "A:B" ranges.

#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

#include "illum/i18n/catalog.h"
#include "illum/math/vec.h"

namespace illum::app {

/// A usage error: `flag` is the flag as typed ("--normal"), `what` says what is wrong.
struct FlagError {
    std::string flag;
    std::string what;
};

/// A finite number; throws FlagError.
double parseNumber(std::string_view text, const std::string& flag);
/// "X,Y,Z"; throws FlagError.
Vec3 parseVec3(std::string_view text, const std::string& flag);
/// "S" (every channel) or "R,G,B"; throws FlagError.
Rgb parseRgb(std::string_view text, const std::string& flag);
/// "X0,Y0,Z0:X1,Y1,Z1"; throws FlagError.
std::pair<Vec3, Vec3> parseVec3Range(std::string_view text, const std::string& flag);

/// Adds `--lang en|pt` (the language of the text printed) to `cmd`, storing into `lang`.
CLI::Option* addLangFlag(CLI::App& cmd, std::string& lang);
/// The language `--lang` named, or where it was not given the environment's
/// (i18n::langFromEnvironment: LANGUAGE, LC_ALL, LC_MESSAGES, LANG; then English).
i18n::Lang langOf(const std::string& lang);

}  // namespace illum::app
