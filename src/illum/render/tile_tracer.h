// SPDX-License-Identifier: Apache-2.0
#pragma once

// The tile tracer: a thread's packet of 16 primary rays and what tracing and shading it
// produce. Every pass traces through it: blocks of kBlock × kBlock pixels at stratified
// offsets (uniform sampling and adaptive's first pass), or rays scattered over a tile
// (adaptive refinement). In a scene of a few spheres (coverage.h, PrimarySpheres) a packet is
// tested against the spheres whose rectangle meets its block or tile, without Embree's
// traversal. Internal to render.

#include <embree3/rtcore.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <iterator>

#include "illum/render/frame.h"
#include "illum/render/packet.h"

namespace illum {

class TileTracer {
  public:
    explicit TileTracer(const Frame& frame);
    TileTracer(const TileTracer&) = delete;
    TileTracer& operator=(const TileTracer&) = delete;

    /// The sums of `side`×`side` stratified samples of the block at (bx, by), its lanes inside
    /// [0, x1) × [0, y1) valid: sum, or out's values where one sample without AOVs is summed
    /// (Film::writeBlock adds the +0 of the sum's start).
    const float (*block(int bx, int by, int x1, int y1, int side))[kLanes] {
        const bool direct = side == 1 && !frame_.aovs;
        if (!direct)
            for (int c = 0; c < frame_.channels; ++c)
                for (int lane = 0; lane < kLanes; ++lane) sum[c][lane] = 0.0f;
        if (bx + kBlock <= x1 && by + kBlock <= y1) {
            std::fill(std::begin(valid), std::end(valid), -1);  // a whole block
        } else {
            for (int lane = 0; lane < kLanes; ++lane)
                valid[lane] = (bx + lane % kBlock < x1 && by + lane / kBlock < y1) ? -1 : 0;
        }
        for (int sy = 0; sy < side; ++sy) {
            for (int sx = 0; sx < side; ++sx) {
                // Stratified k×k: sample (sx, sy) at the centre of its stratum.
                const double ox = (sx + 0.5) / side;
                const double oy = (sy + 0.5) / side;
                primaryRays(frame_.camera, frame_.context.isa(), bx, by, ox, oy, packet);
                tracePrimary(bx, by);
                if (direct) return out.value;

                for (int c = 0; c < frame_.channels; ++c)
                    for (int lane = 0; lane < kLanes; ++lane) sum[c][lane] += out.value[c][lane];
            }
        }
        return sum;
    }

    /// Lists the spheres whose rectangle meets tile t, in order, for traceScattered (a scene of
    /// a few spheres).
    void listTileSpheres(const RenderTile& t);

    /// Traces and shades the first `count` lanes (count ≤ 16), their rays through the image
    /// positions (x[i], y[i]) anywhere in the tile of the last listTileSpheres, into out.
    void traceScattered(int count, const float* x, const double* y);

    alignas(64) RTCRayHit16 packet;
    alignas(64) int valid[kLanes];
    float sum[PacketOutput::kCount][kLanes];
    PacketOutput out;
    PacketOutput missed;  ///< every lane the miss colour: what blocks no object reaches show
    std::uint64_t shadowRays = 0;
    int tiles = 0;  ///< tiles (of a pass) finished, not yet counted by the scheduler

  private:
    /// Shades the packet's lanes, traced, into out.
    void shadeTraced() {
        // (The colour alone by a copy of constant size, inlined, not a call.)
        if (frame_.aovs)
            std::memcpy(out.value, missed.value, sizeof out.value);
        else
            std::memcpy(out.value, missed.value, sizeof(float) * kLanes * 3);
        frame_.context.shadePacket(packet, valid, out, shadowRays);
    }
    /// Traces and shades the packet's lanes, ready for tracing, into out.
    void traceReady() {
        rtcIntersect16(valid, frame_.data.geometry->scene, &ictx_, &packet);
        shadeTraced();
    }
    RTCIntersectFunctionNArguments sphereArguments() {
        RTCIntersectFunctionNArguments args{};
        args.valid = valid;
        args.geometryUserPtr = const_cast<detail::SphereSet*>(frame_.primary.spheres);
        args.context = &ictx_;
        args.rayhit = reinterpret_cast<RTCRayHitN*>(&packet);
        args.N = kLanes;
        args.geomID = frame_.primary.geomID;
        return args;
    }
    /// traceReady for primary rays of the block at (bx, by): in a small scene of spheres, the
    /// spheres whose rectangle meets the block, in order, by their own callback.
    void tracePrimary(int bx, int by) {
        const PrimarySpheres& primary = frame_.primary;
        if (primary.spheres == nullptr) return traceReady();
        RTCIntersectFunctionNArguments args = sphereArguments();
        const double x0 = bx, x1 = bx + kBlock;
        const auto row = static_cast<std::size_t>(by / kBlock);
        for (std::uint32_t at = primary.rowFirst[row]; at < primary.rowFirst[row + 1]; ++at) {
            const std::uint32_t i = primary.rowRects[at];
            const PixelRect& r = primary.rects[i];
            if (r.x1 < x0 || r.x0 > x1) continue;  // the row's rectangles meet its y range
            args.primID = primary.prims[i];
            primary.intersect(&args);
        }
        shadeTraced();
    }

    const Frame& frame_;
    RTCIntersectContext ictx_;
    unsigned tileSpheres_[PrimarySpheres::kMaxPrimarySpheres];
    int tileSphereCount_ = 0;
};

}  // namespace illum
