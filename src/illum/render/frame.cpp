// SPDX-License-Identifier: Apache-2.0
#include "illum/render/frame.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "illum/util/error.h"

namespace illum {

FrameSettings frameSettings(const SceneDescription& description, const RenderOptions& options) {
    FrameSettings s;
    s.width = options.width.value_or(description.output.width);
    s.height = options.height.value_or(description.output.height);
    s.samples = options.samples.value_or(description.output.samples);
    s.adaptive = options.adaptive.value_or(description.output.adaptive);
    s.threshold = options.adaptiveThreshold.value_or(description.output.adaptiveThreshold);
    s.side = static_cast<int>(std::lround(std::sqrt(std::max(s.samples, 1))));
    if (s.width < 1 || s.height < 1 || s.width > 65536 || s.height > 65536 ||
        s.side * s.side != s.samples)
        throw Error(
            fmt::format("cannot render {}x{} pixels at {} samples per pixel (sizes 1 to "
                        "65536, samples a square k*k)",
                        s.width, s.height, s.samples));
    if (s.threshold < 0 || s.threshold > 255)
        throw Error(fmt::format("adaptive_threshold must be in [0, 255] (got {})", s.threshold));
    return s;
}

Frame::Frame(const Scene& scene, const RenderOptions& renderOptions, bool withAovs)
    : data(scene.data()),
      options(renderOptions),
      settings(frameSettings(data.description, renderOptions)),
      width(settings.width),
      height(settings.height),
      aovs(withAovs),
      channels(withAovs ? PacketOutput::kCount : 3),
      depthCue(data.description.depthCue.has_value()),
      tileCount(renderTileCount(width, height)),
      blocksX((width + kBlock - 1) / kBlock),
      blocksY((height + kBlock - 1) / kBlock),
      camera(data.description.camera, width, height),
      context(data, camera),
      miss(context.missColor()),
      coverage(blockCoverage(data, camera, width, height, kBlock)),
      primary(primarySpheres(data, camera, width, height, kBlock)) {}

int renderTileCount(int width, int height) {
    return ((width + kTile - 1) / kTile) * ((height + kTile - 1) / kTile);
}

RenderTile renderTileRect(int width, int height, int tile) {
    const int tilesX = (width + kTile - 1) / kTile;
    RenderTile r;
    r.x0 = (tile % tilesX) * kTile;
    r.y0 = (tile / tilesX) * kTile;
    r.x1 = std::min(r.x0 + kTile, width);
    r.y1 = std::min(r.y0 + kTile, height);
    return r;
}

}  // namespace illum
