#include "illum/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "illum/render/coverage.h"
#include "illum/render/hit.h"
#include "illum/scene/camera.h"
#include "illum/scene/scene_data.h"
#include "illum/util/error.h"

namespace illum {

namespace {

constexpr int kTile = 16;  // pixels per tile side
constexpr int kBlock = 4;  // a packet covers kBlock × kBlock pixels
constexpr int kLanes = kBlock * kBlock;

}  // namespace

Image render(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
    Image image;
    renderInto(scene, image, options, stats);
    return image;
}

void renderInto(const Scene& scene, Image& image, const RenderOptions& options,
                RenderStats* stats) {
    const auto start = std::chrono::steady_clock::now();
    const detail::SceneData& data = scene.data();
    const SceneDescription& desc = data.description;
    const int width = desc.output.width;
    const int height = desc.output.height;
    const int k = static_cast<int>(std::lround(std::sqrt(desc.output.samples)));
    const Camera camera(desc.camera, width, height);
    const ShadingContext context(data, camera);

    if (image.width != width || image.height != height) image = Image(width, height);
    const int tilesX = (width + kTile - 1) / kTile;
    const int tilesY = (height + kTile - 1) / kTile;
    const int tileCount = tilesX * tilesY;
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
        const int x0 = (tile % tilesX) * kTile;
        const int y0 = (tile / tilesX) * kTile;
        const int x1 = std::min(x0 + kTile, width);
        const int y1 = std::min(y0 + kTile, height);
        std::uint64_t shadowRays = 0;
        RTCIntersectContext ictx;
        rtcInitIntersectContext(&ictx);
        ictx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        alignas(64) RTCRayHit16 packet;
        alignas(64) int valid[kLanes];
        initPacket(packet);
        float sumR[kLanes], sumG[kLanes], sumB[kLanes];
        PacketColors colors;
        const auto missR = static_cast<float>(miss.r);
        const auto missG = static_cast<float>(miss.g);
        const auto missB = static_cast<float>(miss.b);
        for (int by = y0; by < y1; by += kBlock) {
            for (int bx = x0; bx < x1; bx += kBlock) {
                if (!coverage[static_cast<std::size_t>(by / kBlock) * blocksX + bx / kBlock]) {
                    // No object's bounds reach this block: background only, nothing to trace.
                    for (int y = by; y < std::min(by + kBlock, y1); ++y)
                        for (int x = bx; x < std::min(bx + kBlock, x1); ++x) {
                            float* p = image.at(x, y);
                            p[0] = missR;
                            p[1] = missG;
                            p[2] = missB;
                        }
                    continue;
                }
                for (int lane = 0; lane < kLanes; ++lane)
                    sumR[lane] = sumG[lane] = sumB[lane] = 0.0f;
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
                        for (int row = 0; row < kBlock; ++row) {
                            const int l = row * kBlock;
                            camera.rawRays4(px, by + row + oy, &packet.ray.org_x[l],
                                            &packet.ray.org_y[l], &packet.ray.org_z[l],
                                            &packet.ray.dir_x[l], &packet.ray.dir_y[l],
                                            &packet.ray.dir_z[l]);
                        }
                        resetPacketHits(packet);
                        rtcIntersect16(valid, data.scene, &ictx, &packet);
                        for (int lane = 0; lane < kLanes; ++lane) {
                            colors.r[lane] = missR;
                            colors.g[lane] = missG;
                            colors.b[lane] = missB;
                        }
                        context.shadePacket(packet, valid, colors, shadowRays);
                        for (int lane = 0; lane < kLanes; ++lane) {
                            sumR[lane] += colors.r[lane];
                            sumG[lane] += colors.g[lane];
                            sumB[lane] += colors.b[lane];
                        }
                    }
                }
                for (int lane = 0; lane < kLanes; ++lane) {
                    if (!valid[lane]) continue;
                    float* p = image.at(bx + lane % kBlock, by + lane / kBlock);
                    p[0] = sumR[lane] * invSamples;
                    p[1] = sumG[lane] * invSamples;
                    p[2] = sumB[lane] * invSamples;
                }
            }
        }
        shadowRaysTraced += shadowRays;
        const int done = ++tilesDone;
        if (options.progress && (done % 64 == 0 || done == tileCount)) {
            const std::lock_guard lock(progressMutex);
            options.progress(static_cast<double>(done) / tileCount);
        }
    };

    const auto run = [&] {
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
