// SPDX-License-Identifier: Apache-2.0
#include "illum/render/tile_tracer.h"

namespace illum {

namespace {

// The valid lanes of a packet whose first n lanes are set: kLanes ints from
// kFirstLanesValid + kLanes − n.
constexpr int kFirstLanesValid[2 * kLanes] = {-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1,
                                              -1, -1, -1, -1, -1, 0,  0,  0,  0,  0,  0,
                                              0,  0,  0,  0,  0,  0,  0,  0,  0,  0};

}  // namespace

TileTracer::TileTracer(const Frame& frame) : frame_(frame) {
    rtcInitIntersectContext(&ictx_);
    ictx_.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    initPacket(packet);
    out.aovs = frame.aovs;
    missed.aovs = frame.aovs;
    for (int lane = 0; lane < kLanes; ++lane) missed.setMiss(lane, frame.miss, frame.depthCue);
}

void TileTracer::listTileSpheres(const RenderTile& t) {
    const PrimarySpheres& primary = frame_.primary;
    tileSphereCount_ = 0;
    for (std::size_t i = 0; i < primary.rects.size(); ++i) {
        const PixelRect& rect = primary.rects[i];
        if (rect.x1 < t.x0 || rect.x0 > t.x1 || rect.y1 < t.y0 || rect.y0 > t.y1) continue;
        tileSpheres_[tileSphereCount_++] = primary.prims[i];
    }
}

void TileTracer::traceScattered(int count, const float* x, const double* y) {
    std::memcpy(valid, kFirstLanesValid + kLanes - count, sizeof valid);
    // The rays as rawRays4 computes a block's (the same floats).
    raysAt(frame_.camera, frame_.context.isa(), count, x, y, packet);
    resetPacketHits(packet);
    if (frame_.primary.spheres == nullptr) return traceReady();
    RTCIntersectFunctionNArguments args = sphereArguments();
    for (int i = 0; i < tileSphereCount_; ++i) {
        args.primID = tileSpheres_[i];
        frame_.primary.intersect(&args);
    }
    shadeTraced();
}

}  // namespace illum
