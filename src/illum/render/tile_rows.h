// SPDX-License-Identifier: Apache-2.0
#pragma once

// A render's tiles handed out top to bottom, and the image's rows as they become final: so
// that a writer that takes rows in order (a PNG's encoder) runs beside the render instead of
// after it. Plugged into RenderOptions::nextTile and tileDone.

#include <condition_variable>
#include <mutex>
#include <vector>

namespace illum {

class TileRowsInOrder {
  public:
    /// For renderInto's tiles of a width × height image (renderTileRect).
    TileRowsInOrder(int width, int height);

    /// RenderOptions::nextTile: the tiles in row-major order, then −1. Thread-safe.
    int nextTile();
    /// RenderOptions::tileDone: tile `tile`'s pixels are written. Thread-safe.
    void tileDone(int tile);
    /// Waits until image row `y` is final (every tile of its row of tiles done); false, at
    /// once, once stop() was called.
    bool waitForRow(int y);
    /// Wakes the waiting rows' readers with false (the render failed or was stopped).
    void stop();

  private:
    int tileCount_ = 0;
    std::vector<int> rowOf_;     // the row of tiles of each tile
    std::vector<int> rowTiles_;  // tiles in each row of tiles
    std::vector<int> rowEnd_;    // one past each row of tiles' last image row
    std::vector<int> rowDone_;   // its tiles done so far
    int next_ = 0;               // the next tile handed out
    int finalRows_ = 0;          // the rows of tiles done from the top, in order
    bool stopped_ = false;
    std::mutex mutex_;
    std::condition_variable changed_;
};

}  // namespace illum
