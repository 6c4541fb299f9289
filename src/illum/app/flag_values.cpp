// SPDX-License-Identifier: Apache-2.0
#include "illum/app/flag_values.h"

#include <charconv>
#include <cmath>
#include <vector>

#include <fmt/format.h>

namespace illum::app {

namespace {

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t end = text.find(separator, start);
        parts.push_back(text.substr(start, end == std::string_view::npos ? end : end - start));
        if (end == std::string_view::npos) return parts;
        start = end + 1;
    }
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

}  // namespace

double parseNumber(std::string_view text, const std::string& flag) {
    const std::string_view t = trim(text);
    std::string_view digits = t;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size())
        throw FlagError{flag, fmt::format("'{}' is not a number", t)};
    if (!std::isfinite(value)) throw FlagError{flag, fmt::format("'{}' is not finite", t)};
    return value;
}

Vec3 parseVec3(std::string_view text, const std::string& flag) {
    const auto parts = split(text, ',');
    if (parts.size() != 3) throw FlagError{flag, fmt::format("expected X,Y,Z, got '{}'", text)};
    return {parseNumber(parts[0], flag), parseNumber(parts[1], flag), parseNumber(parts[2], flag)};
}

Rgb parseRgb(std::string_view text, const std::string& flag) {
    const auto parts = split(text, ',');
    if (parts.size() == 1) return Rgb(parseNumber(parts[0], flag));
    if (parts.size() != 3)
        throw FlagError{flag, fmt::format("expected a number or R,G,B, got '{}'", text)};
    return {parseNumber(parts[0], flag), parseNumber(parts[1], flag), parseNumber(parts[2], flag)};
}

std::pair<Vec3, Vec3> parseVec3Range(std::string_view text, const std::string& flag) {
    const auto ends = split(text, ':');
    if (ends.size() != 2)
        throw FlagError{flag, fmt::format("expected X0,Y0,Z0:X1,Y1,Z1, got '{}'", text)};
    return {parseVec3(ends[0], flag), parseVec3(ends[1], flag)};
}

CLI::Option* addLangFlag(CLI::App& cmd, std::string& lang) {
    return cmd
        .add_option("--lang", lang,
                    "Language of the text: en or pt (European Portuguese); default from "
                    "LANGUAGE, LC_ALL, LC_MESSAGES or LANG, else en")
        ->check(CLI::IsMember(namesOf<i18n::Lang>()));
}

i18n::Lang langOf(const std::string& lang) {
    if (lang.empty()) return i18n::langFromEnvironment();
    return enumFromName<i18n::Lang>(lang).value_or(i18n::Lang::en);  // checked by the flag
}

}  // namespace illum::app
