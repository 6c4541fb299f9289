// SPDX-License-Identifier: Apache-2.0
#include "illum/mpi/tile_transfer.h"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <cstring>

#include "illum/render/renderer.h"

namespace illum::mpi {

void FrameImages::allocate(int width, int height, std::size_t aovCount) {
    if (image.width != width || image.height != height) image = Image(width, height);
    if (aovs.size() != aovCount || (!aovs.empty() && aovs[0].width != width) ||
        (!aovs.empty() && aovs[0].height != height))
        aovs.assign(aovCount, Image(width, height));
}

std::vector<Image*> FrameImages::all() {
    std::vector<Image*> out{&image};
    for (Image& a : aovs) out.push_back(&a);
    return out;
}

// The tiles of a chunk are consecutive: in each row of tiles they cover one span of x, so the
// type is a run of floats for each image row (neighbours merged: a chunk of whole tile rows is
// one block), in the images' order, then the rows' (the same sequence on every rank, whatever
// the addresses).
MPI_Datatype tileType(FrameImages& images, int first, int last) {
    const int width = images.image.width, height = images.image.height;
    const int tilesX = renderTileCount(width, 1);
    std::vector<MPI_Aint> displacements;
    std::vector<int> lengths;
    for (Image* img : images.all()) {
        for (int t = first; t < last;) {
            // Tiles t to u − 1: the chunk's part of this row of tiles.
            const int u = std::min(last, (t / tilesX + 1) * tilesX);
            const RenderTile a = renderTileRect(width, height, t);
            const RenderTile b = renderTileRect(width, height, u - 1);
            for (int y = a.y0; y < a.y1; ++y) {
                MPI_Aint address = 0;
                MPI_Get_address(img->at(a.x0, y), &address);
                const int floats = (b.x1 - a.x0) * 3;
                if (!lengths.empty() && lengths.back() <= INT_MAX - floats &&
                    displacements.back() + static_cast<MPI_Aint>(lengths.back()) *
                                               static_cast<MPI_Aint>(sizeof(float)) ==
                        address) {
                    lengths.back() += floats;
                    continue;
                }
                displacements.push_back(address);
                lengths.push_back(floats);
            }
            t = u;
        }
    }
    MPI_Datatype type = MPI_DATATYPE_NULL;
    MPI_Type_create_hindexed(static_cast<int>(lengths.size()), lengths.data(), displacements.data(),
                             MPI_FLOAT, &type);
    MPI_Type_commit(&type);
    return type;
}

NodeWindow::NodeWindow(int worldRank) {
    const char* use = std::getenv("ILLUM_MPI_SHARED");
    const bool wanted = use && std::strcmp(use, "1") == 0;
    // Every rank takes part in the split; world rank 0 comes first in its node's group.
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, worldRank, MPI_INFO_NULL, &node_);
    int mine = worldRank == 0 && wanted ? 1 : 0, withRoot = 0;
    MPI_Allreduce(&mine, &withRoot, 1, MPI_INT, MPI_MAX, node_);
    int size = 1;
    MPI_Comm_size(node_, &size);
    if (!withRoot || size < 2) {
        MPI_Comm_free(&node_);
        node_ = MPI_COMM_NULL;
    }
}

NodeWindow::~NodeWindow() {
    release();
    if (node_ != MPI_COMM_NULL) MPI_Comm_free(&node_);
}

void NodeWindow::ensure(int width, int height, std::size_t images) {
    if (!active()) return;
    const std::size_t floats = static_cast<std::size_t>(width) * height * 3 * images;
    if (win_ != MPI_WIN_NULL && floats == floats_ && width == width_) return;
    release();
    int nodeRank = 0;
    MPI_Comm_rank(node_, &nodeRank);
    const MPI_Aint bytes = nodeRank == 0 ? static_cast<MPI_Aint>(floats * sizeof(float)) : 0;
    void* mine = nullptr;
    MPI_Win_allocate_shared(bytes, sizeof(float), MPI_INFO_NULL, node_, &mine, &win_);
    MPI_Aint size = 0;
    int unit = 0;
    MPI_Win_shared_query(win_, 0, &size, &unit, &base_);
    MPI_Win_lock_all(MPI_MODE_NOCHECK, win_);
    floats_ = floats;
    width_ = width;
    height_ = height;
}

void NodeWindow::copy(std::vector<Image*>& images, int first, int last, bool toWindow) const {
    const std::size_t plane = static_cast<std::size_t>(width_) * height_ * 3;
    for (std::size_t k = 0; k < images.size(); ++k) {
        float* const window = static_cast<float*>(base_) + k * plane;
        for (int t = first; t < last; ++t) {
            const RenderTile r = renderTileRect(width_, height_, t);
            const std::size_t floats = static_cast<std::size_t>(r.x1 - r.x0) * 3;
            for (int y = r.y0; y < r.y1; ++y) {
                float* shared = window + (static_cast<std::size_t>(y) * width_ + r.x0) * 3;
                float* own = images[k]->at(r.x0, y);
                if (toWindow) {
                    std::memcpy(shared, own, floats * sizeof(float));
                } else {
                    std::memcpy(own, shared, floats * sizeof(float));
                }
            }
        }
    }
}

void NodeWindow::release() {
    if (win_ == MPI_WIN_NULL) return;
    MPI_Win_unlock_all(win_);
    MPI_Win_free(&win_);
    base_ = nullptr;
}

}  // namespace illum::mpi
