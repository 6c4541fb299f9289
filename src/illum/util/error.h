// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdexcept>
#include <string>

namespace illum {

/// A position in a source file: 1-based line and column; line 0 means "no position".
struct SourceLocation {
    std::string file;
    int line = 0;
    int column = 0;
};

/// The one error type the library throws. what() is the full diagnostic,
/// "file:line:col: error: message" when a location is known, else "error: message".
class Error : public std::runtime_error {
  public:
    explicit Error(std::string message);
    Error(SourceLocation location, std::string message);

    /// The message without the location prefix.
    const std::string& message() const { return message_; }
    const SourceLocation& location() const { return location_; }

  private:
    SourceLocation location_;
    std::string message_;
};

/// A warning about an input file: what was approximated or ignored, and where.
struct Warning {
    SourceLocation where;
    std::string message;
};

/// "file:line: warning: message" (the column where one is known).
std::string toString(const Warning& warning);

/// "file:line:col" (or "file" alone when the line is unknown).
std::string toString(const SourceLocation& location);

}  // namespace illum
