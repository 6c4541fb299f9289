// SPDX-License-Identifier: Apache-2.0
#pragma once

// Screen-space culling: which blocks of pixels can see any object at all. Each finite
// object's bounding sphere is projected to a conservative pixel rectangle; blocks outside
// every rectangle see only the background, and no ray needs tracing there. Intersection
// itself stays Embree's, but for the primary rays of a small scene of spheres only
// (primarySpheres): there the rectangles of the spheres name those a block's rays may hit, and
// the spheres' own intersection (scene/analytic_shapes.h, the callback Embree would call) is
// called for them.

#include <embree3/rtcore.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "illum/scene/camera.h"
#include "illum/scene/scene_data.h"

namespace illum {

/// A conservative pixel rectangle, in pixel coordinates (a pixel (x, y) spans [x, x + 1) ×
/// [y, y + 1)), with a pixel of slack against rounding.
struct PixelRect {
    double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

/// Where the sphere (center, radius) can be seen: its rectangle; nothing where it lies wholly
/// behind the eye; `everywhere` set (and nothing returned) where it reaches the eye plane and
/// may cover any pixel.
std::optional<PixelRect> pixelRectOf(const Vec3& center, double radius, const Camera& camera,
                                     int width, int height, bool& everywhere);

/// One flag per block of `block` × `block` pixels, row-major: 1 where a ray may hit something.
std::vector<std::uint8_t> blockCoverage(const detail::SceneData& data, const Camera& camera,
                                        int width, int height, int block);

/// The primary rays of a scene whose only geometry is at most kMaxPrimarySpheres spheres (one
/// level, none reaching the eye plane): each sphere's rectangle, and for each row of blocks of
/// `block` × `block` pixels the rectangles that meet it, for a packet to be tested against the
/// spheres whose rectangle meets its block (adaptive refinement's packets, scattered over a
/// tile: its tile), in their order, with the callback Embree would call. The hits are those of
/// Embree's traversal, bit for bit (the callback decides each hit either way; Embree only skips the
/// spheres a ray's box test rules out). `spheres` null: the scene is not one of those (or
/// `ILLUM_PRIMARY_SPHERES=off`, for tests and benchmarks): its primary rays go through Embree.
struct PrimarySpheres {
    static constexpr std::size_t kMaxPrimarySpheres = 64;
    const detail::SphereSet* spheres = nullptr;
    unsigned geomID = 0;
    RTCIntersectFunctionN intersect = nullptr;
    std::vector<PixelRect> rects;  ///< the spheres seen, in the order of `prims`
    std::vector<unsigned> prims;
    /// Block row r's rectangles: indices into `rects`, ascending, rowRects[rowFirst[r]] to
    /// rowRects[rowFirst[r + 1]] (exclusive).
    std::vector<std::uint32_t> rowFirst, rowRects;
};

PrimarySpheres primarySpheres(const detail::SceneData& data, const Camera& camera, int width,
                              int height, int block);

}  // namespace illum
