// SPDX-License-Identifier: Apache-2.0
#include "illum/io/mapped_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

#include <fmt/format.h>

#include "illum/util/error.h"

namespace illum {

MappedFile::MappedFile(const std::string& path) {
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
    if (size_ > 0) {
        void* m = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd_, 0);
        if (m == MAP_FAILED) {
            ::close(fd_);
            throw Error(SourceLocation{path, 0, 0}, "cannot map the OBJ file");
        }
        data_ = static_cast<const char*>(m);
        ::madvise(m, size_, MADV_SEQUENTIAL);
    }
}

MappedFile::~MappedFile() {
    if (data_) ::munmap(const_cast<char*>(data_), size_);
    if (fd_ >= 0) ::close(fd_);
}

namespace {

// madvise(advice) over the whole pages inside [begin, end).
void advisePages(const char* begin, const char* end, int advice) {
    static const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    const auto first = reinterpret_cast<std::uintptr_t>(begin);
    const auto last = reinterpret_cast<std::uintptr_t>(end);
    const std::uintptr_t skip = (page - first % page) % page;
    if (last > first + skip) {
        const std::uintptr_t length = (last - first - skip) / page * page;
        if (length > 0) (void)::madvise(const_cast<char*>(begin) + skip, length, advice);
    }
}

}  // namespace

void mapPagesNow(const char* begin, const char* end) {
#if defined(MADV_POPULATE_READ)
    advisePages(begin, end, MADV_POPULATE_READ);  // refused before Linux 5.14: faults instead
#else
    (void)begin;
    (void)end;
#endif
}

void releasePages(const char* begin, const char* end) { advisePages(begin, end, MADV_DONTNEED); }

}  // namespace illum
