// SPDX-License-Identifier: Apache-2.0
// primaryRays and raysAt in 16 float lanes (Float16), compiled with -mavx512f -mavx512dq
// -mavx512bw -mavx512vl (src/CMakeLists.txt) and called only where the CPU has them
// (math/isa.h).
#include "illum/render/rays_lanes.h"

namespace illum {

[[gnu::flatten]] void primaryRaysAvx512(const Camera& camera, int x, int y, double ox, double oy,
                                        RTCRayHit16& packet) {
    detail::primaryRaysLanes<Float16>(camera, x, y, ox, oy, packet);
}

[[gnu::flatten]] void raysAtAvx512(const Camera& camera, int count, const float* px,
                                   const double* py, RTCRayHit16& packet) {
    camera.rawRaysAtLanes<Float16>(count, px, py, packet.ray.org_x, packet.ray.org_y,
                                   packet.ray.org_z, packet.ray.dir_x, packet.ray.dir_y,
                                   packet.ray.dir_z);
}

}  // namespace illum
