// SPDX-License-Identifier: Apache-2.0
#include "illum/render/coverage.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string_view>

#include "illum/scene/analytic_shapes.h"

namespace illum {

std::optional<PixelRect> pixelRectOf(const Vec3& center, double radius, const Camera& camera,
                                     int width, int height, bool& everywhere) {
    everywhere = false;
    const double w = camera.halfWidth();
    const double h = camera.halfHeight();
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
        if (z + radius <= 0.0) return std::nullopt;  // wholly behind the eye: rays go forward
        if (z - radius <= 1e-9 * (std::fabs(z) + radius)) {
            everywhere = true;  // the sphere reaches the eye plane: it may cover any pixel
            return std::nullopt;
        }
        // x/z over the sphere's bounding box is extreme at its corners (z > 0 there).
        sxLo = std::min((x - radius) / (z - radius), (x - radius) / (z + radius));
        sxHi = std::max((x + radius) / (z - radius), (x + radius) / (z + radius));
        syLo = std::min((y - radius) / (z - radius), (y - radius) / (z + radius));
        syHi = std::max((y + radius) / (z - radius), (y + radius) / (z + radius));
    }
    // Screen offsets to pixels, one pixel of slack against rounding.
    PixelRect r;
    r.x0 = (sxLo / w + 1.0) * 0.5 * width - 1.0;
    r.x1 = (sxHi / w + 1.0) * 0.5 * width + 1.0;
    r.y0 = (1.0 - syHi / h) * 0.5 * height - 1.0;
    r.y1 = (1.0 - syLo / h) * 0.5 * height + 1.0;
    if (r.x1 < 0.0 || r.y1 < 0.0 || r.x0 > width || r.y0 > height) return std::nullopt;
    return r;
}

std::vector<std::uint8_t> blockCoverage(const detail::SceneData& data, const Camera& camera,
                                        int width, int height, int block) {
    const int bw = (width + block - 1) / block;
    const int bh = (height + block - 1) / block;
    std::vector<std::uint8_t> covered(static_cast<std::size_t>(bw) * bh, 0);
    if (data.geometry->unbounded) {
        std::fill(covered.begin(), covered.end(), 1);
        return covered;
    }
    for (const auto& [center, radius] : data.geometry->bounds) {
        bool everywhere = false;
        const std::optional<PixelRect> r =
            pixelRectOf(center, radius, camera, width, height, everywhere);
        if (everywhere) {
            std::fill(covered.begin(), covered.end(), 1);
            return covered;
        }
        if (!r) continue;
        const int x0 = std::clamp(static_cast<int>(std::floor(r->x0 / block)), 0, bw - 1);
        const int x1 = std::clamp(static_cast<int>(std::floor(r->x1 / block)), 0, bw - 1);
        const int y0 = std::clamp(static_cast<int>(std::floor(r->y0 / block)), 0, bh - 1);
        const int y1 = std::clamp(static_cast<int>(std::floor(r->y1 / block)), 0, bh - 1);
        for (int by = y0; by <= y1; ++by)
            std::fill(covered.begin() + static_cast<std::ptrdiff_t>(by) * bw + x0,
                      covered.begin() + static_cast<std::ptrdiff_t>(by) * bw + x1 + 1, 1);
    }
    return covered;
}

PrimarySpheres primarySpheres(const detail::SceneData& data, const Camera& camera, int width,
                              int height, int block) {
    PrimarySpheres out;
    if (const char* s = std::getenv("ILLUM_PRIMARY_SPHERES"); s && std::string_view(s) == "off")
        return out;
    const detail::Geometry& g = *data.geometry;
    // One level (no instances), spheres only, few of them.
    if (g.unbounded || g.frameChild != nullptr || g.staticPart != nullptr || g.slots.size() != 1 ||
        g.slots[0].kind != detail::GeometryKind::spheres || g.slots[0].spheres == nullptr)
        return out;
    const detail::SphereSet& spheres = *g.slots[0].spheres;
    if (spheres.radiusD.empty() || spheres.radiusD.size() > PrimarySpheres::kMaxPrimarySpheres)
        return out;
    for (std::size_t p = 0; p < spheres.radiusD.size(); ++p) {
        bool everywhere = false;
        const std::optional<PixelRect> r =
            pixelRectOf(spheres.center[p], spheres.radiusD[p], camera, width, height, everywhere);
        if (everywhere) return PrimarySpheres{};  // the eye at a sphere: Embree's rays
        if (!r) continue;
        out.rects.push_back(*r);
        out.prims.push_back(static_cast<unsigned>(p));
    }
    // Each row of blocks, [y, y + block] in pixels, and the rectangles that meet it (as many
    // as 64 spheres a row otherwise: a grid of 8 × 8 small ones was no faster than Embree).
    const int rows = (height + block - 1) / block;
    out.rowFirst.assign(static_cast<std::size_t>(rows) + 1, 0);
    for (int row = 0; row < rows; ++row) {
        const double y0 = static_cast<double>(row) * block, y1 = y0 + block;
        for (std::size_t i = 0; i < out.rects.size(); ++i)
            if (!(out.rects[i].y1 < y0 || out.rects[i].y0 > y1))
                out.rowRects.push_back(static_cast<std::uint32_t>(i));
        out.rowFirst[static_cast<std::size_t>(row) + 1] =
            static_cast<std::uint32_t>(out.rowRects.size());
    }
    out.spheres = &spheres;
    out.geomID = 0;
    out.intersect = detail::sphereIntersectFunction();
    return out;
}

}  // namespace illum
