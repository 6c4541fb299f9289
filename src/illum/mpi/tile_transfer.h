// SPDX-License-Identifier: Apache-2.0
#pragma once

// How tiles go from the rank that rendered them into rank 0's images: as one MPI datatype over
// the images' own memory (tileType), or, on rank 0's node, through a shared window
// (NodeWindow).

#include <mpi.h>

#include <cstddef>
#include <vector>

#include "illum/image/image.h"

namespace illum::mpi {

/// The images of one frame: the colour and the AOVs, full size on every rank.
struct FrameImages {
    Image image;
    std::vector<Image> aovs;

    void allocate(int width, int height, std::size_t aovCount);
    std::vector<Image*> all();
};

/// Tiles [first, last) of every image as one MPI datatype over the images' own memory, so that
/// a result goes from a rank's image into rank 0's image with one copy by MPI, nothing packed
/// or unpacked. Free with MPI_Type_free.
MPI_Datatype tileType(FrameImages& images, int first, int last);

/// The images' memory that the ranks on rank 0's node share (an MPI-3 shared-memory window
/// allocated by rank 0, the colour then each AOV, each laid out as an Image): such a rank copies
/// each tile it renders into the window and tells rank 0 that a chunk is there, and rank 0 copies
/// it into its own images, so that no tile goes through MPI's messages. The ranks on other nodes
/// send their tiles as messages (tileType). Off unless ILLUM_MPI_SHARED=1: measured on one
/// 2-core node it was slower than messages (a frame's fresh window costs each rank a page
/// fault a 4 KiB page, docs/distributed.md); the tests compare both paths.
class NodeWindow {
  public:
    explicit NodeWindow(int worldRank);
    NodeWindow(const NodeWindow&) = delete;
    NodeWindow& operator=(const NodeWindow&) = delete;
    ~NodeWindow();

    /// Whether this rank shares the window with rank 0.
    bool active() const { return node_ != MPI_COMM_NULL; }

    /// Room for `images` planes of width × height (collective over the node's ranks, which all
    /// ask for the same size frame after frame; a new size allocates anew).
    void ensure(int width, int height, std::size_t images);

    /// Tiles [first, last) between `images` and the window: in (toWindow) or out.
    void copy(std::vector<Image*>& images, int first, int last, bool toWindow) const;

    /// A memory barrier over the window (after writing, before telling; after hearing, before
    /// reading).
    void sync() const { MPI_Win_sync(win_); }

  private:
    void release();

    MPI_Comm node_ = MPI_COMM_NULL;
    MPI_Win win_ = MPI_WIN_NULL;
    void* base_ = nullptr;
    std::size_t floats_ = 0;
    int width_ = 0, height_ = 0;
};

}  // namespace illum::mpi
