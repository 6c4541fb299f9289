// SPDX-License-Identifier: Apache-2.0
#include "illum/util/huge_pages.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace illum {

namespace {

// [p, p + bytes) shrunk to whole units of `unit` bytes: (first, length), length 0 if none.
std::pair<std::uintptr_t, std::uintptr_t> inside(const void* p, std::size_t bytes,
                                                 std::uintptr_t unit) {
    const auto begin = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t first = (begin + unit - 1) / unit * unit;
    const std::uintptr_t last = (begin + bytes) / unit * unit;
    return {first, last > first ? last - first : 0};
}

}  // namespace

void prepareForWriting(void* p, std::size_t bytes) {
#if defined(__linux__)
    // Requests only: a kernel without one refuses it, and the pages fault in as usual.
    constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
    if (const auto [first, length] = inside(p, bytes, kHuge); length > 0)
        (void)::madvise(reinterpret_cast<void*>(first), length, MADV_HUGEPAGE);
#if defined(MADV_POPULATE_WRITE)
    static const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    if (const auto [first, length] = inside(p, bytes, page); length > 0)
        (void)::madvise(reinterpret_cast<void*>(first), length, MADV_POPULATE_WRITE);
#endif
#else
    (void)p;
    (void)bytes;
#endif
}

}  // namespace illum
