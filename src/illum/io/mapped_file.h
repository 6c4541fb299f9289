// SPDX-License-Identifier: Apache-2.0
#pragma once

// A file mapped read-only into memory (an internal header of the io layer): how the OBJ
// reader reads its file, in place and in parallel, without copying it. Whole files read as
// text are util/file_text.h's readFileText.

#include <cstddef>
#include <string>

namespace illum {

/// The file at a path, mapped read-only for the object's lifetime.
class MappedFile {
  public:
    /// Throws Error("path: cannot open the OBJ file: ..." / "not a regular file" / "cannot map
    /// the OBJ file").
    explicit MappedFile(const std::string& path);
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    /// The file's bytes; nullptr for an empty file.
    const char* data() const { return data_; }
    std::size_t size() const { return size_; }

  private:
    int fd_ = -1;
    const char* data_ = nullptr;
    std::size_t size_ = 0;
};

/// Maps the whole pages inside [begin, end) of a mapping at once, before they are read: one
/// request instead of a page fault every few pages (Linux; elsewhere nothing).
void mapPagesNow(const char* begin, const char* end);

/// Gives the whole pages inside [begin, end) of a mapping back to the page cache: text
/// already parsed need not stay resident; reading it again reads the file.
void releasePages(const char* begin, const char* end);

}  // namespace illum
