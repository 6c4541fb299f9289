// SPDX-License-Identifier: Apache-2.0
// The programs' big allocations (big_allocations.cpp), in a test program of their own that
// links them as `illum` does: the unit tests run under the sanitizers, where they are not built.

#include "illum/app/big_allocations.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "illum/testing/memory_maps.h"
#include "illum/util/huge_pages.h"

#include <sys/wait.h>
#include <unistd.h>

namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;

std::uintptr_t address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

using illum::testing::advisedHugeAt;
using illum::testing::vmFlagsAt;

TEST(BigAllocations, BuiltIntoThisProgram) {
    // Off only under a sanitizer, and this test is not built there.
    EXPECT_EQ(ILLUM_BIG_ALLOCATIONS, 1);
}

TEST(BigAllocations, NewOfABigArrayIsOnAdvisedHugePages) {
    const std::size_t size = illum::app::kBigAllocation + 12345;
    const auto block = std::make_unique<char[]>(size);  // operator new[]
    EXPECT_EQ(address(block.get()) % kHugePage, 0u);
    EXPECT_TRUE(advisedHugeAt(block.get())) << vmFlagsAt(block.get());
    // The whole size is writable (the last byte too), and reads back.
    std::memset(block.get(), 7, size);
    EXPECT_EQ(block[size - 1], 7);
}

TEST(BigAllocations, SmallNewsAreLeftAsTheyWere) {
    const auto small = std::make_unique<char[]>(1000);
    EXPECT_FALSE(advisedHugeAt(small.get())) << vmFlagsAt(small.get());
}

TEST(BigAllocations, PosixMemalignOfABigBlockIsOnAdvisedHugePagesAndFreeTakesItBack) {
    for (int round = 0; round < 3; ++round) {  // freed and asked for again
        void* p = nullptr;
        ASSERT_EQ(posix_memalign(&p, 64, illum::app::kBigAllocation * 2), 0);
        ASSERT_NE(p, nullptr);
        EXPECT_EQ(address(p) % kHugePage, 0u);
        EXPECT_TRUE(advisedHugeAt(p)) << vmFlagsAt(p);
        std::memset(p, 1, illum::app::kBigAllocation * 2);
        std::free(p);
    }
}

TEST(BigAllocations, PosixMemalignKeepsItsContract) {
    void* p = nullptr;
    // Alignments that are not a power of two times sizeof(void*) are refused, as glibc does.
    EXPECT_EQ(posix_memalign(&p, 0, 64), EINVAL);
    EXPECT_EQ(posix_memalign(&p, 24, 64), EINVAL);
    EXPECT_EQ(posix_memalign(&p, 4, 64), EINVAL);
    EXPECT_EQ(p, nullptr);
    // An alignment above a huge page's is honoured.
    ASSERT_EQ(posix_memalign(&p, std::size_t{8} << 20, illum::app::kBigAllocation), 0);
    EXPECT_EQ(address(p) % (std::uintptr_t{8} << 20), 0u);
    std::free(p);
    // Small blocks at their alignment.
    ASSERT_EQ(posix_memalign(&p, 256, 100), 0);
    EXPECT_EQ(address(p) % 256, 0u);
    std::free(p);
    // No memory: ENOMEM, and `out` untouched.
    p = nullptr;
    EXPECT_EQ(posix_memalign(&p, 64, ~std::size_t{0} - 100), ENOMEM);
    EXPECT_EQ(p, nullptr);
}

TEST(BigAllocations, NewWithoutMemoryThrows) {
    // A size the compiler does not see (it warns of a constant one).
    const volatile std::size_t tooMuch = ~std::size_t{0} - 100;
    EXPECT_THROW((void)::operator new(tooMuch), std::bad_alloc);
}

TEST(BigAllocations, AGrownHeapIsAdvisedForHugePagesAndServesTheBlocksAfter) {
    // In a child (the assimp import's, which exits after): it changes the heap for good.
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        const std::size_t grown = std::size_t{256} << 20;
        const auto [first, length] = illum::growHeapOnHugePages(grown);
        // Each bit of the exit status a check that failed.
        int failed = 0;
        if (first == nullptr || length + (std::size_t{4} << 20) < grown) failed |= 1;
        const auto* begin = static_cast<const char*>(first);
        if (!advisedHugeAt(begin) || !advisedHugeAt(begin + length - 1)) failed |= 2;
        // A block bigger than any freed before comes from there (from the top of the heap,
        // which began a little below), not mapped on its own (which would not be advised).
        const std::size_t big = std::size_t{64} << 20;
        auto* block = static_cast<char*>(std::malloc(big));
        if (block == nullptr || block + big > begin + length || !advisedHugeAt(block + big / 2) ||
            !advisedHugeAt(block + big - 1))
            failed |= 4;
        if (block != nullptr) {
            std::memset(block, 3, big);
            if (block[big - 1] != 3) failed |= 8;
        }
        std::free(block);
        ::_exit(failed);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "1: not grown, 2: not advised, 4: the block elsewhere, "
                                         "8: not writable";
}

}  // namespace
