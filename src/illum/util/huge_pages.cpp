// SPDX-License-Identifier: Apache-2.0
#include "illum/util/huge_pages.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <string>
#include <string_view>

#include <tbb/parallel_for.h>

#include "illum/util/error.h"
#include "illum/util/sanitizers.h"

#if defined(__linux__)
#include <sys/mman.h>
#include <sys/prctl.h>
#include <unistd.h>
#endif
#if defined(__GLIBC__) && !defined(ILLUM_UNDER_SANITIZER)
#include <malloc.h>
#endif

namespace illum {

namespace {

constexpr std::uintptr_t kHugePage = kHugePageBytes;

#if defined(__linux__)

// [p, p + bytes) shrunk to whole units of `unit` bytes (aligned to it): (first, length),
// length 0 if none.
std::pair<char*, std::size_t> wholeUnitsInside(void* p, std::size_t bytes, std::uintptr_t unit) {
    const auto begin = reinterpret_cast<std::uintptr_t>(p);
    const std::size_t skip = (unit - begin % unit) % unit;
    if (bytes <= skip) return {static_cast<char*>(p), 0};
    return {static_cast<char*>(p) + skip, (bytes - skip) / unit * unit};
}
#endif

std::atomic<bool> askForHugePages{true};

}  // namespace

double freshPageMicroseconds(int pages) {
#if defined(__linux__) && defined(MADV_NOHUGEPAGE)
    static const auto page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
    const std::size_t length = page * static_cast<std::size_t>(std::max(pages, 1));
    void* map = ::mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (map == MAP_FAILED) return std::numeric_limits<double>::infinity();
    (void)::madvise(map, length, MADV_NOHUGEPAGE);
    auto* bytes = static_cast<volatile char*>(map);
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t at = 0; at < length; at += page) bytes[at] = 1;
    const std::chrono::duration<double, std::micro> took = std::chrono::steady_clock::now() - start;
    ::munmap(map, length);
    return took.count() * static_cast<double>(page) / static_cast<double>(length);
#else
    (void)pages;
    return std::numeric_limits<double>::infinity();
#endif
}

std::optional<bool> hugePagesSetting(const char* value) {
    const std::string_view s = value ? value : "";
    if (s.empty() || s == "auto") return std::nullopt;
    if (s == "on") return true;
    if (s == "off") return false;
    throw Error("ILLUM_HUGE_PAGES=" + std::string(s) +
                ": unknown setting (expected auto, on or off)");
}

bool freshHugePagesPay() {
    static const bool pay = [] {
        if (const std::optional<bool> set = hugePagesSetting(std::getenv("ILLUM_HUGE_PAGES")))
            return *set;
        // Up to 3 tries of 32 pages: the first fast one decides (a slow one may have lost the
        // core to another process), so a machine where pages are cheap pays one short try,
        // and one where they are dear three, a small part of the process's start either way.
        constexpr double kMicroseconds = 4.0;
        for (int tries = 0; tries < 3; ++tries) {
            const double fault = freshPageMicroseconds(32);
            if (!std::isfinite(fault) || fault < kMicroseconds) return false;
        }
        return true;
    }();
    return pay;
}

void stopAskingForHugePages() {
    askForHugePages.store(false, std::memory_order_relaxed);
#if defined(__linux__) && defined(PR_SET_THP_DISABLE)
    // And none for the requests of others (Embree advises its every big block): the kernel
    // then leaves this process's memory, and its children's, on 4 KiB pages.
    (void)::prctl(PR_SET_THP_DISABLE, 1, 0, 0, 0);
#endif
}

bool askingForHugePages() { return askForHugePages.load(std::memory_order_relaxed); }

void adviseHugePages(void* p, std::size_t bytes) {
    // Requests only: a kernel without one refuses it, and the pages fault in as usual.
    if (!askForHugePages.load(std::memory_order_relaxed)) return;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (const auto [first, length] = wholeUnitsInside(p, bytes, kHugePage); length > 0)
        (void)::madvise(first, length, MADV_HUGEPAGE);
#else
    (void)p;
    (void)bytes;
#endif
}

