// SPDX-License-Identifier: Apache-2.0
#pragma once

// Adaptive sampling (docs/cli.md, "Adaptive anti-aliasing"): a first pass of one sample per
// pixel into byte planes (first_pass_planes.h), then, tile by tile, the pixels that differ from
// a neighbour (edge_mask.h) refined with the k×k strata of uniform sampling, or for samples: 1
// 3×3 strata in two stages (the four corners, then the other four where those differ). The
// passes: the whole image's first pass then its refinement; or, for tiles handed out from
// elsewhere, both passes of a tile at once over the tile and a block around it, which trace
// its neighbours' blocks as the whole image's would. Internal to render.
//   adaptive_first_pass.cpp  the first pass, the tile passes
//   adaptive_refine.cpp      a tile's refinement

#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

#include "illum/math/lanes.h"
#include "illum/render/edge_mask.h"
#include "illum/render/film.h"
#include "illum/render/first_pass_planes.h"
#include "illum/render/frame.h"
#include "illum/render/tile_scheduler.h"
#include "illum/render/tile_tracer.h"

namespace illum {

/// Adaptive sampling with tiles handed out: the blocks of a tile and one around it, a side.
inline constexpr int kOwnBlocks = kTile / kBlock + 2;

// Two-stage refinement: a thread's buffer for the values of a tile's traced strata, as the
// packets left them (a channel's 16 lanes after another packet's), `channels` × kStrataStride
// floats: 8 strata of every pixel at most, then 16 lanes of zeros (kZeroSlot), never written,
// that the strata not traced take.
inline constexpr int kStrataSlots = 8 * kTile * kTile;
inline constexpr int kZeroSlot = kStrataSlots;
inline constexpr std::size_t kStrataStride = kStrataSlots + 16;

class AdaptiveSampler {
  public:
    /// A thread's state for a run of tiles: the tracer, and the refined pixels' scratch.
    struct Work {
        explicit Work(const Frame& frame);
        TileTracer tracer;
        // Each lane's refined pixel (its index in refinedX and refinedY, the image positions
        // of the tile's refined pixels), sample and image position, and those pixels' sums.
        int lanePixel[kLanes];
        int laneSample[kLanes];
        float laneX[kLanes];
        double laneY[kLanes];
        int refinedX[kTile * kTile];
        int refinedY[kTile * kTile];
        float refinedSum[PacketOutput::kCount][kTile * kTile];
        // Tiles from elsewhere: the first pass of the tile and one block around it.
        std::uint8_t own[kPlanes][kOwnBlocks * kOwnBlocks * kLanes];
        Bytes16 ownSummary[kOwnBlocks * kOwnBlocks];
        // The second pass: the tile's neighbourhood of a plane (the clamped pixels around the
        // tile where it is cut by the image's right edge), and which pixels differ.
        std::uint8_t pad[kPlanes][kTile + 2][kTile + 2];
        Bytes16 differs[kTile];
        // Two stages: the traced strata's values, in the thread's own buffer (stagedValues):
        // refined pixel i's corner strata at 4i to 4i + 3, its other four at edgeAt[i] to
        // edgeAt[i] + 3 (kZeroSlot's zeros where not traced); each pixel's centre codes and
        // identity (the first pass's) and whether it takes every stratum.
        float* strataValue = nullptr;
        std::uint16_t edgeAt[kTile * kTile];
        std::uint8_t centreCode[kColorPlanes][kTile * kTile];
        std::uint32_t identity[kTile * kTile];
        bool split[kTile * kTile];
    };

    AdaptiveSampler(const Frame& frame, const Film& film, TileScheduler& scheduler);

    /// Renders the frame: both passes, the whole image's or each tile's.
    void run();

    std::uint64_t refinedPixels() const { return refinedPixels_; }
    std::uint64_t refinedRays() const { return refinedRays_; }

  private:
    // adaptive_first_pass.cpp
    void firstPass(Work& w, const FirstPassView& view, int bx0, int by0, int bx1, int by1,
                   const RenderTile& write) const;
    void storeBlock(const FirstPassView& view, int bx, int by,
                    const Bytes16 (&planes)[kSummaryPlanes], Bytes16 summary) const;
    void firstPassTile(Work& w, int tile) const;
    void refineWholeTile(Work& w, int tile);
    void ownTile(Work& w, int tile);

    // adaptive_refine.cpp
    void refineTile(Work& w, const FirstPassView& view, int tile);
    unsigned coveredBlocks(const RenderTile& r) const;
    bool tileIsFlat(const FirstPassView& view, const RenderTile& r) const;
    void edgeMaskOf(Work& w, const FirstPassView& view, const RenderTile& r) const;
    int listRefined(Work& w, const RenderTile& r, unsigned covered) const;
    void refineUniform(Work& w, int count);
    void refineStaged(Work& w, const FirstPassView& view, int count);
    void traceStrata(Work& w, const int* first, int n, const int (&strata)[4],
                     std::size_t to) const;
    void splitStage(Work& w, int p, int n) const;
    void sumStaged(Work& w, int count) const;

    const Frame& frame_;
    const Film& film_;
    TileScheduler& scheduler_;
    const SrgbCodes& codes_;
    const int planeCount_;
    /// The bytes of hitIdentity the first pass keeps: all that the scene's identities need.
    const std::uint32_t identityMask_;
    /// The first pass's planes of a block that sees only the background (its codes, no hit)
    /// and their summary; the limit of each plane's spread in a flat summary (flat()).
    Bytes16 missPlanes_[kSummaryPlanes] = {};
    Bytes16 missSummary_;
    const FlatLimit flatLimit_;
    // Refined pixels take the k×k strata of uniform sampling (samples: 1 takes 3×3); with an
    // odd k the centre stratum's sample is the first pass's, which is kept.
    const int refineCount_;
    const int refineSide_;
    const bool keepCentre_;
    const int centre_;
    const bool staged_;
    /// The centre of a refined pixel's sample s, stratum (s % refineSide, s / refineSide), from
    /// the pixel's corner: across and down.
    std::vector<double> stratumX_, stratumY_;
    /// The whole image's first pass (tiles from elsewhere keep their own, in Work).
    std::optional<FirstPassMemory> memory_;
    FirstPassView whole_;
    alignas(64) std::atomic<std::uint64_t> refinedPixels_{0};
    alignas(64) std::atomic<std::uint64_t> refinedRays_{0};
};

/// What a pixel's first sample hit, for adaptive refinement: 0 for nothing, else one number
/// per (object, material) pair ((object + 1)·materials + material, exact below 2³² pairs).
std::uint32_t hitIdentity(const detail::SceneData& data, const RTCRayHit16& packet, int lane);

}  // namespace illum
