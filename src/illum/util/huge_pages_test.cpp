// SPDX-License-Identifier: Apache-2.0
// The memory of arrays written once (util/huge_pages.h): the arena's alignment, its blocks
// and their reuse by vectors, from several threads; the requests on memory of any alignment.

#include "illum/util/huge_pages.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <set>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "illum/testing/memory_maps.h"
#include "illum/util/error.h"

#if defined(__linux__)
#include <sys/mman.h>
#include <sys/prctl.h>
#include <unistd.h>
#endif

namespace illum {
namespace {

TEST(WriteOnceArena, GivesAlignedDisjointMemoryAcrossBlocksAndThreads) {
    WriteOnceArena arena;
    // Sizes around a block's 32 MiB, so that new blocks are taken, one of them bigger than a
    // block; each allocation filled with its own byte, then checked.
    const std::vector<std::size_t> sizes = {
        1, 63, 64, 100, std::size_t{20} << 20, std::size_t{20} << 20, std::size_t{40} << 20, 7};
    std::vector<std::pair<unsigned char*, std::size_t>> got;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
        auto* p = static_cast<unsigned char*>(arena.allocate(sizes[i]));
        ASSERT_NE(p, nullptr);
        EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % 64, 0u) << i;
        std::memset(p, static_cast<int>(i + 1), sizes[i]);
        got.emplace_back(p, sizes[i]);
    }
    for (std::size_t i = 0; i < got.size(); ++i) {
        const auto [p, n] = got[i];
        EXPECT_EQ(static_cast<std::size_t>(p[0]), i + 1) << i;
        EXPECT_EQ(static_cast<std::size_t>(p[n - 1]), i + 1) << i;  // not written over
    }
    // From 4 threads at once: every allocation its own.
    std::vector<std::vector<std::uintptr_t>> mine(4);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            for (int k = 0; k < 1000; ++k)
                mine[static_cast<std::size_t>(t)].push_back(
                    reinterpret_cast<std::uintptr_t>(arena.allocate(4096)));
        });
    for (std::thread& t : threads) t.join();
    std::set<std::uintptr_t> all;
    for (const auto& m : mine) all.insert(m.begin(), m.end());
    EXPECT_EQ(all.size(), 4000u);
    std::uintptr_t previous = 0;
    for (const std::uintptr_t p : all) {
        EXPECT_GE(p, previous + (previous ? 4096 : 0));  // 4096 bytes apart at least
        previous = p;
    }
}

#if defined(__linux__)
TEST(WriteOnceArena, BlocksAreAdvisedForHugePagesToTheirEnd) {
    // A block bigger than the 32 MiB ones, of no whole number of huge pages: its last byte,
    // too, lies in memory advised for huge pages (S2's text ended in 4 KiB pages before).
    WriteOnceArena arena;
    const std::size_t size = (std::size_t{40} << 20) + 12345;
    auto* p = static_cast<unsigned char*>(arena.allocate(size));
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % (std::uintptr_t{2} << 20), 0u);
    EXPECT_TRUE(testing::advisedHugeAt(p)) << testing::vmFlagsAt(p);
    EXPECT_TRUE(testing::advisedHugeAt(p + size - 1)) << testing::vmFlagsAt(p + size - 1);
    p[size - 1] = 1;
}
#endif

TEST(WriteOnceArena, BacksVectorsThatGrowPastTheirReservation) {
    auto arena = std::make_shared<WriteOnceArena>();
    ArenaVector<float> v{ArenaAllocator<float>(arena)};
    reserveForWriting(v, 1000);
    EXPECT_GE(v.capacity(), 1000u);
    for (int i = 0; i < 100000; ++i) v.push_back(static_cast<float>(i));  // grows anew
    for (int i = 0; i < 100000; i += 997)
        EXPECT_EQ(v[static_cast<std::size_t>(i)], static_cast<float>(i));
    ArenaVector<float> copy = v;  // the same arena
    EXPECT_TRUE(copy.get_allocator() == v.get_allocator());
    EXPECT_EQ(copy, v);
    // Without an arena: the ordinary heap.
    ArenaVector<int> plain;
    plain.assign(10, 3);
    EXPECT_EQ(plain[9], 3);
}

