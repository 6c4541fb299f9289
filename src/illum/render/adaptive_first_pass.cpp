// SPDX-License-Identifier: Apache-2.0
// Adaptive sampling's first pass and its tile passes (adaptive.h).
#include <algorithm>
#include <cmath>

#include "illum/render/adaptive.h"
#include "illum/render/geometry.h"

namespace illum {

namespace {

const SrgbCodes& srgbCodes() {
    static const SrgbCodes codes;
    return codes;
}

float* stagedValues(int channels) {
    thread_local std::vector<float> values;
    const std::size_t size = static_cast<std::size_t>(channels) * kStrataStride;
    if (values.size() < size) values.resize(size);
    return values.data();
}

std::uint32_t identityMaskFor(int planeCount) {
    return planeCount - kColorPlanes >= 4 ? ~0u : (1u << (8 * (planeCount - kColorPlanes))) - 1u;
}

}  // namespace

std::uint32_t hitIdentity(const detail::SceneData& data, const RTCRayHit16& packet, int lane) {
    const unsigned geom = packet.hit.geomID[lane];
    if (geom == RTC_INVALID_GEOMETRY_ID) return 0;
    const detail::GeometrySlot& slot = data.geometry->slot(packet.hit.instID[0][lane], geom);
    const ObjectMaterial which = objectMaterialOf(*data.geometry, slot, packet.hit.primID[lane]);
    const auto materials = static_cast<std::uint32_t>(data.description.materials.size());
    return (static_cast<std::uint32_t>(which.object) + 1u) * std::max(materials, 1u) +
           static_cast<std::uint32_t>(which.material);
}

AdaptiveSampler::Work::Work(const Frame& frame) : tracer(frame) {
    if (adaptiveStaged(frame.settings.samples)) strataValue = stagedValues(frame.channels);
}

AdaptiveSampler::AdaptiveSampler(const Frame& frame, const Film& film, TileScheduler& scheduler)
    : frame_(frame),
      film_(film),
      scheduler_(scheduler),
      codes_(srgbCodes()),
      planeCount_(planesFor(frame.data)),
      identityMask_(identityMaskFor(planeCount_)),
      flatLimit_(flatLimit(frame.settings.threshold)),
      refineCount_(adaptiveRefinedSamples(frame.settings.samples)),
      refineSide_(static_cast<int>(std::lround(std::sqrt(refineCount_)))),
      keepCentre_(refineSide_ % 2 == 1),
      centre_(refineCount_ / 2),
      staged_(adaptiveStaged(frame.settings.samples)),
      stratumX_(static_cast<std::size_t>(refineCount_)),
      stratumY_(static_cast<std::size_t>(refineCount_)) {
    missPlanes_[0] = splatBytes(codes_.of(static_cast<float>(frame.miss.r)));
    missPlanes_[1] = splatBytes(codes_.of(static_cast<float>(frame.miss.g)));
    missPlanes_[2] = splatBytes(codes_.of(static_cast<float>(frame.miss.b)));
    missSummary_ = summarise(missPlanes_);
    for (int s = 0; s < refineCount_; ++s) {
        const int column = s % refineSide_, row = s / refineSide_;
        stratumX_[static_cast<std::size_t>(s)] = (column + 0.5) / refineSide_;
        stratumY_[static_cast<std::size_t>(s)] = (row + 0.5) / refineSide_;
    }
    if (!frame.options.nextTile) {
        memory_.emplace(
            static_cast<std::size_t>(frame.blocksX) * static_cast<std::size_t>(frame.blocksY),
            planeCount_);
        whole_ = memory_->view(frame.blocksX);
    }
}

void AdaptiveSampler::run() {
    if (frame_.options.nextTile) {
        scheduler_.forEachTile<Work>([this](Work& w, int tile) { ownTile(w, tile); });
        return;
    }
    scheduler_.forEachTile<Work>([this](Work& w, int tile) { firstPassTile(w, tile); });
    if (!scheduler_.cancelled())
        scheduler_.forEachTile<Work>([this](Work& w, int tile) { refineWholeTile(w, tile); });
}

void AdaptiveSampler::storeBlock(const FirstPassView& view, int bx, int by,
                                 const Bytes16 (&planes)[kSummaryPlanes], Bytes16 summary) const {
    const std::size_t block = view.block(bx, by);
    for (int c = 0; c < planeCount_; ++c)
        storeBytes16(view.plane[c] + block * view.blockStride, planes[c]);
    view.summary[block] = summary;
}

// One sample per pixel of the blocks in [bx0, bx1) × [by0, by1), into `view`, and into the
// image inside `write` (the tile's own pixels). A block's sample is the same whichever tile
// traces it: the block and its valid lanes are.
void AdaptiveSampler::firstPass(Work& w, const FirstPassView& view, int bx0, int by0, int bx1,
                                int by1, const RenderTile& write) const {
    TileTracer& tracer = w.tracer;
    const int width = frame_.width, height = frame_.height;
    for (int by = by0; by < by1; by += kBlock) {
        for (int bx = bx0; bx < bx1; bx += kBlock) {
            // Blocks are inside the tile written or wholly outside it (tiles are whole
            // blocks), and clipped to the image.
            const bool inside = bx >= write.x0 && bx < write.x1 && by >= write.y0 && by < write.y1;
            if (!frame_.covered(bx, by)) {
                // The background's codes and no hit.
                storeBlock(view, bx, by, missPlanes_, missSummary_);
                if (inside)
                    film_.writeBlock(tracer.missed.value, bx, by, width, height, 1.0f, true, 1);
                continue;
            }
            const float(*values)[kLanes] = tracer.block(bx, by, width, height, 1);
            // The block's planes (a code is the same of −0 and +0); lanes outside the image are
            // the background's, missed, and count in the summary as if they were pixels (which
            // only ever makes it less flat). One primitive hit by every lane (inside an
            // object) is one identity.
            const RTCHit16& hit = tracer.packet.hit;
            const bool one =
                allSame16(hit.geomID) && allSame16(hit.primID) && allSame16(hit.instID[0]);
            if (one && hit.geomID[0] == RTC_INVALID_GEOMETRY_ID) {
                // Every lane missed (a corner of a sphere's rectangle): the background's
                // values, so its codes, and no hit, as a block no object's bounds reach.
                storeBlock(view, bx, by, missPlanes_, missSummary_);
                if (inside) film_.writeBlock(values, bx, by, width, height, 1.0f, false, 1);
                continue;
            }
            Bytes16 planes[kSummaryPlanes] = {};
            alignas(16) std::uint8_t colour[kColorPlanes][kLanes];
            codes_.ofLanes(frame_.context.isa(), values + PacketOutput::kColor, kColorPlanes,
                           colour);
            for (int c = 0; c < kColorPlanes; ++c) planes[c] = loadBytes16(colour[c]);
            if (one) {
                const std::uint32_t id = hitIdentity(frame_.data, tracer.packet, 0);
                for (int b = 0; b < planeCount_ - kColorPlanes; ++b)
                    planes[kColorPlanes + b] = splatBytes(static_cast<std::uint8_t>(id >> (8 * b)));
            } else {
                alignas(16) std::uint32_t id[kLanes];
                for (int lane = 0; lane < kLanes; ++lane)
                    id[lane] =
                        tracer.valid[lane] ? hitIdentity(frame_.data, tracer.packet, lane) : 0u;
                for (int b = 0; b < planeCount_ - kColorPlanes; ++b)
                    planes[kColorPlanes + b] = byteOfWords16(id, b);
            }
            storeBlock(view, bx, by, planes, summarise(planes));
            if (inside) film_.writeBlock(values, bx, by, width, height, 1.0f, false, 1);
        }
    }
}

// The whole image: the first pass over every tile, then the second.
void AdaptiveSampler::firstPassTile(Work& w, int tile) const {
    if (scheduler_.stopped()) return;
    const RenderTile r = renderTileRect(frame_.width, frame_.height, tile);
    firstPass(w, whole_, r.x0, r.y0, r.x1, r.y1, r);
    scheduler_.finishTile(w.tracer, tile, false);
}

void AdaptiveSampler::refineWholeTile(Work& w, int tile) {
    if (scheduler_.stopped()) return;
    refineTile(w, whole_, tile);
    scheduler_.finishTile(w.tracer, tile, true);
}

// Tiles from elsewhere: both passes, the first over the tile and the blocks around it (the
// neighbours of its edge pixels), as the whole image's would trace them.
void AdaptiveSampler::ownTile(Work& w, int tile) {
    if (scheduler_.stopped()) return;
    const RenderTile r = renderTileRect(frame_.width, frame_.height, tile);
    const int bx0 = std::max(r.x0 - kBlock, 0);
    const int by0 = std::max(r.y0 - kBlock, 0);
    const int bx1 = std::min(r.x1 + kBlock, frame_.width);
    const int by1 = std::min(r.y1 + kBlock, frame_.height);
    FirstPassView own;
    for (int c = 0; c < kPlanes; ++c) own.plane[c] = w.own[c];
    own.summary = w.ownSummary;
    own.bx0 = bx0 / kBlock;
    own.by0 = by0 / kBlock;
    own.blocksX = kOwnBlocks;
    firstPass(w, own, bx0, by0, bx1, by1, r);
    ++w.tracer.tiles;
    refineTile(w, own, tile);
    scheduler_.finishTile(w.tracer, tile, true);
}

}  // namespace illum
