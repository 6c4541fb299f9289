// SPDX-License-Identifier: Apache-2.0
#include "illum/render/tile_rows.h"

#include "illum/render/renderer.h"

namespace illum {

TileRowsInOrder::TileRowsInOrder(int width, int height)
    : tileCount_(renderTileCount(width, height)) {
    rowOf_.resize(static_cast<std::size_t>(tileCount_));
    int lastY0 = -1;
    for (int t = 0; t < tileCount_; ++t) {
        const RenderTile r = renderTileRect(width, height, t);
        if (r.y0 != lastY0) {  // row-major: a new row of tiles
            rowTiles_.push_back(0);
            rowEnd_.push_back(r.y1);
            lastY0 = r.y0;
        }
        rowOf_[static_cast<std::size_t>(t)] = static_cast<int>(rowTiles_.size()) - 1;
        ++rowTiles_.back();
    }
    rowDone_.assign(rowTiles_.size(), 0);
}

int TileRowsInOrder::nextTile() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return next_ < tileCount_ ? next_++ : -1;
}

void TileRowsInOrder::tileDone(int tile) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto row = static_cast<std::size_t>(rowOf_[static_cast<std::size_t>(tile)]);
    if (++rowDone_[row] < rowTiles_[row]) return;
    const int before = finalRows_;
    while (static_cast<std::size_t>(finalRows_) < rowDone_.size() &&
           rowDone_[static_cast<std::size_t>(finalRows_)] ==
               rowTiles_[static_cast<std::size_t>(finalRows_)])
        ++finalRows_;
    if (finalRows_ != before) changed_.notify_all();
}

bool TileRowsInOrder::waitForRow(int y) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] {
        return stopped_ ||
               (finalRows_ > 0 && rowEnd_[static_cast<std::size_t>(finalRows_) - 1] > y);
    });
    return !stopped_;
}

void TileRowsInOrder::stop() {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
    changed_.notify_all();
}

}  // namespace illum
