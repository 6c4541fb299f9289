// SPDX-License-Identifier: Apache-2.0
// The command line's big allocations on huge pages: `operator new` (the C++ standard's
// replaceable one) and `posix_memalign` (which Embree's builders use, through `_mm_malloc`,
// for their temporary arrays), for 4 MiB and more, take memory aligned to 2 MiB and asked
// for as transparent huge pages. Linked into the programs (`illum`, `illum-mpi`) only, never
// into libillum: a program that embeds the library keeps its own allocator.
//
// Why: on a virtual machine whose host maps each page (this project's 2-core one), the first
// touch of a 4 KiB page costs the host a fault, whether the process had the memory before or
// not, and a huge page costs one fault for 512 of them (far less again when the process had
// it before). glibc's own big blocks are neither aligned nor advised, and Debian's
// kernels grant huge pages only to memory advised for them ("madvise" mode): S2's one-shot
// render faulted 2,000 4 KiB pages of one 8 MB array of Embree's alone (measured in
// bench/). This is what glibc's `glibc.malloc.hugetlb=1` tunable does for
// big blocks, without asking every user for an environment variable.
//
// The memory stays glibc's: `memalign` gives it, `free` (and so the default `operator
// delete`) takes it back. Not built under the sanitizers, which replace these functions
// themselves.

#include "illum/app/big_allocations.h"

#if ILLUM_BIG_ALLOCATIONS

#include <malloc.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>

#include "illum/util/huge_pages.h"

namespace {

constexpr std::size_t kHugePage = illum::kHugePageBytes;

// `size` bytes at a 2 MiB boundary, rounded up to whole huge pages (the rest of the last one
// would be faulted with it anyway), advised as huge pages; null when there is no memory.
void* bigBlock(std::size_t size) {
    if (size > std::numeric_limits<std::size_t>::max() - kHugePage) return nullptr;
    const std::size_t length = illum::wholeHugePages(size);
    void* p = ::memalign(kHugePage, length);
    if (p != nullptr) illum::adviseHugePages(p, length);
    return p;
}

void* allocate(std::size_t size) {
    return size >= illum::app::kBigAllocation ? bigBlock(size) : std::malloc(size == 0 ? 1 : size);
}

}  // namespace

// NOLINTBEGIN(readability-inconsistent-declaration-parameter-name): the C library's names
extern "C" int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
    // glibc's conditions: a power of two, a multiple of sizeof(void*).
    if (alignment == 0 || alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0)
        return EINVAL;
    void* p = size >= illum::app::kBigAllocation && alignment <= kHugePage
                  ? bigBlock(size)
                  : ::memalign(alignment, size);
    if (p == nullptr) return ENOMEM;
    *out = p;
    return 0;
}
// NOLINTEND(readability-inconsistent-declaration-parameter-name)

// The replaceable forms that allocate (the array and nothrow ones call this one in libstdc++);
// the standard's loop over the new-handler.
void* operator new(std::size_t size) {
    for (;;) {
        if (void* p = allocate(size)) return p;
        const std::new_handler handler = std::get_new_handler();
        if (handler == nullptr) throw std::bad_alloc();
        handler();
    }
}

void* operator new[](std::size_t size) { return ::operator new(size); }

#endif
