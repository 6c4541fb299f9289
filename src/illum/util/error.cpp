// SPDX-License-Identifier: Apache-2.0
#include "illum/util/error.h"

#include <fmt/format.h>

namespace illum {

std::string toString(const SourceLocation& location) {
    if (location.line <= 0) return location.file;
    if (location.column <= 0) return fmt::format("{}:{}", location.file, location.line);
    return fmt::format("{}:{}:{}", location.file, location.line, location.column);
}

namespace {
std::string formatDiagnostic(const SourceLocation& location, const std::string& message) {
    if (location.file.empty()) return "error: " + message;
    return fmt::format("{}: error: {}", toString(location), message);
}
}  // namespace

std::string toString(const Warning& warning) {
    if (warning.where.file.empty()) return "warning: " + warning.message;
    return fmt::format("{}: warning: {}", toString(warning.where), warning.message);
}

Error::Error(std::string message)
    : std::runtime_error("error: " + message), message_(std::move(message)) {}

Error::Error(SourceLocation location, std::string message)
    : std::runtime_error(formatDiagnostic(location, message)),
      location_(std::move(location)),
      message_(std::move(message)) {}

}  // namespace illum
