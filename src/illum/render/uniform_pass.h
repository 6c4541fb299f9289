// SPDX-License-Identifier: Apache-2.0
#pragma once

// Uniform sampling, the pass of a render that is not adaptive: every pixel of a tile takes
// k×k stratified samples, blocks no object reaches the background at once. Internal to render.

#include "illum/render/film.h"
#include "illum/render/frame.h"
#include "illum/render/tile_scheduler.h"
#include "illum/render/tile_tracer.h"

namespace illum {

class UniformPass {
  public:
    struct Work {
        explicit Work(const Frame& frame) : tracer(frame) {}
        TileTracer tracer;
    };

    UniformPass(const Frame& frame, const Film& film, TileScheduler& scheduler)
        : frame_(frame), film_(film), scheduler_(scheduler) {}

    void operator()(Work& w, int tile) const {
        if (scheduler_.stopped()) return;
        const int k = frame_.settings.side;
        const auto [x0, y0, x1, y1] = renderTileRect(frame_.width, frame_.height, tile);
        for (int by = y0; by < y1; by += kBlock) {
            // Within a tile too: at many samples per pixel one tile can take long.
            if (scheduler_.stopped()) return;
            for (int bx = x0; bx < x1; bx += kBlock) {
                if (!frame_.covered(bx, by)) {
                    // No object's bounds reach this block: background only, nothing to trace.
                    film_.writeBlock(w.tracer.missed.value, bx, by, x1, y1, 1.0f, true, k * k);
                    continue;
                }
                film_.writeBlock(w.tracer.block(bx, by, x1, y1, k), bx, by, x1, y1,
                                 1.0f / static_cast<float>(k * k), false, k * k);
            }
        }
        scheduler_.finishTile(w.tracer, tile, true);
    }

  private:
    const Frame& frame_;
    const Film& film_;
    TileScheduler& scheduler_;
};

}  // namespace illum
