// SPDX-License-Identifier: Apache-2.0
#pragma once

// Adaptive sampling's first pass, as byte planes: each pixel's colour in 8-bit sRGB codes
// (planes 0-2), then the low bytes of what it hit (hitIdentity, as many as the scene needs:
// planesFor). A plane holds a region's blocks row after row, `blocksX` a row from block
// (bx0, by0) (in blocks), each block's 16 bytes its lanes (its pixels row-major): a block's
// plane is one 16-byte store. Each block also has a summary (summarise). The region is the
// whole image's blocks, or a tile's and one block around it. Internal to render.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <mutex>

#include "illum/math/isa.h"
#include "illum/math/lanes.h"
#include "illum/render/frame.h"

namespace illum {

inline constexpr int kColorPlanes = 3;
inline constexpr int kPlanes = kColorPlanes + 4;  ///< at most (planesFor)
inline constexpr int kSummaryPlanes = 8;          ///< a summary's: kPlanes and one left 0

struct FirstPassView {
    std::uint8_t* plane[kPlanes] = {};
    Bytes16* summary = nullptr;
    int bx0 = 0, by0 = 0, blocksX = 0;
    std::size_t blockStride = kLanes;  ///< from a block's bytes of a plane to the next block's
    /// The index of the block holding pixel (x, y).
    std::size_t block(int x, int y) const {
        return static_cast<std::size_t>(y / kBlock - by0) * static_cast<std::size_t>(blocksX) +
               static_cast<std::size_t>(x / kBlock - bx0);
    }
    /// Where plane c's byte of pixel (x, y) is: plane[c][at(x, y)].
    std::size_t at(int x, int y) const {
        return block(x, y) * blockStride +
               static_cast<std::size_t>((y % kBlock) * kBlock + x % kBlock);
    }
};

/// A block's summary, from its planes (those a scene does not use 0): bytes 0-7 each plane's
/// largest value over the block's lanes, bytes 8-15 the largest of its complement (255 − the
/// smallest value). The summary of several blocks is their summaries' bytewise maximum.
inline Bytes16 summarise(const Bytes16 (&planes)[kSummaryPlanes]) {
    Bytes16 complement[kSummaryPlanes];
    for (int c = 0; c < kSummaryPlanes; ++c) complement[c] = ~planes[c];
    return lowHalves(largestBytes8(planes), largestBytes8(complement));
}

/// The limits of flat(): each colour plane's spread at most the threshold, the identities'
/// none.
struct FlatLimit {
    std::int16_t spread[kSummaryPlanes] = {};
};
inline FlatLimit flatLimit(int threshold) {
    FlatLimit limit;
    for (int c = 0; c < kColorPlanes; ++c) limit.spread[c] = static_cast<std::int16_t>(threshold);
    return limit;
}
/// Whether no two pixels of the blocks a summary covers differ as adaptive sampling compares
/// neighbours: in each plane the largest value less the smallest at most its limit.
inline bool flat(Bytes16 summary, const FlatLimit& limit) {
    return pairSumsWithin(summary, limit.spread);
}

/// The planes a scene's first pass uses: the colour's and the low bytes of hitIdentity that
/// its largest identity needs ((objects + 1)·materials − 1): one byte for up to 255 pairs.
int planesFor(const detail::SceneData& data);

/// 8-bit sRGB codes for adaptive sampling's comparison, from a table of 4096 steps of the
/// linear value: within one code of toByte's (the steps are 0.8 codes at the steepest, near
/// black), and no search.
class SrgbCodes {
  public:
    SrgbCodes();
    std::uint8_t of(float linear) const {
        // NaN and negatives → 0, as toByte; 1 and above → the last entry (255).
        const float scaled = linear * static_cast<float>(kSteps);
        const int i = scaled > 0.0f ? static_cast<int>(std::min(scaled, float{kSteps})) : 0;
        return table_[static_cast<std::size_t>(i)];
    }
    /// of() for the 16 values of each of `rows` rows (linear[r][0..15] into out[r]): in the
    /// baseline their table indices 4 at a time (the lanes' maximum gives 0 for NaN, as of()),
    /// then the bytes one by one; in the wider instruction sets gathered.
    void ofLanes(Isa isa, const float (*linear)[kLanes], int rows,
                 std::uint8_t (*out)[kLanes]) const;

  private:
    static constexpr int kSteps = 4096;
    // kSteps + 1 codes, and 3 bytes that the gathers read past the last (4 bytes a lane).
    std::array<std::uint8_t, kSteps + 4> table_{};
};

/// The whole image's first pass, kept from one render to the next (a viewer or a benchmark
/// renders frame after frame): fresh pages for a large image cost as much as the comparisons.
/// One buffer of at most kKeptWords is kept; concurrent renders take their own.
class FirstPassMemory {
  public:
    /// For an image of `blocks` blocks: `planes` planes and the summaries.
    FirstPassMemory(std::size_t blocks, int planes);
    ~FirstPassMemory();
    FirstPassMemory(const FirstPassMemory&) = delete;
    FirstPassMemory& operator=(const FirstPassMemory&) = delete;

    /// A view of the whole image, `blocksX` blocks a row: a block's planes side by side (a
    /// block's bytes, a cache line for 4 planes, written at once), then the summaries.
    FirstPassView view(int blocksX) const;

  private:
    static constexpr std::size_t kKeptWords = std::size_t{1} << 25;  // 128 MiB: 4K images
    struct Free {
        void operator()(std::uint32_t* p) const { std::free(p); }
    };
    using Buffer = std::unique_ptr<std::uint32_t[], Free>;
    struct Kept {
        std::mutex mutex;
        Buffer buffer;
        std::size_t words = 0;
    };
    static Kept& kept();
    std::size_t blocks_;
    int planes_;
    std::size_t words_;
    Buffer buffer_;
};

}  // namespace illum
