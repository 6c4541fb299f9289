// SPDX-License-Identifier: Apache-2.0
// The byte lanes of math/lanes.h against their definitions lane by lane, in plain integers.
#include "illum/math/lanes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace illum {
namespace {

Bytes16 randomBytes(std::mt19937& random) {
    Bytes16 v;
    for (int i = 0; i < 16; ++i) v[i] = static_cast<std::uint8_t>(random());
    return v;
}

TEST(ByteLanes, LaneWiseOperationsAreTheirScalarDefinitions) {
    std::mt19937 random(7);
    for (int trial = 0; trial < 500; ++trial) {
        const Bytes16 a = randomBytes(random), b = randomBytes(random);
        const std::uint8_t first = static_cast<std::uint8_t>(random());
        const Bytes16 lo = minOf(a, b), hi = maxOf(a, b), sub = subSaturated(a, b);
        const Bytes16 eq = equalMask(a, a == b ? a : b);
        const Bytes16 up = lanesUp(a, first), down = lanesDown(a, first);
        const unsigned bits = maskBits(a);
        for (int i = 0; i < 16; ++i) {
            EXPECT_EQ(lo[i], std::min(a[i], b[i]));
            EXPECT_EQ(hi[i], std::max(a[i], b[i]));
            EXPECT_EQ(sub[i], a[i] > b[i] ? a[i] - b[i] : 0);
            EXPECT_EQ(eq[i], a[i] == b[i] ? 0xff : 0);
            EXPECT_EQ(up[i], i == 0 ? first : a[i - 1]);
            EXPECT_EQ(down[i], i == 15 ? first : a[i + 1]);
            EXPECT_EQ((bits >> i) & 1u, a[i] >= 128 ? 1u : 0u);
        }
        const Bytes16 gmin = groupMin4(a), gmax = groupMax4(a);
        for (int g = 0; g < 4; ++g) {
            EXPECT_EQ(gmin[4 * g], std::min({a[4 * g], a[4 * g + 1], a[4 * g + 2], a[4 * g + 3]}));
            EXPECT_EQ(gmax[4 * g], std::max({a[4 * g], a[4 * g + 1], a[4 * g + 2], a[4 * g + 3]}));
        }
    }
    EXPECT_TRUE(noneOf(splatBytes(0)));
    EXPECT_FALSE(noneOf(bytesOfWords(0, 0, 0x80u << 24, 0)));
}

TEST(ByteLanes, LargestBytesOfEightVectors) {
    std::mt19937 random(8);
    for (int trial = 0; trial < 200; ++trial) {
        Bytes16 v[8];
        for (Bytes16& x : v) x = randomBytes(random);
        const Bytes16 largest = largestBytes8(v);
        for (int j = 0; j < 8; ++j) {
            std::uint8_t m = 0;
            for (int i = 0; i < 16; ++i) m = std::max(m, v[j][i]);
            EXPECT_EQ(largest[j], m);
            EXPECT_EQ(largest[8 + j], m);
        }
    }
}

TEST(ByteLanes, PairSumsWithinTheirLimits) {
    // Byte i + byte 8 + i − 255: 200 + 100 − 255 = 45, within 45 but not 44.
    Bytes16 a = splatBytes(0);
    for (int i = 0; i < 8; ++i) a[8 + i] = 255;  // each sum 0 + 255 − 255 = 0
    a[2] = 200;
    a[10] = 100;
    std::int16_t limit[8] = {0, 0, 45, 0, 0, 0, 0, 0};
    EXPECT_TRUE(pairSumsWithin(a, limit));
    limit[2] = 44;
    EXPECT_FALSE(pairSumsWithin(a, limit));
}

TEST(ByteLanes, WordsBytesAndBlocks) {
    std::uint32_t words[16];
    for (int i = 0; i < 16; ++i) words[i] = 0x01020304u * static_cast<std::uint32_t>(i + 1);
    for (int b = 0; b < 4; ++b) {
        const Bytes16 bytes = byteOfWords16(words, b);
        for (int i = 0; i < 16; ++i) EXPECT_EQ(bytes[i], (words[i] >> (8 * b)) & 0xffu);
    }
    EXPECT_FALSE(allSame16(words));
    std::fill(std::begin(words), std::end(words), 42u);
    EXPECT_TRUE(allSame16(words));
    words[15] = 43;
    EXPECT_FALSE(allSame16(words));

    // Block k's byte 4r + c is 64k + 4r + c; row r of the result is blocks 0-3's row r.
    Bytes16 blocks[4];
    for (int k = 0; k < 4; ++k)
        for (int i = 0; i < 16; ++i) blocks[k][i] = static_cast<std::uint8_t>(64 * k + i);
    Bytes16 rows[4];
    blocksToRows(blocks[0], blocks[1], blocks[2], blocks[3], rows);
    for (int r = 0; r < 4; ++r)
        for (int x = 0; x < 16; ++x) EXPECT_EQ(rows[r][x], 64 * (x / 4) + 4 * r + x % 4);
}

TEST(FloatLanes, RgbInterleavedAndTruncation) {
    const Float4 r = {1, 2, 3, 4}, g = {5, 6, 7, 8}, b = {9, 10, 11, 12};
    float out[12];
    storeRgb4(out, r, g, b);
    const float expected[12] = {1, 5, 9, 2, 6, 10, 3, 7, 11, 4, 8, 12};
    for (int i = 0; i < 12; ++i) EXPECT_EQ(out[i], expected[i]);
    const Int4 t = truncateToInt(Float4{1.9f, -1.9f, 0.0f, 4096.0f});
    EXPECT_EQ(t[0], 1);
    EXPECT_EQ(t[1], -1);
    EXPECT_EQ(t[2], 0);
    EXPECT_EQ(t[3], 4096);
}

}  // namespace
}  // namespace illum
