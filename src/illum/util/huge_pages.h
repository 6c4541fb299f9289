// SPDX-License-Identifier: Apache-2.0
#pragma once

// Big arrays about to be written once (a model's statements and mesh as it is read), their
// memory made ready in one request instead of a page fault a 4 KiB page: on a virtual
// machine a fault costs more than writing the page (measured in bench/). Linux only;
// elsewhere, and on kernels without the requests, nothing changes but the speed.

#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

namespace illum {

/// The size of a huge page where the system grants them (x86-64's 2 MiB).
constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

/// `bytes` rounded up to whole huge pages (not to overflow: bytes ≤ SIZE_MAX − kHugePageBytes).
constexpr std::size_t wholeHugePages(std::size_t bytes) {
    return (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
}

/// Asks for huge pages (transparent, where the system grants them on request: Linux's
/// "madvise" mode, Debian's default) over the whole 2 MiB pages inside [p, p + bytes).
void adviseHugePages(void* p, std::size_t bytes);

/// adviseHugePages, then every whole page of [p, p + bytes) mapped writable at once.
void prepareForWriting(void* p, std::size_t bytes);

/// `out.reserve(n)`, the memory reserved prepared as prepareForWriting does. Only for exact
/// sizes: every page reserved becomes resident.
template <class T, class A>
void reserveForWriting(std::vector<T, A>& out, std::size_t n) {
    out.reserve(n);
    prepareForWriting(out.data(), out.capacity() * sizeof(T));
}

/// Whether fresh memory is cheaper on huge pages on this machine: the first write to a 4 KiB
/// page of fresh memory timed (32 pages mapped for it, up to 3 tries) against a threshold
/// that tells two kinds of machine apart. Where the host maps each page as it is first
/// touched, a fault costs many times the write, and fresh huge pages pay; where faults are
/// cheap, fresh huge pages, whose cost there is erratic, cost more than the 4 KiB faults they
/// save (measured on one machine of each kind in bench/). Asked by the processes that
/// live on fresh memory: `illum render` without `--frames`, and the child that imports a model
/// through assimp. `ILLUM_HUGE_PAGES` decides instead (hugePagesSetting). Decided once per
/// process; throws Error for a setting it does not know.
bool freshHugePagesPay();

/// `ILLUM_HUGE_PAGES`' value read: `on` true, `off` false, `auto`, empty or none (null):
/// nothing, to be measured. Throws Error for anything else.
std::optional<bool> hugePagesSetting(const char* value);

/// The first write to a 4 KiB page of fresh memory, in µs: a mapping of `pages` pages, asked
/// for as small pages, each written once. Infinity where no memory could be mapped or on a
/// system without the requests.
double freshPageMicroseconds(int pages);

/// Turns every later request of adviseHugePages (and so of prepareForWriting, WriteOnceArena
/// and growHeapOnHugePages) into nothing, and has the kernel ignore those of others (Embree's:
/// PR_SET_THP_DISABLE), for this process and the children it starts: for one that lives on
/// fresh memory where freshHugePagesPay is false.
void stopAskingForHugePages();

/// False once stopAskingForHugePages was called (Embree's device is then made without them).
bool askingForHugePages();

/// For a process that allocates much and then exits, never to live on (the child that imports
/// a model through assimp): glibc's heap grown by `bytes` at once and advised for huge pages,
/// every later block taken from the heap (none mapped on its own) and none given back. assimp
/// allocates millions of small blocks, which grew the heap a 4 KiB page at a time: a fault
/// each, dear on a virtual machine (S2's PLY: 10,000 in the child). Nothing where the heap
/// cannot grow so, without glibc, or under a sanitizer (its own allocator). Returns the part
/// of the heap advised ({nullptr, 0} where none). Blocks freed before are still used first.
std::pair<void*, std::size_t> growHeapOnHugePages(std::size_t bytes);

/// Memory for many arrays written once and freed together (an OBJ's statements, chunk by
/// chunk, while it is read): carved from blocks of at least 32 MiB asked for as huge pages,
/// so that a 2 MiB page is one fault whichever arrays share it; nothing is freed before the
/// arena. Thread-safe.
class WriteOnceArena {
  public:
    WriteOnceArena() = default;
    WriteOnceArena(const WriteOnceArena&) = delete;
    WriteOnceArena& operator=(const WriteOnceArena&) = delete;
    ~WriteOnceArena();

    /// `bytes` aligned to 64; throws std::bad_alloc.
    void* allocate(std::size_t bytes);

  private:
    std::mutex mutex_;
    std::vector<std::pair<void*, std::size_t>> blocks_;  // mapped (start, length)
    char* next_ = nullptr;
    std::size_t left_ = 0;
};

/// A std::vector allocator drawing from a WriteOnceArena (deallocation waits for the arena);
/// without one, the ordinary heap.
template <class T>
class ArenaAllocator {
  public:
    using value_type = T;  // NOLINT(readability-identifier-naming): the allocator interface
    ArenaAllocator() = default;
    explicit ArenaAllocator(std::shared_ptr<WriteOnceArena> arena) : arena_(std::move(arena)) {}
    template <class U>
    ArenaAllocator(const ArenaAllocator<U>& other) : arena_(other.arena()) {}  // NOLINT

    T* allocate(std::size_t n) {
        if (!arena_) return std::allocator<T>().allocate(n);
        return static_cast<T*>(arena_->allocate(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t n) noexcept {
        if (!arena_) std::allocator<T>().deallocate(p, n);
    }
    const std::shared_ptr<WriteOnceArena>& arena() const { return arena_; }
    template <class U>
    bool operator==(const ArenaAllocator<U>& other) const {
        return arena_ == other.arena();
    }

  private:
    std::shared_ptr<WriteOnceArena> arena_;
};

/// An array of a WriteOnceArena.
template <class T>
using ArenaVector = std::vector<T, ArenaAllocator<T>>;

}  // namespace illum
