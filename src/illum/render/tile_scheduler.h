// SPDX-License-Identifier: Apache-2.0
#pragma once

// The tile scheduler: hands a frame's tiles to oneTBB's threads (or takes them from
// RenderOptions::nextTile), one thread's work state for a run of tiles, and keeps the
// frame's progress, cancellation and shadow-ray count. A pass is a function of (work, tile),
// chosen once for the run; the image does not depend on which thread renders which tile.
// Internal to render.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cstdint>
#include <mutex>

#include "illum/render/frame.h"

namespace illum {

class TileScheduler {
  public:
    /// `passes`: how many times each tile is visited (adaptive sampling's two passes).
    TileScheduler(const Frame& frame, int passes) : frame_(frame), passes_(passes) {}

    /// Whether the render was cancelled (RenderOptions::cancel), checked now.
    bool stopped() {
        if (frame_.options.cancel && frame_.options.cancel->load(std::memory_order_relaxed))
            cancelled_ = true;
        return cancelled_.load(std::memory_order_relaxed);
    }
    bool cancelled() const { return cancelled_; }
    std::uint64_t shadowRays() const { return shadowRays_; }

    /// Counts a tile of `tracer`'s thread as done; `last`: its last pass (RenderOptions::tileDone).
    template <typename Tracer>
    void finishTile(Tracer& tracer, int tile, bool last) {
        if (last && frame_.options.tileDone) frame_.options.tileDone(tile);
        ++tracer.tiles;
        countTiles(tracer, false);
    }

    /// Renders every tile with pass(work, tile), one Work(frame) for a run of tiles (its
    /// `tracer` counts them).
    template <typename Work, typename Pass>
    void forEachTile(const Pass& pass) {
        if (frame_.options.nextTile) {
            // Tiles handed out from elsewhere: as many takers as the arena has threads.
            const int takers = tbb::this_task_arena::max_concurrency();
            tbb::parallel_for(0, takers, [&](int) {
                Work w(frame_);
                for (int t = frame_.options.nextTile(); t >= 0 && !cancelled_;
                     t = frame_.options.nextTile())
                    pass(w, t);
                countTiles(w.tracer, true);
            });
            return;
        }
        tbb::parallel_for(tbb::blocked_range<int>(0, frame_.tileCount),
                          [&](const tbb::blocked_range<int>& r) {
                              Work w(frame_);
                              for (int t = r.begin(); t != r.end(); ++t) pass(w, t);
                              countTiles(w.tracer, true);
                          });
    }

  private:
    /// Adds a thread's finished tiles and shadow rays to the totals, 16 tiles at a time (and
    /// all at the end of a run), reporting progress at each 64 tiles and at the end.
    template <typename Tracer>
    void countTiles(Tracer& tracer, bool all) {
        if (tracer.tiles == 0 || (!all && tracer.tiles < 16)) return;
        shadowRays_ += tracer.shadowRays;
        tracer.shadowRays = 0;
        const int n = tracer.tiles;
        tracer.tiles = 0;
        const int done = tilesDone_.fetch_add(n) + n;
        const int total = passes_ * frame_.tileCount;
        if (frame_.options.progress && ((done - n) / 64 != done / 64 || done == total)) {
            const std::lock_guard lock(progressMutex_);
            frame_.options.progress(static_cast<double>(done) / total);
        }
    }

    const Frame& frame_;
    const int passes_;
    // A cache line each: tiles write the counters while every block reads `cancelled_`.
    alignas(64) std::atomic<int> tilesDone_{0};
    alignas(64) std::atomic<bool> cancelled_{false};
    alignas(64) std::atomic<std::uint64_t> shadowRays_{0};
    std::mutex progressMutex_;
};

}  // namespace illum
