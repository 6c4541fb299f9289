// SPDX-License-Identifier: Apache-2.0
// The sphere callbacks in 8 float lanes (Float8), compiled with the flags of sources.cmake
// and installed only where the CPU has them (math/isa.h).
#include "illum/scene/sphere_lanes.h"

namespace illum::detail {

[[gnu::flatten]] void sphereIntersectAvx2(const RTCIntersectFunctionNArguments* args) {
    sphereIntersectCallback<Float8>(args);
}

[[gnu::flatten]] void sphereOccludedAvx2(const RTCOccludedFunctionNArguments* args) {
    sphereOccludedCallback<Float8>(args);
}

}  // namespace illum::detail
