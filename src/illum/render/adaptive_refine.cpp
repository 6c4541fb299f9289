// SPDX-License-Identifier: Apache-2.0
// Adaptive sampling's second pass: a tile's pixels whose first sample differs from a
// neighbour's get the refined samples (adaptive.h).
#include <algorithm>
#include <bit>
#include <cstring>

#include "illum/render/adaptive.h"

namespace illum {

namespace {

constexpr int kRefined = kTile * kTile;
constexpr int kCorners[4] = {0, 2, 6, 8};
constexpr int kEdges[4] = {1, 3, 5, 7};

}  // namespace

// The tile's blocks that some object's bounds reach: bit kTile / kBlock · row + column.
unsigned AdaptiveSampler::coveredBlocks(const RenderTile& r) const {
    static_assert(kTile / kBlock == 4);
    const int bx0 = r.x0 / kBlock, by0 = r.y0 / kBlock;
    const int nx = (r.x1 - r.x0 + kBlock - 1) / kBlock;
    const int ny = (r.y1 - r.y0 + kBlock - 1) / kBlock;
    unsigned covered = 0;
    for (int j = 0; j < ny; ++j) {
        const std::uint8_t* row = &frame_.coverage[static_cast<std::size_t>(by0 + j) *
                                                       static_cast<std::size_t>(frame_.blocksX) +
                                                   static_cast<std::size_t>(bx0)];
        for (int i = 0; i < nx; ++i)
            if (row[i] != 0) covered |= 1u << (4 * j + i);
    }
    return covered;
}

// Whether each of the tile's blocks is flat with the 8 around it (those in the image): their
// summaries' maxima of 3 blocks across, then of 3 rows of those. No pixel then differs.
bool AdaptiveSampler::tileIsFlat(const FirstPassView& view, const RenderTile& r) const {
    const int bx0 = r.x0 / kBlock, by0 = r.y0 / kBlock;
    const int nx = (r.x1 - r.x0 + kBlock - 1) / kBlock;
    const int ny = (r.y1 - r.y0 + kBlock - 1) / kBlock;
    const auto summary = [&](int bx, int by) {
        return view.summary[view.block(std::clamp(bx, 0, frame_.blocksX - 1) * kBlock,
                                       std::clamp(by, 0, frame_.blocksY - 1) * kBlock)];
    };
    Bytes16 across[kTile / kBlock + 2][kTile / kBlock];
    for (int j = 0; j < ny + 2; ++j)
        for (int i = 0; i < nx; ++i)
            across[j][i] =
                maxOf(maxOf(summary(bx0 + i - 1, by0 + j - 1), summary(bx0 + i, by0 + j - 1)),
                      summary(bx0 + i + 1, by0 + j - 1));
    bool allFlat = true;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            allFlat =
                allFlat &&
                flat(maxOf(maxOf(across[j][i], across[j + 1][i]), across[j + 2][i]), flatLimit_);
    return allFlat;
}

// The neighbourhoods, plane by plane, into the edge mask (w.differs): rows py = 0 to kTile + 1
// (the image's y0 − 1 to y0 + kTile, clamped) of the kTile pixels of the tile's columns, and
// the pixels beside each row; beyond the image a pixel is its own neighbour (no difference).
// A whole tile's rows are its blocks' planes transposed (4 blocks, a row each in 4 bytes, to 4
// rows of 16 bytes); one cut by the image's right edge is padded first.
void AdaptiveSampler::edgeMaskOf(Work& w, const FirstPassView& view, const RenderTile& r) const {
    const int width = frame_.width, height = frame_.height;
    const bool wholeRows = r.x0 + kTile <= width;
    std::size_t leftAt[kTile + 2], rightAt[kTile + 2];
    if (wholeRows) {
        for (int py = 0; py < kTile + 2; ++py) {
            const int y = std::clamp(r.y0 - 1 + py, 0, height - 1);
            leftAt[py] = view.at(std::max(r.x0 - 1, 0), y);
            rightAt[py] = view.at(std::min(r.x0 + kTile, width - 1), y);
        }
    } else {
        for (int py = 0; py < kTile + 2; ++py) {
            const int y = std::clamp(r.y0 - 1 + py, 0, height - 1);
            for (int px = 0; px < kTile + 2; ++px) {
                const std::size_t i = view.at(std::clamp(r.x0 - 1 + px, 0, width - 1), y);
                for (int c = 0; c < planeCount_; ++c) w.pad[c][py][px] = view.plane[c][i];
            }
            leftAt[py] = static_cast<std::size_t>(py) * (kTile + 2);
            rightAt[py] = leftAt[py] + kTile + 1;
        }
    }
    // Rows y to y + 3 of the tile's columns, from the 4 blocks of a row (contiguous).
    const auto blockRows = [&](const std::uint8_t* plane, int y, Bytes16* out) {
        const std::size_t step = view.blockStride;
        const std::uint8_t* b = plane + view.block(r.x0, y) * step;
        blocksToRows(loadBytes16(b), loadBytes16(b + step), loadBytes16(b + 2 * step),
                     loadBytes16(b + 3 * step), out);
    };
    // Row y alone: its 4 bytes in each of the 4 blocks.
    const auto oneRow = [&](const std::uint8_t* plane, int y) {
        const std::uint8_t* b = plane + view.at(r.x0, y);
        std::uint32_t part[4];
        for (int j = 0; j < 4; ++j) std::memcpy(&part[j], b + j * view.blockStride, 4);
        return bytesOfWords(part[0], part[1], part[2], part[3]);
    };
    const int rowsInside = r.y1 - r.y0;
    EdgeAccumulator mask;
    EdgePlane plane;
    for (int c = 0; c < planeCount_; ++c) {
        if (!wholeRows) {
            for (int py = 0; py < kTile + 2; ++py) plane.rows[py] = loadBytes16(&w.pad[c][py][1]);
        } else {
            for (int ty = 0; ty < rowsInside; ty += kBlock)
                blockRows(view.plane[c], r.y0 + ty, plane.rows + 1 + ty);
            for (int ty = rowsInside; ty < kTile; ++ty) plane.rows[1 + ty] = plane.rows[rowsInside];
            plane.rows[0] = r.y0 > 0 ? oneRow(view.plane[c], r.y0 - 1) : plane.rows[1];
            plane.rows[kTile + 1] =
                r.y0 + kTile < height ? oneRow(view.plane[c], r.y0 + kTile) : plane.rows[kTile];
        }
        const std::uint8_t* side = wholeRows ? view.plane[c] : &w.pad[c][0][0];
        for (int py = 0; py < kTile + 2; ++py) {
            plane.left[py] = side[leftAt[py]];
            plane.right[py] = side[rightAt[py]];
        }
        mask.add(plane, c < kColorPlanes);
    }
    mask.finish(frame_.settings.threshold, w.differs);
}

// The tile's pixels to refine, in row order, each row's left to right, into w.refinedX and
// w.refinedY: those that differ (w.differs) inside the image, of blocks some object's bounds
// reach (`covered`, coveredBlocks). Returns their count.
int AdaptiveSampler::listRefined(Work& w, const RenderTile& r, unsigned covered) const {
    const int nx = (r.x1 - r.x0 + kBlock - 1) / kBlock;
    const int ny = (r.y1 - r.y0 + kBlock - 1) / kBlock;
    Bytes16 inside[kTile / kBlock] = {};  // a mask for each row of blocks
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            if ((covered >> (4 * j + i) & 1u) != 0)
                for (int x = kBlock * i; x < std::min(kBlock * (i + 1), r.x1 - r.x0); ++x)
                    inside[j][x] = 0xff;
    int count = 0;
    for (int ty = 0; ty < r.y1 - r.y0; ++ty) {
        for (unsigned row = maskBits(w.differs[ty] & inside[ty / kBlock]); row != 0;
             row &= row - 1) {
            w.refinedX[count] = r.x0 + std::countr_zero(row);
            w.refinedY[count++] = r.y0 + ty;
        }
    }
    return count;
}

// The tile's pixels whose first sample differs from a neighbour's (in `view`, which holds the
// tile and the pixels around it) get refineSide² samples.
void AdaptiveSampler::refineTile(Work& w, const FirstPassView& view, int tile) {
    const RenderTile r = renderTileRect(frame_.width, frame_.height, tile);
    const unsigned covered = coveredBlocks(r);
    // Where no object's bounds reach, every sample is the background: nothing to refine; nor
    // where every block is flat with its neighbours.
    if (covered == 0 || tileIsFlat(view, r)) return;
    edgeMaskOf(w, view, r);
    const int count = listRefined(w, r, covered);
    if (count == 0) return;
    if (frame_.primary.spheres != nullptr) w.tracer.listTileSpheres(r);
    // The refined pixels' first samples, which their sums take at the end: on their way from
    // memory while the strata are traced (the first pass wrote them long before).
    for (int i = 0; i < count; ++i)
        __builtin_prefetch(film_.colour(w.refinedX[i], w.refinedY[i]), 0, 3);
    refinedPixels_ += static_cast<std::uint64_t>(count);
    if (!staged_ || frame_.aovs)  // (else each pixel's sums start in registers)
        for (int c = 0; c < frame_.channels; ++c)
            for (int i = 0; i < count; ++i) w.refinedSum[c][i] = 0.0f;
    if (staged_)
        refineStaged(w, view, count);
    else
        refineUniform(w, count);
}

// Every stratum of each refined pixel, 16 lanes a packet, summed in the order uniform sampling
// sums a pixel's samples (the centre's, kept from the first pass, in its place).
void AdaptiveSampler::refineUniform(Work& w, int count) {
    TileTracer& tracer = w.tracer;
    int lanes = 0;
    const auto flush = [&] {
        tracer.traceScattered(lanes, w.laneX, w.laneY);
        for (int lane = 0; lane < lanes; ++lane) {
            const int i = w.lanePixel[lane];
            const int sample = w.laneSample[lane];
            if (keepCentre_ && sample == centre_ + 1)
                film_.addPixel(w.refinedX[i], w.refinedY[i], &w.refinedSum[0][0], kRefined, i);
            for (int c = 0; c < frame_.channels; ++c)
                w.refinedSum[c][i] += tracer.out.value[c][lane];
        }
        lanes = 0;
    };
    // Sample `sample` (stratum (sample % k, sample / k), at its centre) of refined pixel i.
    const auto addSample = [&](int i, int sample) {
        const auto s = static_cast<std::size_t>(sample);
        w.laneX[lanes] = static_cast<float>(w.refinedX[i] + stratumX_[s]);
        w.laneY[lanes] = w.refinedY[i] + stratumY_[s];
        w.lanePixel[lanes] = i;
        w.laneSample[lanes] = sample;
        if (++lanes == kLanes) flush();
    };
    for (int i = 0; i < count; ++i) {
        if (scheduler_.stopped()) return;
        for (int sample = 0; sample < refineCount_; ++sample)
            if (!keepCentre_ || sample != centre_) addSample(i, sample);
    }
    if (lanes > 0) flush();
    refinedRays_ += static_cast<std::uint64_t>(count) *
                    static_cast<std::uint64_t>(refineCount_ - (keepCentre_ ? 1 : 0));
    const float invSamples = 1.0f / static_cast<float>(refineCount_);
    for (int i = 0; i < count; ++i)
        film_.writePixel(w.refinedX[i], w.refinedY[i], &w.refinedSum[0][0], kRefined, i, invSamples,
                         refineCount_);
}

// Traces strata `strata` of the pixels first[0 .. n) (n ≤ 4) into strataValue at `to`: lane
// 4j + q stratum strata[q] of pixel first[j].
void AdaptiveSampler::traceStrata(Work& w, const int* first, int n, const int (&strata)[4],
                                  std::size_t to) const {
    for (int j = 0; j < n; ++j)
        for (int q = 0; q < 4; ++q) {
            const auto sample = static_cast<std::size_t>(strata[q]);
            w.laneX[4 * j + q] = static_cast<float>(w.refinedX[first[j]] + stratumX_[sample]);
            w.laneY[4 * j + q] = w.refinedY[first[j]] + stratumY_[sample];
        }
    w.tracer.traceScattered(4 * n, w.laneX, w.laneY);
    for (int c = 0; c < frame_.channels; ++c)
        std::memcpy(w.strataValue + static_cast<std::size_t>(c) * kStrataStride + to,
                    w.tracer.out.value[c], sizeof w.tracer.out.value[c]);
}

// Whether each of pixels p to p + n − 1, whose corner strata the packet holds, splits: where
// its corners' codes and its centre's span more than the threshold in a channel (the extremes
// of each lane group of 4, in its first byte), or a corner hit another object or material than
// the centre.
void AdaptiveSampler::splitStage(Work& w, int p, int n) const {
    const TileTracer& tracer = w.tracer;
    alignas(16) std::uint8_t code[kColorPlanes][kLanes];
    codes_.ofLanes(frame_.context.isa(), tracer.out.value + PacketOutput::kColor, kColorPlanes,
                   code);
    const Bytes16 limit = splatBytes(static_cast<std::uint8_t>(frame_.settings.threshold));
    Bytes16 over = splatBytes(0);
    for (int c = 0; c < kColorPlanes; ++c) {
        const Bytes16 v = loadBytes16(code[c]);
        std::uint32_t centres[4] = {};
        for (int j = 0; j < n; ++j) centres[j] = w.centreCode[c][p + j];
        const Bytes16 centreCodes = bytesOfWords(centres[0], centres[1], centres[2], centres[3]);
        const Bytes16 lo = minOf(groupMin4(v), centreCodes);
        const Bytes16 hi = maxOf(groupMax4(v), centreCodes);
        over = over | subSaturated(subSaturated(hi, lo), limit);
    }
    // (A lane that hit what the lane before it hit has its identity.)
    int identityLane = -1;
    std::uint32_t identity = 0;
    const RTCHit16& hit = tracer.packet.hit;
    for (int j = 0; j < n; ++j) {
        const int i = p + j;
        w.split[i] = over[4 * j] != 0;
        for (int lane = 4 * j; lane < 4 * j + 4 && !w.split[i]; ++lane) {
            if (identityLane < 0 || hit.geomID[lane] != hit.geomID[identityLane] ||
                hit.primID[lane] != hit.primID[identityLane] ||
                hit.instID[0][lane] != hit.instID[0][identityLane])
                identity = hitIdentity(frame_.data, tracer.packet, lane) & identityMask_;
            identityLane = lane;
            w.split[i] = identity != w.identity[i];
        }
    }
}

// Two stages: the four corner strata, then the four others where the five samples (the
// centre's included) differ as neighbours do for the first pass. Each stage's packets take 4
// pixels, lane 4j + k stratum k (of kCorners, then of kEdges) of the packet's pixel j.
void AdaptiveSampler::refineStaged(Work& w, const FirstPassView& view, int count) {
    static_assert(kLanes == 16 && kStrataSlots >= 2 * 4 * kTile * kTile);
    for (int i = 0; i < count; ++i) {
        const std::size_t at = view.at(w.refinedX[i], w.refinedY[i]);
        for (int c = 0; c < kColorPlanes; ++c) w.centreCode[c][i] = view.plane[c][at];
        std::uint32_t identity = 0;
        for (int b = 0; b < planeCount_ - kColorPlanes; ++b)
            identity |= std::uint32_t{view.plane[kColorPlanes + b][at]} << (8 * b);
        w.identity[i] = identity;
    }
    if (scheduler_.stopped()) return;
    int pixels[kTile * kTile];  // the pixels of a stage, in order
    for (int i = 0; i < count; ++i) pixels[i] = i;
    for (int p = 0; p < count; p += 4) {
        const int n = std::min(4, count - p);
        traceStrata(w, pixels + p, n, kCorners, 4 * static_cast<std::size_t>(p));
        splitStage(w, p, n);
    }
    if (scheduler_.stopped()) return;
    // The pixels split, in order; their edge strata after the corners' packets.
    int splitCount = 0;
    const std::size_t edgesFrom = 16 * static_cast<std::size_t>((count + 3) / 4);
    for (int i = 0; i < count; ++i) {
        w.edgeAt[i] = static_cast<std::uint16_t>(
            w.split[i] ? edgesFrom + 4 * static_cast<std::size_t>(splitCount) : kZeroSlot);
        if (w.split[i]) pixels[splitCount++] = i;
    }
    for (int p = 0; p < splitCount; p += 4)
        traceStrata(w, pixels + p, std::min(4, splitCount - p), kEdges,
                    edgesFrom + 4 * static_cast<std::size_t>(p));
    refinedRays_ += 4u * static_cast<std::uint64_t>(count + splitCount);
    sumStaged(w, count);
    for (int i = 0; i < count; ++i) {
        const int n = w.split[i] ? refineCount_ : kAdaptiveFirstStage;
        film_.writePixel(w.refinedX[i], w.refinedY[i], &w.refinedSum[0][0], kRefined, i,
                         1.0f / static_cast<float>(n), n);
    }
}

// The staged pixels' sums in stratum order, the centre's sample from the first pass. (The
// strata not traced add the zeros: a sum plus +0 is itself, never −0.) Sample s of pixel i is
// at 4i + kStratumAt[s] (a corner) or edgeAt[i] + kStratumAt[s] − 4 (another).
void AdaptiveSampler::sumStaged(Work& w, int count) const {
    static constexpr int kStratumAt[9] = {0, 4, 1, 5, -1, 6, 2, 7, 3};
    static_assert(PacketOutput::kColor == 0);
    const auto slotOf = [&](int i, int sample) {
        const int at = kStratumAt[sample];
        return static_cast<std::size_t>(at < 4 ? 4 * i + at : w.edgeAt[i] + at - 4);
    };
    for (int i = 0; i < count && !frame_.aovs; ++i) {
        // The colour alone: each pixel's three sums from 0 in registers.
        const float* centreValue = film_.colour(w.refinedX[i], w.refinedY[i]);
        const float* values = w.strataValue;
        float sum[3] = {0.0f, 0.0f, 0.0f};
        for (int sample = 0; sample < 9; ++sample) {
            if (sample == 4) {
                for (int c = 0; c < 3; ++c) sum[c] += centreValue[c];
                continue;
            }
            const std::size_t at = slotOf(i, sample);
            for (int c = 0; c < 3; ++c) sum[c] += values[c * kStrataStride + at];
        }
        for (int c = 0; c < 3; ++c) w.refinedSum[c][i] = sum[c];
    }
    for (int sample = 0; sample < 9 && frame_.aovs; ++sample) {
        for (int i = 0; i < count; ++i) {
            if (sample == 4) {
                film_.addPixel(w.refinedX[i], w.refinedY[i], &w.refinedSum[0][0], kRefined, i);
                continue;
            }
            const float* values = w.strataValue + slotOf(i, sample);
            for (int c = 0; c < frame_.channels; ++c)
                w.refinedSum[c][i] += values[static_cast<std::size_t>(c) * kStrataStride];
        }
    }
}

}  // namespace illum
