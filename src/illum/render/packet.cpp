// SPDX-License-Identifier: Apache-2.0
#include "illum/render/packet.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>

#include "illum/render/integrator.h"

namespace illum {

namespace {

constexpr int kPacket = 16;

}  // namespace

void initPacket(RTCRayHit16& packet) {
    for (int lane = 0; lane < kPacket; ++lane) {
        packet.ray.time[lane] = 0.0f;
        packet.ray.mask[lane] = 0xFFFFFFFFu;
        packet.ray.id[lane] = static_cast<unsigned>(lane);
        packet.ray.flags[lane] = 0;
    }
}

void resetPacketHits(RTCRayHit16& packet) {
    for (int lane = 0; lane < kPacket; ++lane) {
        packet.ray.tnear[lane] = 0.0f;
        packet.ray.tfar[lane] = std::numeric_limits<float>::infinity();
        packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
    }
}

namespace {

Float4 load4(const float* p) {
    Float4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

void store4(float* p, Float4 v) { std::memcpy(p, &v, sizeof v); }

// Writes lane k of `r` into lane `lane` of `out`.
void storeLane(const ShadingContext::FourResult& r, int k, int lane, PacketOutput& out) {
    using C = PacketOutput;
    const auto put3 = [&](int channel, const V3<Float4>& v) {
        out.value[channel][lane] = v.x[k];
        out.value[channel + 1][lane] = v.y[k];
        out.value[channel + 2][lane] = v.z[k];
    };
    put3(C::kColor, r.color);
    if (!out.aovs) return;
    put3(C::kAmbient, r.ambient);
    put3(C::kDiffuse, r.diffuse);
    put3(C::kSpecular, r.specular);
    put3(C::kNormal, r.normal);
    put3(C::kReflected, r.reflected);
    put3(C::kTransmitted, r.transmitted);
    out.value[C::kDepth][lane] = r.depth[k];
    out.value[C::kS0][lane] = r.s0[k];
    out.value[C::kNDotL][lane] = r.nDotL[k];
}

}  // namespace

void ShadingContext::shadePacket(const RTCRayHit16& packet, const int* valid, PacketOutput& out,
                                 std::uint64_t& shadowRays) const {
    // The common case inside an object: every lane hit the same sphere, plane or box face
    // (the same primitive of the same geometry of the same instance). Then each packet row of
    // four lanes is one group, loaded straight from Embree's arrays.
    const unsigned inst0 = packet.hit.instID[0][0];
    const unsigned geom0 = packet.hit.geomID[0];
    const unsigned prim0 = packet.hit.primID[0];
    // (Not a mesh's triangle, whose normal is interpolated, nor a line's tube, whose normal
    // varies across the segment.)
    bool uniform = geom0 != RTC_INVALID_GEOMETRY_ID &&
                   data_.geometry->slot(inst0, geom0).kind != detail::GeometryKind::mesh &&
                   data_.geometry->slot(inst0, geom0).kind != detail::GeometryKind::lines;
    for (int lane = 0; lane < kPacket && uniform; ++lane)
        uniform = valid[lane] && packet.hit.geomID[lane] == geom0 &&
                  packet.hit.primID[lane] == prim0 && packet.hit.instID[0][lane] == inst0;
    if (uniform) {
        const LaneGeometry one = geometryOf(data_, inst0, geom0, prim0);
        FourGeometry g;
        g.sphere = Mask4{} + (one.sphere ? -1 : 0);
        g.center = {Float4{} + one.cx, Float4{} + one.cy, Float4{} + one.cz};
        g.radius = Float4{} + one.radius;
        g.normal = {Float4{} + one.nx, Float4{} + one.ny, Float4{} + one.nz};
        g.geometric = {Float4{} + one.gx, Float4{} + one.gy, Float4{} + one.gz};
        for (int row = 0; row < kPacket; row += kLanes4) {
            const V3<Float4> o{load4(&packet.ray.org_x[row]), load4(&packet.ray.org_y[row]),
                               load4(&packet.ray.org_z[row])};
            const V3<Float4> dir{load4(&packet.ray.dir_x[row]), load4(&packet.ray.dir_y[row]),
                                 load4(&packet.ray.dir_z[row])};
            const FourResult r = shadeFour(o, dir, load4(&packet.ray.tfar[row]), g, one.material,
                                           kLanes4, out.aovs, shadowRays);
            if (out.aovs) {
                for (int k = 0; k < kLanes4; ++k) storeLane(r, k, row + k, out);
                continue;
            }
            store4(&out.value[PacketOutput::kColor][row], r.color.x);
            store4(&out.value[PacketOutput::kColor + 1][row], r.color.y);
            store4(&out.value[PacketOutput::kColor + 2][row], r.color.z);
        }
        return;
    }

    std::array<LaneGeometry, kPacket> geometry;
    std::array<int, kPacket> order;
    // Groups are made of hits of one material shaded one way: Gouraud lanes apart.
    const auto keyOf = [](const LaneGeometry& lg) {
        return 2 * lg.material + (lg.gouraud ? 1 : 0);
    };
    int count = 0;
    for (int lane = 0; lane < kPacket; ++lane) {
        if (!valid[lane] || packet.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) continue;
        const float ng[3] = {packet.hit.Ng_x[lane], packet.hit.Ng_y[lane], packet.hit.Ng_z[lane]};
        geometry[lane] =
            geometryOf(data_, packet.hit.instID[0][lane], packet.hit.geomID[lane],
                       packet.hit.primID[lane], packet.hit.u[lane], packet.hit.v[lane], ng);
        // Insertion by key: the hits of one group end up side by side.
        const int key = keyOf(geometry[lane]);
        int j = count++;
        for (; j > 0 && keyOf(geometry[order[j - 1]]) > key; --j) order[j] = order[j - 1];
        order[j] = lane;
    }
    for (int start = 0; start < count;) {
        const int key = keyOf(geometry[order[start]]);
        int end = start;
        while (end < count && end - start < kLanes4 && keyOf(geometry[order[end]]) == key) ++end;
        // Gather four lanes; idle ones repeat the first hit (harmless work, no NaN).
        int lanes[kLanes4];
        V3<Float4> o{}, dir{};
        Float4 t{};
        FourGeometry g{};
        for (int k = 0; k < kLanes4; ++k) {
            const int lane = order[start + std::min(k, end - start - 1)];
            lanes[k] = lane;
            const LaneGeometry& lg = geometry[lane];
            o.x[k] = packet.ray.org_x[lane];
            o.y[k] = packet.ray.org_y[lane];
            o.z[k] = packet.ray.org_z[lane];
            dir.x[k] = packet.ray.dir_x[lane];
            dir.y[k] = packet.ray.dir_y[lane];
            dir.z[k] = packet.ray.dir_z[lane];
            t[k] = packet.ray.tfar[lane];
            g.sphere[k] = lg.sphere ? -1 : 0;
            g.center.x[k] = lg.cx;
            g.center.y[k] = lg.cy;
            g.center.z[k] = lg.cz;
            g.radius[k] = lg.radius;
            g.normal.x[k] = lg.nx;
            g.normal.y[k] = lg.ny;
            g.normal.z[k] = lg.nz;
            g.geometric.x[k] = lg.gx;
            g.geometric.y[k] = lg.gy;
            g.geometric.z[k] = lg.gz;
            g.lanes[k] = &lg;
            g.flat = g.flat || lg.flat;
            g.textured = g.textured || lg.textured;
        }
        g.gouraud = (key & 1) != 0;
        const FourResult r = shadeFour(o, dir, t, g, key / 2, end - start, out.aovs, shadowRays);
        for (int k = 0; k < end - start; ++k) storeLane(r, k, lanes[k], out);
        start = end;
    }
}

}  // namespace illum
