// SPDX-License-Identifier: Apache-2.0
#pragma once

// Screen-space culling: which blocks of pixels can see any object at all. Each finite
// object's bounding sphere is projected to a conservative pixel rectangle; blocks outside
// every rectangle see only the background, and no ray needs tracing there. (Intersection
// itself stays Embree's; this only proves misses.)

#include <cstdint>
#include <vector>

#include "illum/scene/camera.h"
#include "illum/scene/scene_data.h"

namespace illum {

/// One flag per block of `block` × `block` pixels, row-major: 1 where a ray may hit something.
std::vector<std::uint8_t> blockCoverage(const detail::SceneData& data, const Camera& camera,
                                        int width, int height, int block);

}  // namespace illum
