// SPDX-License-Identifier: Apache-2.0
// primaryRays in 8 float lanes (Float8), compiled with -mavx2 -mfma (src/CMakeLists.txt) and called
// only where the CPU has them (math/isa.h).
#include "illum/render/rays_lanes.h"

namespace illum {

[[gnu::flatten]] void primaryRaysAvx2(const Camera& camera, int x, int y, double ox, double oy,
                                      RTCRayHit16& packet) {
    detail::primaryRaysLanes<Float8>(camera, x, y, ox, oy, packet);
}

}  // namespace illum
