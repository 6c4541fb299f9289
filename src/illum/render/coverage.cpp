// SPDX-License-Identifier: Apache-2.0
#include "illum/render/coverage.h"

#include <algorithm>
#include <cmath>

namespace illum {

std::vector<std::uint8_t> blockCoverage(const detail::SceneData& data, const Camera& camera,
                                        int width, int height, int block) {
    const int bw = (width + block - 1) / block;
    const int bh = (height + block - 1) / block;
    std::vector<std::uint8_t> covered(static_cast<std::size_t>(bw) * bh, 0);
    if (data.geometry->unbounded) {
        std::fill(covered.begin(), covered.end(), 1);
        return covered;
    }
    const double w = camera.halfWidth();
    const double h = camera.halfHeight();
    for (const auto& [center, radius] : data.geometry->bounds) {
        const Vec3 q = center - camera.eye();
        const double x = glm::dot(q, camera.right());
        const double y = glm::dot(q, camera.up());
        const double z = glm::dot(q, camera.forward());
        double sxLo = 0.0, sxHi = 0.0, syLo = 0.0, syHi = 0.0;
        if (camera.orthographic()) {
            sxLo = x - radius;
            sxHi = x + radius;
            syLo = y - radius;
            syHi = y + radius;
        } else {
            if (z + radius <= 0.0) continue;  // wholly behind the eye: primary rays go forward
            if (z - radius <= 1e-9 * (std::fabs(z) + radius)) {
                // The sphere reaches the eye plane: it may cover any pixel.
                std::fill(covered.begin(), covered.end(), 1);
                return covered;
            }
            // x/z over the sphere's bounding box is extreme at its corners (z > 0 there).
            sxLo = std::min((x - radius) / (z - radius), (x - radius) / (z + radius));
            sxHi = std::max((x + radius) / (z - radius), (x + radius) / (z + radius));
            syLo = std::min((y - radius) / (z - radius), (y - radius) / (z + radius));
            syHi = std::max((y + radius) / (z - radius), (y + radius) / (z + radius));
        }
        // Screen offsets to pixels, one pixel of slack against rounding.
        const double pxLo = (sxLo / w + 1.0) * 0.5 * width - 1.0;
        const double pxHi = (sxHi / w + 1.0) * 0.5 * width + 1.0;
        const double pyLo = (1.0 - syHi / h) * 0.5 * height - 1.0;
        const double pyHi = (1.0 - syLo / h) * 0.5 * height + 1.0;
        if (pxHi < 0.0 || pyHi < 0.0 || pxLo > width || pyLo > height) continue;
        const int x0 = std::clamp(static_cast<int>(std::floor(pxLo / block)), 0, bw - 1);
        const int x1 = std::clamp(static_cast<int>(std::floor(pxHi / block)), 0, bw - 1);
        const int y0 = std::clamp(static_cast<int>(std::floor(pyLo / block)), 0, bh - 1);
        const int y1 = std::clamp(static_cast<int>(std::floor(pyHi / block)), 0, bh - 1);
        for (int by = y0; by <= y1; ++by)
            std::fill(covered.begin() + static_cast<std::ptrdiff_t>(by) * bw + x0,
                      covered.begin() + static_cast<std::ptrdiff_t>(by) * bw + x1 + 1, 1);
    }
    return covered;
}

}  // namespace illum
