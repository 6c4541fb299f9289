// SPDX-License-Identifier: Apache-2.0
// renderInto: the frame's context (frame.h), its film (film.h), and the tile scheduler
// (tile_scheduler.h) running the sampling policy's pass over the tiles: uniform
// (uniform_pass.h) or adaptive (adaptive.h), each tracing through a thread's tile tracer
// (tile_tracer.h). docs/architecture.md follows a pixel through them.
#include "illum/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <vector>

#include <tbb/task_arena.h>

#include "illum/render/adaptive.h"
#include "illum/render/film.h"
#include "illum/render/frame.h"
#include "illum/render/tile_scheduler.h"
#include "illum/render/uniform_pass.h"
#include "illum/util/error.h"

namespace illum {

namespace {

// Sizes the image, and the AOV images where asked for, to the frame (their memory reused where
// they have its size already).
void prepareImages(const Frame& frame, Image& image, std::vector<Image>* aovImages) {
    if (image.width != frame.width || image.height != frame.height)
        image = Image(frame.width, frame.height);
    if (!aovImages) return;
    const std::size_t count = frame.options.aovs.size();
    const bool reuse = aovImages->size() == count &&
                       std::all_of(aovImages->begin(), aovImages->end(), [&](const Image& a) {
                           return a.width == frame.width && a.height == frame.height;
                       });
    if (!reuse) aovImages->assign(count, Image(frame.width, frame.height));
}

}  // namespace

Image render(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
    Image image;
    renderInto(scene, image, options, stats);
    return image;
}

void renderInto(const Scene& scene, Image& image, const RenderOptions& options, RenderStats* stats,
                std::vector<Image>* aovImages) {
    const auto start = std::chrono::steady_clock::now();
    const Frame frame(scene, options, !options.aovs.empty() && aovImages);
    prepareImages(frame, image, aovImages);
    const Film film(frame, image, aovImages);
    const bool adaptive = frame.settings.adaptive;
    // Adaptive sampling takes two passes over the tiles: the first sample, then refinement.
    TileScheduler scheduler(frame, adaptive ? 2 : 1);
    std::optional<AdaptiveSampler> sampler;
    if (adaptive) sampler.emplace(frame, film, scheduler);
    const auto run = [&] {
        if (sampler)
            sampler->run();
        else
            scheduler.forEachTile<UniformPass::Work>(UniformPass(frame, film, scheduler));
    };
    if (options.threads > 0) {
        tbb::task_arena arena(options.threads);
        arena.execute(run);
    } else {
        run();
    }
    if (scheduler.cancelled()) throw Error("interrupted");

    if (stats) {
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const auto pixels =
            static_cast<std::uint64_t>(frame.width) * static_cast<std::uint64_t>(frame.height);
        const int k = frame.settings.side;
        stats->refinedPixels = sampler ? sampler->refinedPixels() : 0;
        stats->primaryRays =
            sampler ? pixels + sampler->refinedRays() : pixels * static_cast<std::uint64_t>(k * k);
        stats->shadowRays = scheduler.shadowRays();
    }
}

}  // namespace illum
