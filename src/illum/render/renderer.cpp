// SPDX-License-Identifier: Apache-2.0
#include "illum/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "illum/render/coverage.h"
#include "illum/render/integrator.h"
#include "illum/scene/camera.h"
#include "illum/scene/scene_data.h"
#include "illum/util/error.h"

namespace illum {

namespace {

constexpr int kTile = 16;  // pixels per tile side
constexpr int kBlock = 4;  // a packet covers kBlock × kBlock pixels
constexpr int kLanes = kBlock * kBlock;

}  // namespace

namespace {

// The first of PacketOutput's channels holding `aov`, and whether it is a scalar; −1 for the
// AOVs that are always zero so far.
int aovChannel(Aov aov, bool& scalar) {
    scalar = false;
    switch (aov) {
        case Aov::ambient:
            return PacketOutput::kAmbient;
        case Aov::diffuse:
            return PacketOutput::kDiffuse;
        case Aov::specular:
            return PacketOutput::kSpecular;
        case Aov::normal:
            return PacketOutput::kNormal;
        case Aov::depth:
            scalar = true;
            return PacketOutput::kDepth;
        case Aov::s0:
            scalar = true;
            return PacketOutput::kS0;
        case Aov::nDotL:
            scalar = true;
            return PacketOutput::kNDotL;
        case Aov::reflected:
            return PacketOutput::kReflected;
        case Aov::transmitted:
            return PacketOutput::kTransmitted;
    }
    return -1;
}

}  // namespace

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

Image render(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
    Image image;
    renderInto(scene, image, options, stats);
    return image;
}

void renderInto(const Scene& scene, Image& image, const RenderOptions& options, RenderStats* stats,
                std::vector<Image>* aovImages) {
    const auto start = std::chrono::steady_clock::now();
    const detail::SceneData& data = scene.data();
    const SceneDescription& desc = data.description;
    const int width = options.width.value_or(desc.output.width);
    const int height = options.height.value_or(desc.output.height);
    const int samples = options.samples.value_or(desc.output.samples);
    const int k = static_cast<int>(std::lround(std::sqrt(std::max(samples, 1))));
    if (width < 1 || height < 1 || width > 65536 || height > 65536 || k * k != samples)
        throw Error(
            fmt::format("cannot render {}x{} pixels at {} samples per pixel (sizes 1 to "
                        "65536, samples a square k*k)",
                        width, height, samples));
    const Camera camera(desc.camera, width, height);
    const ShadingContext context(data, camera);

    if (image.width != width || image.height != height) image = Image(width, height);
    const bool aovs = !options.aovs.empty() && aovImages;
    if (aovImages) {
        const bool reuse = aovImages->size() == options.aovs.size() &&
                           std::all_of(aovImages->begin(), aovImages->end(), [&](const Image& a) {
                               return a.width == width && a.height == height;
                           });
        if (!reuse) aovImages->assign(options.aovs.size(), Image(width, height));
    }
    const int channels = aovs ? PacketOutput::kCount : 3;
    const bool depthCue = desc.depthCue.has_value();
    const int tileCount = renderTileCount(width, height);
    std::atomic<int> tilesDone{0};
    std::atomic<bool> cancelled{false};
    std::mutex progressMutex;
    std::atomic<std::uint64_t> shadowRaysTraced{0};
    const float invSamples = 1.0f / static_cast<float>(k * k);

    const int blocksX = (width + kBlock - 1) / kBlock;
    const std::vector<std::uint8_t> coverage = blockCoverage(data, camera, width, height, kBlock);
    const Rgb miss = context.missColor();

    const auto renderTile = [&](int tile) {
        if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
            cancelled = true;
            return;
        }
        const auto [x0, y0, x1, y1] = renderTileRect(width, height, tile);
        std::uint64_t shadowRays = 0;
        RTCIntersectContext ictx;
        rtcInitIntersectContext(&ictx);
        ictx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        alignas(64) RTCRayHit16 packet;
        alignas(64) int valid[kLanes];
        initPacket(packet);
        float sum[PacketOutput::kCount][kLanes];
        PacketOutput out;
        out.aovs = aovs;
        PacketOutput missed;
        missed.aovs = aovs;
        for (int lane = 0; lane < kLanes; ++lane) missed.setMiss(lane, miss, depthCue);
        // Writes lane sums (divided by the sample count) to the image and the AOV images.
        const auto writePixel = [&](int x, int y, const float(*values)[kLanes], int lane,
                                    float scale) {
            float* p = image.at(x, y);
            for (int c = 0; c < 3; ++c) p[c] = values[PacketOutput::kColor + c][lane] * scale;
            if (!aovs) return;
            for (std::size_t a = 0; a < options.aovs.size(); ++a) {
                bool scalar = false;
                const int channel = aovChannel(options.aovs[a], scalar);
                float* q = (*aovImages)[a].at(x, y);
                for (int c = 0; c < 3; ++c)
                    q[c] = channel < 0 ? 0.0f : values[channel + (scalar ? 0 : c)][lane] * scale;
            }
        };
        // Writes a block's lanes (all lane 0's value where `one`), clipped to the tile: the
        // colour row by row, then the AOVs pixel by pixel.
        const int xEnd = x1, yEnd = y1;  // a lambda may not capture structured bindings (clang)
        const auto writeBlock = [&](int bx, int by, const float(*values)[kLanes], float scale,
                                    bool one) {
            const int w = std::min(kBlock, xEnd - bx);
            const int h = std::min(kBlock, yEnd - by);
            for (int row = 0; row < h; ++row) {
                float* p = image.at(bx, by + row);
                for (int i = 0; i < w; ++i) {
                    const int lane = one ? 0 : row * kBlock + i;
                    for (int c = 0; c < 3; ++c)
                        p[3 * i + c] = values[PacketOutput::kColor + c][lane] * scale;
                }
            }
            if (!aovs) return;
            for (int row = 0; row < h; ++row)
                for (int i = 0; i < w; ++i)
                    writePixel(bx + i, by + row, values, one ? 0 : row * kBlock + i, scale);
        };
        for (int by = y0; by < y1; by += kBlock) {
            // Within a tile too: at many samples per pixel one tile can take long.
            if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
                cancelled = true;
                return;
            }
            for (int bx = x0; bx < x1; bx += kBlock) {
                if (!coverage[static_cast<std::size_t>(by / kBlock) * blocksX + bx / kBlock]) {
                    // No object's bounds reach this block: background only, nothing to trace.
                    writeBlock(bx, by, missed.value, 1.0f, true);
                    continue;
                }
                for (int c = 0; c < channels; ++c)
                    for (int lane = 0; lane < kLanes; ++lane) sum[c][lane] = 0.0f;
                for (int lane = 0; lane < kLanes; ++lane)
                    valid[lane] = (bx + lane % kBlock < x1 && by + lane / kBlock < y1) ? -1 : 0;
                for (int sy = 0; sy < k; ++sy) {
                    for (int sx = 0; sx < k; ++sx) {
                        // Stratified k×k: sample (sx, sy) at the centre of its stratum.
                        const double ox = (sx + 0.5) / k;
                        const double oy = (sy + 0.5) / k;
                        const float px[kBlock] = {
                            static_cast<float>(bx + ox), static_cast<float>(bx + 1 + ox),
                            static_cast<float>(bx + 2 + ox), static_cast<float>(bx + 3 + ox)};
                        const double py[kBlock] = {by + oy, by + 1 + oy, by + 2 + oy, by + 3 + oy};
                        primaryRays(camera, px, py, packet);
                        rtcIntersect16(valid, data.geometry->scene, &ictx, &packet);
                        std::memcpy(out.value, missed.value, sizeof(float) * kLanes * channels);
                        context.shadePacket(packet, valid, out, shadowRays);
                        for (int c = 0; c < channels; ++c)
                            for (int lane = 0; lane < kLanes; ++lane)
                                sum[c][lane] += out.value[c][lane];
                    }
                }
                writeBlock(bx, by, sum, invSamples, false);
            }
        }
        shadowRaysTraced += shadowRays;
        if (options.tileDone) options.tileDone(tile);
        const int done = ++tilesDone;
        if (options.progress && (done % 64 == 0 || done == tileCount)) {
            const std::lock_guard lock(progressMutex);
            options.progress(static_cast<double>(done) / tileCount);
        }
    };

    const auto run = [&] {
        if (options.nextTile) {
            // Tiles handed out from elsewhere: as many takers as the arena has threads.
            const int takers = tbb::this_task_arena::max_concurrency();
            tbb::parallel_for(0, takers, [&](int) {
                for (int t = options.nextTile(); t >= 0 && !cancelled; t = options.nextTile())
                    renderTile(t);
            });
            return;
        }
        tbb::parallel_for(tbb::blocked_range<int>(0, tileCount),
                          [&](const tbb::blocked_range<int>& r) {
                              for (int t = r.begin(); t != r.end(); ++t) renderTile(t);
                          });
    };
    if (options.threads > 0) {
        tbb::task_arena arena(options.threads);
        arena.execute(run);
    } else {
        run();
    }
    if (cancelled) throw Error("interrupted");

    if (stats) {
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        stats->primaryRays = static_cast<std::uint64_t>(width) * height * k * k;
        stats->shadowRays = shadowRaysTraced;
    }
}

}  // namespace illum
