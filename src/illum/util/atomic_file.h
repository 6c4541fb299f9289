// SPDX-License-Identifier: Apache-2.0
#pragma once

// Writing a file so that a crash or an error never leaves half of it under its name.

#include <string>

namespace illum {

/// A temporary file beside `path` (".NAME.tmp-PID"), removed unless commit() renames it onto
/// `path`.
class AtomicFile {
  public:
    explicit AtomicFile(const std::string& path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    /// Where to write the contents.
    const std::string& temp() const { return temp_; }
    /// Moves the temporary file onto the target; throws Error at the target.
    void commit();

  private:
    std::string target_;
    std::string temp_;
    bool committed_ = false;
};

/// Writes `data` to `path` atomically; throws Error.
void writeFileAtomically(const std::string& path, const std::string& data);

}  // namespace illum