void prepareForWriting(void* p, std::size_t bytes) {
    adviseHugePages(p, bytes);
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
    static const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    const auto whole = wholeUnitsInside(p, bytes, page);
    char* const first = whole.first;
    const std::size_t length = whole.second;
    // In pieces of a huge page (split at their boundaries) shared by the threads: the first
    // write to a page of fresh memory costs a virtual machine's host more than the write, and
    // the host serves two threads' faults side by side, so sharing them shortens the wait
    // (measured in bench/). From 4 MiB on: S2's positions and normals, 6 MB each, were made
    // ready by one thread while the other waited.
    constexpr std::size_t kPiece = kHugePage;
    if (length < 2 * kPiece) {
        if (length > 0) (void)::madvise(first, length, MADV_POPULATE_WRITE);
        return;
    }
    // Offsets from `first`: up to the first huge-page boundary, then a huge page at a time.
    const std::size_t head =
        (kHugePage - reinterpret_cast<std::uintptr_t>(first) % kHugePage) % kHugePage;
    const std::size_t pieces = (length - head + kPiece - 1) / kPiece;
    tbb::parallel_for(std::size_t{0}, pieces + 1, [&](std::size_t i) {
        const std::size_t from = i == 0 ? 0 : head + (i - 1) * kPiece;
        const std::size_t to = i == 0 ? head : std::min(length, head + i * kPiece);
        if (to > from) (void)::madvise(first + from, to - from, MADV_POPULATE_WRITE);
    });
#endif
}

std::pair<void*, std::size_t> growHeapOnHugePages(std::size_t bytes) {
#if defined(__linux__) && defined(__GLIBC__) && !defined(ILLUM_UNDER_SANITIZER) && \
    defined(MADV_HUGEPAGE)
    if (!askForHugePages.load(std::memory_order_relaxed)) return {nullptr, 0};
    // Every block from the heap, which keeps what is freed: the process exits soon.
    (void)::mallopt(M_MMAP_MAX, 0);
    (void)::mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
    void* const top = ::sbrk(0);
    if (reinterpret_cast<std::intptr_t>(top) == -1) return {nullptr, 0};  // no heap to grow
    char* const before = static_cast<char*>(top);
    void* block = std::malloc(bytes);  // the heap grown by `bytes` (no block is mapped now)
    if (block == nullptr) return {nullptr, 0};  // refused (a limit on memory): as it was
    std::free(block);                           // back to the top of the heap, which stays
    char* const after = static_cast<char*>(::sbrk(0));
    if (after <= before) return {nullptr, 0};  // not grown in place (glibc mapped the block)
    const auto grown = static_cast<std::size_t>(after - before);
    adviseHugePages(before, grown);
    return wholeUnitsInside(before, grown, kHugePage);
#else
    (void)bytes;
    return {nullptr, 0};
#endif
}

WriteOnceArena::~WriteOnceArena() {
    for (const auto& [start, length] : blocks_) {
#if defined(__linux__)
        ::munmap(start, length);
#else
        ::operator delete(start);
#endif
    }
}

void* WriteOnceArena::allocate(std::size_t bytes) {
    constexpr std::size_t kAlign = 64;
    constexpr std::size_t kBlock = std::size_t{32} << 20;
    bytes = (bytes + kAlign - 1) / kAlign * kAlign;
    const std::lock_guard<std::mutex> lock(mutex_);
    if (bytes > left_) {
        // A new block of whole huge pages, aligned to one: mapped a huge page longer, the
        // start moved up (so that its last part, too, is advised: S2's text ended in 4 KiB
        // pages, 256 faults).
        const std::size_t length = wholeHugePages(std::max(kBlock, bytes)) + kHugePage;
#if defined(__linux__)
        void* start =
            ::mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (start == MAP_FAILED) throw std::bad_alloc();
#else
        void* start = ::operator new(length);
#endif
        blocks_.emplace_back(start, length);
        const auto begin = reinterpret_cast<std::uintptr_t>(start);
        const std::size_t skip = (kHugePage - begin % kHugePage) % kHugePage;
        next_ = static_cast<char*>(start) + skip;
        left_ = length - skip;
        adviseHugePages(next_, left_);
    }
    void* out = next_;
    next_ += bytes;
    left_ -= bytes;
    return out;
}

}  // namespace illum
