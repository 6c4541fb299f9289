// SPDX-License-Identifier: Apache-2.0
#pragma once

// What a render will cost, estimated before anything large is allocated: its memory (images,
// meshes' BVH and per-frame tables) and its time (rays traced at a conservative rate), for
// the command line's limits (docs/errors.md, "Limits").

#include <cstdint>

#include "illum/scene/scene_description.h"

namespace illum {

struct ResourceEstimate {
    std::uint64_t bytes = 0;  ///< peak memory the render adds, roughly
    std::uint64_t rays = 0;   ///< primary, shadow and secondary rays, at most
    double seconds = 0.0;     ///< on `threads` threads, at a pessimistic rate
};

/// The estimate for rendering `scene` at `width` × `height` and `samples` per pixel with
/// `aovs` per-term images on `threads` threads.
ResourceEstimate estimateRender(const SceneDescription& scene, int width, int height, int samples,
                                int aovs, int threads);

/// The memory the system can give without swapping (MemAvailable), in bytes; 0 if unknown.
std::uint64_t availableMemory();

}  // namespace illum