TEST(HugePages, RequestsLeaveMemoryOfAnyAlignmentAsItWas) {
    // 21 MiB: past 8 MiB, prepareForWriting shares its pieces among threads.
    std::vector<unsigned char> bytes((std::size_t{21} << 20) + 123, 7);
    for (const std::size_t offset : {std::size_t{0}, std::size_t{1}, std::size_t{4095}}) {
        adviseHugePages(bytes.data() + offset, bytes.size() - offset);
        prepareForWriting(bytes.data() + offset, bytes.size() - offset);
    }
    prepareForWriting(nullptr, 0);
    prepareForWriting(bytes.data(), 10);  // no whole page inside
    for (std::size_t i = 0; i < bytes.size(); i += 4093) ASSERT_EQ(bytes[i], 7) << i;
    std::vector<double> reserved;
    reserveForWriting(reserved, 1 << 20);
    EXPECT_GE(reserved.capacity(), std::size_t{1} << 20);
    EXPECT_TRUE(reserved.empty());
}

#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
TEST(HugePages, PreparedMemoryIsResidentToItsLastWholePage) {
    // Fresh memory, prepared from an address inside a huge page to one inside another: in
    // pieces shared by threads, every whole page of the range is made resident.
    const auto page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
    const std::size_t length = std::size_t{24} << 20;
    void* map = ::mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    ASSERT_NE(map, MAP_FAILED);
    auto* base = static_cast<unsigned char*>(map);
    const std::size_t first = 3 * page + 17, bytes = (std::size_t{19} << 20) + 5 * page;
    prepareForWriting(base + first, bytes);
    std::vector<unsigned char> resident(length / page);
    ASSERT_EQ(::mincore(map, length, resident.data()), 0);
    const std::size_t firstWhole = (first + page - 1) / page, endWhole = (first + bytes) / page;
    std::size_t inside = 0;
    for (std::size_t i = firstWhole; i < endWhole; ++i) inside += resident[i] & 1;
    EXPECT_EQ(inside, endWhole - firstWhole);
    for (std::size_t i = firstWhole; i < endWhole; i += 1021) EXPECT_EQ(base[i * page], 0) << i;
    ::munmap(map, length);
}
#endif

TEST(HugePages, SettingIsAutoOnOrOff) {
    EXPECT_EQ(hugePagesSetting(nullptr), std::nullopt);
    EXPECT_EQ(hugePagesSetting(""), std::nullopt);
    EXPECT_EQ(hugePagesSetting("auto"), std::nullopt);
    EXPECT_EQ(hugePagesSetting("on"), std::optional<bool>(true));
    EXPECT_EQ(hugePagesSetting("off"), std::optional<bool>(false));
    try {
        hugePagesSetting("yes");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(),
                     "error: ILLUM_HUGE_PAGES=yes: unknown setting (expected auto, on or off)");
    }
}

#if defined(__linux__) && defined(MADV_NOHUGEPAGE)
TEST(HugePages, FreshPagesAreTimed) {
    const double us = freshPageMicroseconds(16);
    EXPECT_TRUE(std::isfinite(us));
    EXPECT_GT(us, 0.0);
    EXPECT_LT(us, 1e6);  // a second a page: no clock read so
}

// In the child of the test below: an arena's block advised before the switch, one after it
// not, no heap grown, and the kernel told to ignore others' requests too.
bool requestsStopAndStay() {
    WriteOnceArena before;
    auto* advised = static_cast<unsigned char*>(before.allocate(std::size_t{3} << 20));
    stopAskingForHugePages();
    WriteOnceArena after;
    auto* plain = static_cast<unsigned char*>(after.allocate(std::size_t{3} << 20));
    bool ok = testing::advisedHugeAt(advised) && !testing::advisedHugeAt(plain) &&
              growHeapOnHugePages(std::size_t{8} << 20).first == nullptr && !askingForHugePages();
#if defined(PR_GET_THP_DISABLE)
    ok = ok && ::prctl(PR_GET_THP_DISABLE, 0, 0, 0, 0) == 1;
#endif
    return ok;
}

TEST(HugePagesDeathTest, StoppedRequestsLeaveNewMemoryUnadvised) {
    // In a child of its own: the switch holds for the rest of the process.
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(std::_Exit(requestsStopAndStay() ? 0 : 1), ::testing::ExitedWithCode(0), "");
}
#endif

}  // namespace
}  // namespace illum
