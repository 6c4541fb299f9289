// SPDX-License-Identifier: Apache-2.0
#include "illum/render/edge_mask.h"

#include <cstdlib>

namespace illum {

namespace {

// Plane p's byte at column x (−1 to kTile) of the plane's row py (0 to kTile + 1).
int valueAt(const EdgePlane& p, int x, int py) {
    if (x < 0) return p.left[py];
    if (x >= kTile) return p.right[py];
    return p.rows[py][x];
}

}  // namespace

void edgeMaskReference(const EdgePlane* planes, int planeCount, int threshold,
                       Bytes16 (&differs)[kTile]) {
    for (int ty = 0; ty < kTile; ++ty) {
        for (int tx = 0; tx < kTile; ++tx) {
            bool differ = false;
            for (int c = 0; c < planeCount && !differ; ++c) {
                const int a = valueAt(planes[c], tx, ty + 1);
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int b = valueAt(planes[c], tx + dx, ty + 1 + dy);
                        differ =
                            differ || (c < kColorPlanes ? std::abs(a - b) > threshold : a != b);
                    }
            }
            differs[ty][tx] = differ ? 0xff : 0;
        }
    }
}

}  // namespace illum
