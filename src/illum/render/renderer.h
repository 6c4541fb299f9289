// SPDX-License-Identifier: Apache-2.0
#pragma once

// Rendering a built scene into a linear float image: primary rays in Embree packets, tiles in
// parallel on oneTBB. The image is the same, bit for bit, for any thread count.

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "illum/image/aov.h"
#include "illum/image/image.h"
#include "illum/scene/scene.h"

namespace illum {

struct RenderOptions {
    int threads = 0;  ///< 0: every core
    /// Called now and then with the fraction done, from any thread (calls are serialised).
    std::function<void(double)> progress;
    /// Set to true from elsewhere to stop early; render() then throws Error("interrupted").
    const std::atomic<bool>* cancel = nullptr;
    /// Per-term images to make besides the colour (see renderInto).
    std::vector<Aov> aovs;
    /// The image size and samples per pixel, instead of the scene's output settings (a
    /// viewer's preview, a library caller's size); checked like the scene's.
    std::optional<int> width, height, samples;
    /// Adaptive anti-aliasing and its threshold, instead of the scene's output settings.
    std::optional<bool> adaptive;
    std::optional<int> adaptiveThreshold;
    /// Some tiles only (distributed rendering): the render's threads take the tiles to render
    /// from here, concurrently, until it returns −1; the pixels of the other tiles are left as
    /// they were. A tile's pixels are the same however the tiles are handed out. Also how
    /// `illum render` orders a still's tiles top to bottom (TileRowsInOrder, tile_rows.h).
    std::function<int()> nextTile;
    /// With nextTile: called once each tile is written, from the thread that rendered it.
    std::function<void(int)> tileDone;
};

/// The samples adaptive sampling takes at a refined pixel for the `samples` setting: samples
/// itself (k×k), or 9 (3×3) where it is 1.
constexpr int adaptiveRefinedSamples(int samples) { return samples > 1 ? samples : 9; }
/// Whether refined pixels take their samples in two stages (samples: 1, 3×3 strata): the four
/// corner strata, kAdaptiveFirstStage samples with the centre, then the other four where those
/// differ.
constexpr bool adaptiveStaged(int samples) { return adaptiveRefinedSamples(samples) == 9; }
constexpr int kAdaptiveFirstStage = 5;

/// The tiles renderInto cuts a width × height image into, in row-major order.
struct RenderTile {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< pixels [x0, x1) × [y0, y1)
};
int renderTileCount(int width, int height);
RenderTile renderTileRect(int width, int height, int tile);

struct RenderStats {
    double seconds = 0.0;
    std::uint64_t primaryRays = 0;
    std::uint64_t refinedPixels = 0;  ///< adaptive: the pixels given more than one sample
    std::uint64_t shadowRays = 0;
};

/// Renders `scene` at its output settings (width, height, samples).
Image render(const Scene& scene, const RenderOptions& options = {}, RenderStats* stats = nullptr);

/// The same into `image`, reusing its memory when it already has the right size (a viewer or
/// a benchmark rendering frame after frame). With options.aovs, `aovImages` receives one image
/// per AOV, in that order, filtered like the colour (scalar AOVs in all three channels); images
/// it holds already at the right size and count are reused too.
void renderInto(const Scene& scene, Image& image, const RenderOptions& options = {},
                RenderStats* stats = nullptr, std::vector<Image>* aovImages = nullptr);

}  // namespace illum
