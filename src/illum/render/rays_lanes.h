// SPDX-License-Identifier: Apache-2.0
#pragma once

// primaryRays in the lanes of `Real` (Float8, Float16), for render/rays_avx2.cpp and
// render/rays_avx512.cpp only: their entry points are flattened (render/shade_lanes.h says
// why). Internal to render.

#include <limits>

#include "illum/render/packet.h"
#include "illum/scene/camera_lanes.h"

namespace illum::detail {

template <typename Real>
inline void primaryRaysLanes(const Camera& camera, int x, int y, double ox, double oy,
                             RTCRayHit16& packet) {
    constexpr int kW = kLaneCount<Real>;
    using Mask = MaskOf<Real>;
    camera.rawRaysBlockLanes<Real>(x, y, ox, oy, packet.ray.org_x, packet.ray.org_y,
                                   packet.ray.org_z, packet.ray.dir_x, packet.ray.dir_y,
                                   packet.ray.dir_z);
    // resetPacketHits, a vector at a time.
    const Real infinity = splat<Real>(std::numeric_limits<float>::infinity());
    const Mask invalid = Mask{} + static_cast<int>(RTC_INVALID_GEOMETRY_ID);
    for (int at = 0; at < 16; at += kW) {
        storeLanes(&packet.ray.tnear[at], Real{});
        storeLanes(&packet.ray.tfar[at], infinity);
        std::memcpy(&packet.hit.geomID[at], &invalid, sizeof invalid);
        std::memcpy(&packet.hit.instID[0][at], &invalid, sizeof invalid);
    }
}

}  // namespace illum::detail
