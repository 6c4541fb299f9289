// SPDX-License-Identifier: Apache-2.0
#include "illum/render/limits.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

namespace illum {

namespace {

// Per element, from S2's measured memory (bench/): Embree's BVH and vertex copy take
// about 67 bytes per triangle; the index, position and normal arrays 12 + 12 + 12.
constexpr double kBytesPerTriangle = 80.0;
constexpr double kBytesPerVertex = 24.0;
constexpr double kGouraudBytesPerVertex = 72.0;
// A point's or segment's FLOAT4 vertices (one or two), material, object and colour, and
// Embree's BVH over it: about a triangle's.
constexpr double kBytesPerPointOrSegment = 80.0;
// A pessimistic rate: rays per second per thread, shading included (S1 and S2 run far faster).
constexpr double kRaysPerSecondPerThread = 4e6;

}  // namespace

ResourceEstimate estimateRender(const SceneDescription& scene, int width, int height, int samples,
                                int aovs, int threads) {
    ResourceEstimate e;
    const double pixels = static_cast<double>(width) * static_cast<double>(height);
    // The float image and the AOVs (3 floats a pixel each), the 8-bit copy and the PNG.
    double bytes = pixels * 12.0 * (1.0 + aovs) + pixels * 6.0;
    for (const ObjectDescription& o : scene.objects) {
        if (!o.mesh) continue;
        bytes += kBytesPerTriangle * static_cast<double>(o.mesh->triangleCount()) +
                 kBytesPerVertex * static_cast<double>(o.mesh->vertexCount()) +
                 kBytesPerPointOrSegment *
                     static_cast<double>(o.mesh->points.size() + o.mesh->segmentCount());
        const ShadingMode mode = o.shading.value_or(scene.shading);
        if (mode == ShadingMode::gouraud)
            bytes += kGouraudBytesPerVertex * static_cast<double>(o.mesh->vertexCount());
    }
    e.bytes = static_cast<std::uint64_t>(bytes);
    // Every primary ray hits, every light sends a shadow ray, mirrors and glass branch in two
    // at every level (bounded by max_depth).
    bool secondary = false;
    for (const Material& m : scene.materials)
        secondary =
            secondary || m.reflection != Rgb(0.0) || m.transmission != Rgb(0.0) || m.opacity < 1.0;
    const double perHit = 1.0 + (scene.shadows ? static_cast<double>(scene.lights.size()) : 0.0);
    double tree = 1.0;
    if (secondary)
        for (int level = 1; level <= scene.maxDepth && level <= 8; ++level)
            tree += static_cast<double>(1u << level);
    const double rays = pixels * samples * perHit * tree;
    e.rays = static_cast<std::uint64_t>(std::min(rays, 1.8e19));
    e.seconds = rays / (kRaysPerSecondPerThread * std::max(threads, 1));
    return e;
}

std::uint64_t availableMemory() {
    std::ifstream meminfo("/proc/meminfo");
    std::string line;
    while (std::getline(meminfo, line)) {
        std::istringstream words(line);
        std::string key;
        std::uint64_t kib = 0;
        if (words >> key >> kib && key == "MemAvailable:") return kib * 1024;
    }
    return 0;
}

}  // namespace illum
