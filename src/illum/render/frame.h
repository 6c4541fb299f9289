// SPDX-License-Identifier: Apache-2.0
#pragma once

// The frame's context: what renderInto resolves once per render (its size and sampling, the
// camera, the shading context, which blocks can see anything) and every tile pass reads, from
// any thread. Internal to render; docs/architecture.md follows a pixel through it.

#include <cstdint>
#include <vector>

#include "illum/render/coverage.h"
#include "illum/render/integrator.h"
#include "illum/render/renderer.h"
#include "illum/scene/camera.h"
#include "illum/scene/scene_data.h"

namespace illum {

inline constexpr int kTile = 16;  ///< pixels per tile side
inline constexpr int kBlock = 4;  ///< a packet covers kBlock × kBlock pixels
inline constexpr int kLanes = kBlock * kBlock;

/// The size and sampling of a render: the options' where given, else the scene's output
/// settings; checked (Error on a size outside 1 to 65536, samples not a square, a threshold
/// outside [0, 255]).
struct FrameSettings {
    int width = 0, height = 0;
    int samples = 1;
    int side = 1;  ///< k of the k×k strata of uniform sampling
    bool adaptive = false;
    int threshold = 0;
};
FrameSettings frameSettings(const SceneDescription& description, const RenderOptions& options);

struct Frame {
    /// `aovs`: whether the render writes per-term images (channels beyond the colour).
    Frame(const Scene& scene, const RenderOptions& options, bool aovs);
    Frame(const Frame&) = delete;
    Frame& operator=(const Frame&) = delete;

    const detail::SceneData& data;
    const RenderOptions& options;
    const FrameSettings settings;
    const int width, height;
    const bool aovs;
    const int channels;  ///< PacketOutput channels the passes sum: the colour's, or all
    const bool depthCue;
    const int tileCount;
    const int blocksX, blocksY;
    const Camera camera;
    const ShadingContext context;
    const Rgb miss;
    /// Per block of kBlock × kBlock pixels: 1 where some object's bounds reach (coverage.h).
    const std::vector<std::uint8_t> coverage;
    const PrimarySpheres primary;

    /// Whether the block holding pixel (x, y) may see an object.
    bool covered(int x, int y) const {
        return coverage[static_cast<std::size_t>(y / kBlock) * static_cast<std::size_t>(blocksX) +
                        static_cast<std::size_t>(x / kBlock)] != 0;
    }
};

}  // namespace illum
