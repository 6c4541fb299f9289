// SPDX-License-Identifier: Apache-2.0
// The sphere callbacks in 16 float lanes (Float16), compiled with the flags of sources.cmake
// and installed only where the CPU has them (math/isa.h).
#include "illum/scene/sphere_lanes.h"

namespace illum::detail {

[[gnu::flatten]] void sphereIntersectAvx512(const RTCIntersectFunctionNArguments* args) {
    sphereIntersectCallback<Float16>(args);
}

[[gnu::flatten]] void sphereOccludedAvx512(const RTCOccludedFunctionNArguments* args) {
    sphereOccludedCallback<Float16>(args);
}

}  // namespace illum::detail
