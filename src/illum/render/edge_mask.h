// SPDX-License-Identifier: Apache-2.0
#pragma once

// Adaptive sampling's edge mask: which pixels of a tile differ from a neighbour in the first
// pass's byte planes (first_pass_planes.h), and so are refined. A pixel differs where one of
// its 8 neighbours hit another object or material (an identity plane differs at all), or is
// more than `threshold` codes away in a colour plane. A pure function of the planes and the
// threshold; edgeMaskReference is its plain scalar statement, which the tests compare it with.
// Internal to render.

#include <cstdint>

#include "illum/math/lanes.h"
#include "illum/render/first_pass_planes.h"
#include "illum/render/frame.h"

namespace illum {

static_assert(kTile == 16, "a row of a tile is one Bytes16");

/// One plane around a tile: rows[py] the tile's 16 columns of the tile's row py − 1 (py = 0
/// and kTile + 1 the rows above and below it), left[py] and right[py] the pixels beside that
/// row. Beyond the image a pixel is its own neighbour (the caller clamps), so it differs from
/// none there.
struct EdgePlane {
    Bytes16 rows[kTile + 2];
    std::uint8_t left[kTile + 2];
    std::uint8_t right[kTile + 2];
};

/// The mask built a plane at a time: per row of the tile, the colour planes' largest
/// difference to a neighbour and the identity planes' differing bits.
struct EdgeAccumulator {
    Bytes16 largest[kTile] = {};
    Bytes16 bits[kTile] = {};

    /// Adds a plane (`colour`: one of the colour planes, else an identity plane). By rows of
    /// 16 pixels: the largest and smallest value of each pixel's 3×3 neighbourhood, itself
    /// included (of three pixels across, each row shifted a pixel either way with the pixel
    /// beside the tile shifted in, then of three rows), so that max |a − b| over the
    /// neighbours b is max(largest − a, a − smallest), as saturated subtractions.
    void add(const EdgePlane& plane, bool colour) {
        struct Across {
            Bytes16 centre, largest, smallest;  // lane x: the pixel at x, the extremes of x ± 1
        };
        const auto across = [&](int py) {
            const Bytes16 c = plane.rows[py];
            const Bytes16 west = lanesUp(c, plane.left[py]);
            const Bytes16 east = lanesDown(c, plane.right[py]);
            return Across{c, maxOf(maxOf(west, c), east), minOf(minOf(west, c), east)};
        };
        Across above = across(0);
        Across here = across(1);
        for (int ty = 0; ty < kTile; ++ty) {
            const Across below = across(ty + 2);
            const Bytes16 a = here.centre;
            const Bytes16 hi = maxOf(maxOf(above.largest, here.largest), below.largest);
            const Bytes16 lo = minOf(minOf(above.smallest, here.smallest), below.smallest);
            const Bytes16 up = subSaturated(hi, a);
            const Bytes16 down = subSaturated(a, lo);
            if (colour)
                largest[ty] = maxOf(largest[ty], maxOf(up, down));
            else
                bits[ty] = bits[ty] | up | down;
            above = here;
            here = below;
        }
    }

    /// The mask: 0xff where a pixel differs from a neighbour, row by row of the tile.
    void finish(int threshold, Bytes16 (&differs)[kTile]) const {
        const Bytes16 limit = splatBytes(static_cast<std::uint8_t>(threshold));
        const Bytes16 zero = splatBytes(0);
        for (int ty = 0; ty < kTile; ++ty) {
            // Over the limit: largest − limit (saturated) is not 0; then either is not 0.
            const Bytes16 same =
                equalMask(subSaturated(largest[ty], limit), zero) & equalMask(bits[ty], zero);
            differs[ty] = ~same;
        }
    }
};

/// The edge mask of a tile from its planes (planes[0 .. kColorPlanes) the colour's, the rest
/// identity bytes), `threshold` in [0, 255].
inline void edgeMask(const EdgePlane* planes, int planeCount, int threshold,
                     Bytes16 (&differs)[kTile]) {
    EdgeAccumulator mask;
    for (int c = 0; c < planeCount; ++c) mask.add(planes[c], c < kColorPlanes);
    mask.finish(threshold, differs);
}

/// The same, pixel by pixel and neighbour by neighbour, in plain integers.
void edgeMaskReference(const EdgePlane* planes, int planeCount, int threshold,
                       Bytes16 (&differs)[kTile]);

}  // namespace illum
