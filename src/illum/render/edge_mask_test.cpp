// SPDX-License-Identifier: Apache-2.0
// Adaptive sampling's edge mask (edge_mask.h) against its scalar reference on random planes, as
// lanes_parity_test.cpp compares the shading's lanes with double, and on cases worked by hand.
#include "illum/render/edge_mask.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace illum {
namespace {

// A plane of one value everywhere, the pixels beside the rows included.
EdgePlane uniformPlane(std::uint8_t value) {
    EdgePlane p;
    for (int py = 0; py < kTile + 2; ++py) {
        p.rows[py] = splatBytes(value);
        p.left[py] = p.right[py] = value;
    }
    return p;
}

// Row by row, which pixels the mask sets.
std::vector<std::vector<int>> setPixels(const Bytes16 (&differs)[kTile]) {
    std::vector<std::vector<int>> rows(kTile);
    for (int ty = 0; ty < kTile; ++ty)
        for (int tx = 0; tx < kTile; ++tx)
            if (differs[ty][tx] != 0) rows[static_cast<std::size_t>(ty)].push_back(tx);
    return rows;
}

TEST(EdgeMask, OnePixelApartDiffersWithItsEightNeighboursOnly) {
    // Colour plane 0 is 0 but for 10 at tile pixel (5, 7) (row py = 8); the other colour planes
    // and one identity plane are flat. With threshold 9 the pixel and its 8 neighbours differ
    // by 10 > 9: rows 6 to 8, columns 4 to 6. With threshold 10 nothing differs.
    EdgePlane planes[4] = {uniformPlane(0), uniformPlane(3), uniformPlane(3), uniformPlane(1)};
    planes[0].rows[8][5] = 10;
    Bytes16 differs[kTile];
    edgeMask(planes, 4, 9, differs);
    std::vector<std::vector<int>> expected(kTile);
    for (int ty = 6; ty <= 8; ++ty) expected[static_cast<std::size_t>(ty)] = {4, 5, 6};
    EXPECT_EQ(setPixels(differs), expected);
    edgeMask(planes, 4, 10, differs);
    EXPECT_EQ(setPixels(differs), std::vector<std::vector<int>>(kTile));
}

TEST(EdgeMask, AnIdentityDifferenceOfOneCountsAtAnyThreshold) {
    // Identity plane 3 differs by 1 at the pixel right of row 0 of the tile (py = 1): its
    // neighbours in the tile's last column, rows 0 and 1, differ; threshold 255 changes nothing.
    EdgePlane planes[4] = {uniformPlane(0), uniformPlane(0), uniformPlane(0), uniformPlane(7)};
    planes[3].right[1] = 8;
    Bytes16 differs[kTile];
    edgeMask(planes, 4, 255, differs);
    std::vector<std::vector<int>> expected(kTile);
    expected[0] = {15};
    expected[1] = {15};
    EXPECT_EQ(setPixels(differs), expected);
}

TEST(EdgeMask, EqualsTheScalarReferenceOnRandomPlanes) {
    std::mt19937 random(20261224);
    for (int trial = 0; trial < 2000; ++trial) {
        const int planeCount = kColorPlanes + 1 + static_cast<int>(random() % 4);
        const int threshold = trial % 7 == 0 ? 0 : static_cast<int>(random() % 256);
        // Values spread around a base by a random amount: flat, gradients and steps alike.
        const int base = static_cast<int>(random() % 256);
        const int spread = static_cast<int>(random() % 3 == 0 ? 2 : random() % 256);
        const auto value = [&] {
            const int v =
                base + static_cast<int>(random() % static_cast<unsigned>(spread + 1)) - spread / 2;
            return static_cast<std::uint8_t>(std::clamp(v, 0, 255));
        };
        EdgePlane planes[kPlanes];
        for (int c = 0; c < planeCount; ++c)
            for (int py = 0; py < kTile + 2; ++py) {
                for (int x = 0; x < kTile; ++x) planes[c].rows[py][x] = value();
                planes[c].left[py] = value();
                planes[c].right[py] = value();
            }
        Bytes16 lanes[kTile], reference[kTile];
        edgeMask(planes, planeCount, threshold, lanes);
        edgeMaskReference(planes, planeCount, threshold, reference);
        for (int ty = 0; ty < kTile; ++ty)
            for (int tx = 0; tx < kTile; ++tx)
                ASSERT_EQ(lanes[ty][tx], reference[ty][tx])
                    << "trial " << trial << ", pixel (" << tx << ", " << ty << ")";
    }
}

}  // namespace
}  // namespace illum
