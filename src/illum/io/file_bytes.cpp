// SPDX-License-Identifier: Apache-2.0
#include "illum/io/file_bytes.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <new>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "illum/util/error.h"

namespace illum {

FileBytes::FileBytes(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0)
        throw Error(SourceLocation{path, 0, 0},
                    fmt::format("cannot open the OBJ file: {}", std::strerror(errno)));
    struct stat st {};
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd_);
        throw Error(SourceLocation{path, 0, 0}, "not a regular file");
    }
    size_ = static_cast<std::size_t>(st.st_size);
}

FileBytes::~FileBytes() { ::close(fd_); }

const char* FileBytes::read(WriteOnceArena& arena) const {
    char* out = nullptr;
    try {
        out = static_cast<char*>(arena.allocate(size_ + 1));
    } catch (const std::bad_alloc&) {
        throw Error(SourceLocation{path_, 0, 0},
                    fmt::format("cannot read the OBJ file: no memory for its {} bytes", size_));
    }
    out[size_] = '\0';
    // Pieces of 8 MiB, each read to its end (a read may return less than asked).
    constexpr std::size_t kPiece = std::size_t{8} << 20;
    const std::size_t pieces = (size_ + kPiece - 1) / kPiece;
    std::atomic<int> failure{0};
    tbb::parallel_for(std::size_t{0}, pieces, [&](std::size_t i) {
        const std::size_t first = i * kPiece, last = std::min(size_, first + kPiece);
        for (std::size_t at = first; at < last && failure.load() == 0;) {
            const ssize_t got = ::pread(fd_, out + at, last - at, static_cast<off_t>(at));
            if (got > 0) {
                at += static_cast<std::size_t>(got);
            } else if (got == 0) {
                failure = -1;  // shorter than its size: changed while read
            } else if (errno != EINTR) {
                failure = errno;
            }
        }
    });
    if (const int error = failure.load(); error != 0)
        throw Error(SourceLocation{path_, 0, 0},
                    fmt::format("cannot read the OBJ file: {}",
                                error < 0 ? "it became shorter while read" : std::strerror(error)));
    return out;
}

}  // namespace illum
