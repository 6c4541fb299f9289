// SPDX-License-Identifier: Apache-2.0
#pragma once

// A model file read whole into memory (an internal header of the io layer): how the OBJ
// reader gets its text, which it then parses in place, in parallel. Read, not mapped: on a
// virtual machine every 4 KiB page of a mapping costs a fault on its first read, and copying
// the file into huge pages took less time in every measurement (bench/).
// Whole files read as text elsewhere are util/file_text.h's readFileText.

#include <cstddef>
#include <string>

#include "illum/util/huge_pages.h"

namespace illum {

/// The file at a path, open for the object's lifetime.
class FileBytes {
  public:
    /// Throws Error("path: cannot open the OBJ file: ..." / "not a regular file").
    explicit FileBytes(const std::string& path);
    ~FileBytes();
    FileBytes(const FileBytes&) = delete;
    FileBytes& operator=(const FileBytes&) = delete;

    std::size_t size() const { return size_; }
    /// All size() bytes, read into memory from `arena` in pieces read in parallel, followed by
    /// a NUL; throws Error("path: cannot read the OBJ file: ...", also when the memory cannot
    /// be had).
    const char* read(WriteOnceArena& arena) const;

  private:
    std::string path_;
    int fd_ = -1;
    std::size_t size_ = 0;
};

}  // namespace illum
