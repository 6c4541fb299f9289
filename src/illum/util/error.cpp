#include "illum/util/error.h"

#include <fmt/format.h>

namespace illum {

std::string toString(const SourceLocation& location) {
    if (location.line <= 0) return location.file;
    return fmt::format("{}:{}:{}", location.file, location.line, location.column);
}

namespace {
std::string formatDiagnostic(const SourceLocation& location, const std::string& message) {
    if (location.file.empty()) return "error: " + message;
    return fmt::format("{}: error: {}", toString(location), message);
}
}  // namespace

Error::Error(std::string message)
    : std::runtime_error("error: " + message), message_(std::move(message)) {}

Error::Error(SourceLocation location, std::string message)
    : std::runtime_error(formatDiagnostic(location, message)),
      location_(std::move(location)),
      message_(std::move(message)) {}

}  // namespace illum
