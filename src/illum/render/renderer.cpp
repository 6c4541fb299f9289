#include "illum/render/renderer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "illum/render/hit.h"
#include "illum/scene/camera.h"
#include "illum/scene/scene_data.h"
#include "illum/shading/depth_cue.h"
#include "illum/shading/terms.h"
#include "illum/util/error.h"

namespace illum {

namespace {

constexpr int kTile = 16;  // pixels per tile side
constexpr int kBlock = 4;  // a packet covers kBlock × kBlock pixels
constexpr int kLanes = kBlock * kBlock;

struct Counters {
    std::atomic<std::uint64_t> shadowRays{0};
};

}  // namespace

Image render(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
    const auto start = std::chrono::steady_clock::now();
    const detail::SceneData& data = scene.data();
    const SceneDescription& desc = data.description;
    const int width = desc.output.width;
    const int height = desc.output.height;
    const int k = static_cast<int>(std::lround(std::sqrt(desc.output.samples)));
    const Camera camera(desc.camera, width, height);
    const ShadingContext context(data, camera);

    Image image(width, height);
    const int tilesX = (width + kTile - 1) / kTile;
    const int tilesY = (height + kTile - 1) / kTile;
    const int tileCount = tilesX * tilesY;
    std::atomic<int> tilesDone{0};
    std::atomic<bool> cancelled{false};
    std::mutex progressMutex;
    Counters counters;
    const float invSamples = 1.0f / static_cast<float>(k * k);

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
        std::array<Ray, kLanes> rays;
        std::array<Rgb, kLanes> sum;
        for (int by = y0; by < y1; by += kBlock) {
            for (int bx = x0; bx < x1; bx += kBlock) {
                sum.fill(Rgb(0.0));
                for (int sy = 0; sy < k; ++sy) {
                    for (int sx = 0; sx < k; ++sx) {
                        // Stratified k×k: sample (sx, sy) at the centre of its stratum.
                        const double ox = (sx + 0.5) / k;
                        const double oy = (sy + 0.5) / k;
                        for (int lane = 0; lane < kLanes; ++lane) {
                            const int x = bx + lane % kBlock;
                            const int y = by + lane / kBlock;
                            if (x >= x1 || y >= y1) {
                                valid[lane] = 0;
                                continue;
                            }
                            valid[lane] = -1;
                            rays[lane] = camera.ray(x + ox, y + oy);
                            setPacketRay(packet, lane, rays[lane]);
                        }
                        rtcIntersect16(valid, data.scene, &ictx, &packet);
                        for (int lane = 0; lane < kLanes; ++lane) {
                            if (!valid[lane]) continue;
                            const unsigned geomID = packet.hit.geomID[lane];
                            if (geomID == RTC_INVALID_GEOMETRY_ID) {
                                sum[lane] += context.missColor();
                                continue;
                            }
                            const Hit hit{geomID, packet.hit.primID[lane], packet.ray.tfar[lane]};
                            sum[lane] += context.shadePrimary(rays[lane], hit, shadowRays);
                        }
                    }
                }
                for (int lane = 0; lane < kLanes; ++lane) {
                    const int x = bx + lane % kBlock;
                    const int y = by + lane / kBlock;
                    if (x >= x1 || y >= y1) continue;
                    float* p = image.at(x, y);
                    p[0] = static_cast<float>(sum[lane].r) * invSamples;
                    p[1] = static_cast<float>(sum[lane].g) * invSamples;
                    p[2] = static_cast<float>(sum[lane].b) * invSamples;
                }
            }
        }
        counters.shadowRays += shadowRays;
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
        stats->shadowRays = counters.shadowRays;
    }
    return image;
}

}  // namespace illum
