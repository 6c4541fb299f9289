// SPDX-License-Identifier: Apache-2.0
#pragma once

// Shading a packet of 16 primary hits in float lanes, written once over the lane type and
// compiled three times, each in a file of its own with the flags of its instruction set:
// shade_lanes_sse.cpp (Float4, the baseline), shade_lanes_avx2.cpp (Float8, -mavx2 -mfma),
// shade_lanes_avx512.cpp (Float16, -mavx512f …). ShadingContext::shadePacket (packet.cpp)
// calls the one math/isa.h chose. Every lane is computed by the same operations in the same
// order whatever the width (no FMA contraction: -ffp-contract=off), so the three give the
// same bits; only which hits share a call differs.
//
// Include this header only in those three files. Their entry points are flattened (every
// inline function they call is compiled into them), so that no inline function of another
// header is emitted out of line from a file built for a wider instruction set, where the
// linker could pick that copy for the baseline code too (the isa.symbols test checks it).
// Internal to render.

#include <algorithm>
#include <array>
#include <cstring>
#include <new>
#include <type_traits>

#include "illum/render/integrator.h"
#include "illum/shading/combine.h"
#include "illum/shading/depth_cue.h"
#include "illum/shading/terms_core.h"

namespace illum {

namespace detail {

inline constexpr int kPacketLanes = 16;

// Writes lane k of `r` into lane `lane` of `out`.
template <typename Real>
inline void storeLane(const ShadingContext::LanesResult<Real>& r, int k, int lane,
                      PacketOutput& out) {
    using C = PacketOutput;
    const auto put3 = [&](int channel, const V3<Real>& v) {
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

/// Lane `lane` of the packet's rays into lane k of o, dir and t (gathering hits for shading).
template <typename Real>
inline void gatherRay(const RTCRayHit16& packet, int lane, int k, V3<Real>& o, V3<Real>& dir,
                      Real& t) {
    o.x[k] = packet.ray.org_x[lane];
    o.y[k] = packet.ray.org_y[lane];
    o.z[k] = packet.ray.org_z[lane];
    dir.x[k] = packet.ray.dir_x[lane];
    dir.y[k] = packet.ray.dir_y[lane];
    dir.z[k] = packet.ray.dir_z[lane];
    t[k] = packet.ray.tfar[lane];
}

/// The 32-bit ids (or valid flags) at `first`, one per lane of `Mask`.
template <typename Mask>
inline Mask idLanes(const void* first) {
    Mask m;
    std::memcpy(&m, first, sizeof m);
    return m;
}

/// Which lanes of the packet's row from lane `first` are valid and hit something.
template <typename Mask>
inline Mask hitLanes(const RTCRayHit16& packet, const int* valid, int first) {
    return (idLanes<Mask>(&valid[first]) != 0) &
           (idLanes<Mask>(&packet.hit.geomID[first]) != static_cast<int>(RTC_INVALID_GEOMETRY_ID));
}

#ifdef __AVX512F__
/// gatherRay's lanes for a row of 16 some of whose lanes hit (`hits`, n of them): the hits'
/// rays compressed to the front, the lanes after them repeating the last (the same floats,
/// moved by two instructions an array instead of lane by lane). (The masked forms, all lanes
/// on: GCC 12's unmasked ones read an undefined register that -Wuninitialized flags.)
inline void gatherHits16(const RTCRayHit16& packet, __mmask16 hits, int n, V3<Float16>& o,
                         V3<Float16>& dir, Float16& t) {
    constexpr __mmask16 kAll = 0xFFFF;
    const __m512i order = _mm512_maskz_min_epi32(
        kAll, _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15),
        _mm512_set1_epi32(n - 1));
    const auto pack = [&](const float* from) {
        return Float16(_mm512_maskz_permutexvar_ps(
            kAll, order, _mm512_maskz_compress_ps(hits, _mm512_loadu_ps(from))));
    };
    o = {pack(packet.ray.org_x), pack(packet.ray.org_y), pack(packet.ray.org_z)};
    dir = {pack(packet.ray.dir_x), pack(packet.ray.dir_y), pack(packet.ray.dir_z)};
    t = pack(packet.ray.tfar);
}

/// storeLane's colour for those hits: lane k of `colour` into the k-th lane `hits` holds.
inline void storeHitColours16(const V3<Float16>& colour, __mmask16 hits, PacketOutput& out) {
    const auto put = [&](float* to, Float16 v) {
        _mm512_storeu_ps(to, _mm512_mask_expand_ps(_mm512_loadu_ps(to), hits, __m512(v)));
    };
    put(out.value[PacketOutput::kColor], colour.x);
    put(out.value[PacketOutput::kColor + 1], colour.y);
    put(out.value[PacketOutput::kColor + 2], colour.z);
}
#endif

}  // namespace detail

template <typename Real>
[[gnu::flatten]] void ShadingContext::shadePacketLanes(const RTCRayHit16& packet, const int* valid,
                                                       PacketOutput& out,
                                                       std::uint64_t& shadowRays) const {
    constexpr int kW = kLaneCount<Real>;
    constexpr int kPacket = detail::kPacketLanes;
    using Mask = MaskOf<Real>;
    // The common cases, inside an object and at its silhouette: every lane that hit, hit the
    // same sphere, plane, box face or point (the same primitive of the same geometry of the
    // same instance). Then that primitive's geometry serves every lane, and each packet row of
    // kW lanes is one group: loaded straight from Embree's arrays where all of its lanes hit,
    // its hits gathered to the front where some missed (the rest repeat the last hit; in 16
    // lanes compressed there and expanded back, gatherHits16).
    const auto ids = [](const void* first) { return detail::idLanes<Mask>(first); };
    const auto hitsOf = [&](int first) { return detail::hitLanes<Mask>(packet, valid, first); };
    int firstHit = -1;
    for (int lane = 0; lane < kPacket && firstHit < 0; ++lane)
        if (valid[lane] && packet.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID) firstHit = lane;
    if (firstHit < 0) return;  // nothing hit
    const unsigned inst0 = packet.hit.instID[0][firstHit];
    const unsigned geom0 = packet.hit.geomID[firstHit];
    const unsigned prim0 = packet.hit.primID[firstHit];
    // (Not a mesh's triangle, whose normal is interpolated, nor a line's tube, whose normal
    // varies across the segment.)
    bool uniform = data_.geometry->slot(inst0, geom0).kind != detail::GeometryKind::mesh &&
                   data_.geometry->slot(inst0, geom0).kind != detail::GeometryKind::lines;
    if (uniform) {
        Mask same = Mask{} - 1;
        for (int first = 0; first < kPacket; first += kW)
            same &=
                ~hitsOf(first) | ((ids(&packet.hit.geomID[first]) == static_cast<int>(geom0)) &
                                  (ids(&packet.hit.primID[first]) == static_cast<int>(prim0)) &
                                  (ids(&packet.hit.instID[0][first]) == static_cast<int>(inst0)));
        uniform = allOf(same);
    }
    if (uniform)
        return shadeUniformPacket<Real>(packet, valid, out, shadowRays, inst0, geom0, prim0);
    if (shadeSmoothMeshPacket<Real>(packet, valid, out, shadowRays, inst0, geom0)) return;
    shadeGroupedPacket<Real>(packet, valid, out, shadowRays);
}

// Every lane that hit, hit one primitive (shadePacketLanes): its geometry serves every lane.
template <typename Real>
void ShadingContext::shadeUniformPacket(const RTCRayHit16& packet, const int* valid,
                                        PacketOutput& out, std::uint64_t& shadowRays,
                                        unsigned inst0, unsigned geom0, unsigned prim0) const {
    constexpr int kW = kLaneCount<Real>;
    constexpr int kPacket = detail::kPacketLanes;
    using Mask = MaskOf<Real>;
    const auto hitsOf = [&](int first) { return detail::hitLanes<Mask>(packet, valid, first); };
    const LaneGeometry one = geometryOf(data_, inst0, geom0, prim0);
    LanesGeometry<Real> g;
    g.sphere = Mask{} + (one.sphere ? -1 : 0);
    g.center = {broadcast<Real>(one.cx), broadcast<Real>(one.cy), broadcast<Real>(one.cz)};
    g.radius = broadcast<Real>(one.radius);
    g.normal = {broadcast<Real>(one.nx), broadcast<Real>(one.ny), broadcast<Real>(one.nz)};
    g.geometric = {broadcast<Real>(one.gx), broadcast<Real>(one.gy), broadcast<Real>(one.gz)};
    // Every lane's geometry is `one`, as the general path below gives each its own (a
    // point's vertex colour, for one, is a factor of its terms).
    for (int k = 0; k < kW; ++k) g.lanes[k] = &one;
    g.flat = one.flat;
    g.textured = one.textured;
    for (int row = 0; row < kPacket; row += kW) {
        const Mask hits = hitsOf(row);
        if (!anyOf(hits)) continue;
        if (allOf(hits)) {
            const V3<Real> o{loadLanes<Real>(&packet.ray.org_x[row]),
                             loadLanes<Real>(&packet.ray.org_y[row]),
                             loadLanes<Real>(&packet.ray.org_z[row])};
            const V3<Real> dir{loadLanes<Real>(&packet.ray.dir_x[row]),
                               loadLanes<Real>(&packet.ray.dir_y[row]),
                               loadLanes<Real>(&packet.ray.dir_z[row])};
            const LanesResult<Real> r =
                shadeLanes<Real>(o, dir, loadLanes<Real>(&packet.ray.tfar[row]), g, one.material,
                                 kW, out.aovs, shadowRays);
            if (out.aovs) {
                for (int k = 0; k < kW; ++k) detail::storeLane(r, k, row + k, out);
                continue;
            }
            storeLanes(&out.value[PacketOutput::kColor][row], r.color.x);
            storeLanes(&out.value[PacketOutput::kColor + 1][row], r.color.y);
            storeLanes(&out.value[PacketOutput::kColor + 2][row], r.color.z);
            continue;
        }
        V3<Real> o, dir;
        Real t;
#ifdef __AVX512F__
        if constexpr (std::is_same_v<Real, Float16>) {
            // The whole packet is one row: its hits compressed and expanded back.
            static_assert(kW == kPacket);
            if (!out.aovs) {
                const auto bits = _mm512_test_epi32_mask(__m512i(hits), __m512i(hits));
                const int n = __builtin_popcount(bits);
                detail::gatherHits16(packet, bits, n, o, dir, t);
                const LanesResult<Real> r =
                    shadeLanes<Real>(o, dir, t, g, one.material, n, false, shadowRays);
                detail::storeHitColours16(r.color, bits, out);
                continue;
            }
        }
#endif
        int lanes[kW];
        int n = 0;
        for (int k = 0; k < kW; ++k)
            if (hits[k]) lanes[n++] = row + k;
        for (int k = 0; k < kW; ++k)
            detail::gatherRay(packet, lanes[std::min(k, n - 1)], k, o, dir, t);
        const LanesResult<Real> r =
            shadeLanes<Real>(o, dir, t, g, one.material, n, out.aovs, shadowRays);
        for (int k = 0; k < n; ++k) detail::storeLane(r, k, lanes[k], out);
    }
}

// The general case (shadePacketLanes): each hit's own geometry, the hits grouped by material
// and shading, kW lanes a group.
template <typename Real>
void ShadingContext::shadeGroupedPacket(const RTCRayHit16& packet, const int* valid,
                                        PacketOutput& out, std::uint64_t& shadowRays) const {
    constexpr int kW = kLaneCount<Real>;
    constexpr int kPacket = detail::kPacketLanes;
    // The hit lanes' geometry, constructed lane by lane as they are read: default-constructing
    // all sixteen (their member initialisers) would clear 1.6 KB per packet for nothing.
    union Lanes {
        Lanes() {}  // NOLINT(modernize-use-equals-default): leaves the lanes unconstructed
        LaneGeometry lane[kPacket];
    } slots;
    LaneGeometry* const geometry = slots.lane;
    std::array<int, kPacket> order;
    // Groups are made of hits of one material shaded one way: Gouraud lanes apart.
    const auto keyOf = [](const LaneGeometry& lg) {
        return 2 * lg.material + (lg.gouraud ? 1 : 0);
    };
    int count = 0;
    for (int lane = 0; lane < kPacket; ++lane) {
        if (!valid[lane] || packet.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) continue;
        const float ng[3] = {packet.hit.Ng_x[lane], packet.hit.Ng_y[lane], packet.hit.Ng_z[lane]};
        new (&geometry[lane]) LaneGeometry(
            geometryOf(data_, packet.hit.instID[0][lane], packet.hit.geomID[lane],
                       packet.hit.primID[lane], packet.hit.u[lane], packet.hit.v[lane], ng));
        // Insertion by key: the hits of one group end up side by side.
        const int key = keyOf(geometry[lane]);
        int j = count++;
        for (; j > 0 && keyOf(geometry[order[j - 1]]) > key; --j) order[j] = order[j - 1];
        order[j] = lane;
    }
    for (int start = 0; start < count;) {
        const int key = keyOf(geometry[order[start]]);
        int end = start;
        while (end < count && end - start < kW && keyOf(geometry[order[end]]) == key) ++end;
        // Gather kW lanes; idle ones repeat the last hit (harmless work, no NaN).
        int lanes[kW];
        // Every lane of these is written below (not value-initialised: that clears 1 KB).
        V3<Real> o, dir;
        Real t;
        LanesGeometry<Real> g;
        for (int k = 0; k < kW; ++k) {
            const int lane = order[start + std::min(k, end - start - 1)];
            lanes[k] = lane;
            const LaneGeometry& lg = geometry[lane];
            detail::gatherRay(packet, lane, k, o, dir, t);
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
        const LanesResult<Real> r =
            shadeLanes<Real>(o, dir, t, g, key / 2, end - start, out.aovs, shadowRays);
        for (int k = 0; k < end - start; ++k) detail::storeLane(r, k, lanes[k], out);
        start = end;
    }
}

template <typename Real>
bool ShadingContext::shadeSmoothMeshPacket(const RTCRayHit16& packet, const int* valid,
                                           PacketOutput& out, std::uint64_t& shadowRays,
                                           unsigned inst0, unsigned geom0) const {
    constexpr int kW = kLaneCount<Real>;
    constexpr int kPacket = detail::kPacketLanes;
    using Mask = MaskOf<Real>;
    // Every lane that hit, hit one Phong-shaded mesh (not instanced, so Embree's Ng is in
    // world space) of one material, without vertex colours or maps: the mesh's interpolated
    // normals computed in lanes, by the operations geometryOf does lane by lane, so with the
    // same bits, and no LaneGeometry per lane (except what shadow rays' origins need).
    const detail::GeometrySlot& slot = data_.geometry->slot(inst0, geom0);
    if (slot.kind != detail::GeometryKind::mesh) return false;
    const detail::MeshSet& mesh = data_.geometry->meshes[static_cast<std::size_t>(slot.mesh)];
    if (mesh.mode != ShadingMode::phong || mesh.instanced || mesh.textured ||
        !mesh.source->colors.empty())
        return false;
    const auto ids = [](const void* first) { return detail::idLanes<Mask>(first); };
    const auto hitsOf = [&](int first) { return detail::hitLanes<Mask>(packet, valid, first); };
    Mask same = Mask{} - 1;
    for (int first = 0; first < kPacket; first += kW)
        same &= ~hitsOf(first) | ((ids(&packet.hit.geomID[first]) == static_cast<int>(geom0)) &
                                  (ids(&packet.hit.instID[0][first]) == static_cast<int>(inst0)));
    if (!allOf(same)) return false;
    int material = mesh.groupMaterials.front();
    if (mesh.groupMaterials.size() > 1) {
        bool first = true;
        for (int lane = 0; lane < kPacket; ++lane) {
            if (!valid[lane] || packet.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) continue;
            const int laneMaterial = mesh.materialOf(packet.hit.primID[lane]);
            if (first) material = laneMaterial;
            if (laneMaterial != material) return false;
            first = false;
        }
    }
    const SceneDescription& d = data_.description;
    const Real sign = broadcast<Real>(mesh.mirrored ? -1.0 : 1.0);
    const Real zero{};
    LanesGeometry<Real> g;
    g.sphere = Mask{};
    g.center = {zero, zero, zero};
    g.radius = zero;
    // Shadow rays start from the mesh's curved surface (shadowOrigin): it needs each lane's
    // triangle and barycentrics. Constructed only then (LaneGeometry's initialisers clear
    // 1.6 KB for sixteen).
    union Lanes {
        Lanes() {}  // NOLINT(modernize-use-equals-default): leaves the lanes unconstructed
        LaneGeometry lane[kW];
    } slots;
    for (int row = 0; row < kPacket; row += kW) {
        const Mask hits = hitsOf(row);
        if (!anyOf(hits)) continue;
        int lanes[kW];
        int n = 0;
        for (int k = 0; k < kW; ++k)
            if (hits[k]) lanes[n++] = row + k;
        V3<Real> o, dir, ng, n0, n1, n2;
        Real t, u, v;
        for (int k = 0; k < kW; ++k) {
            const int lane = lanes[std::min(k, n - 1)];
            detail::gatherRay(packet, lane, k, o, dir, t);
            u[k] = packet.hit.u[lane];
            v[k] = packet.hit.v[lane];
            ng.x[k] = packet.hit.Ng_x[lane];
            ng.y[k] = packet.hit.Ng_y[lane];
            ng.z[k] = packet.hit.Ng_z[lane];
            const std::uint32_t* tri = mesh.indices + 3 * std::size_t{packet.hit.primID[lane]};
            const float* a = mesh.normals + 3 * std::size_t{tri[0]};
            const float* b = mesh.normals + 3 * std::size_t{tri[1]};
            const float* c = mesh.normals + 3 * std::size_t{tri[2]};
            n0.x[k] = a[0];
            n0.y[k] = a[1];
            n0.z[k] = a[2];
            n1.x[k] = b[0];
            n1.y[k] = b[1];
            n1.z[k] = b[2];
            n2.x[k] = c[0];
            n2.y[k] = c[1];
            n2.z[k] = c[2];
        }
        // geometryOf's face normal (Embree's Ng, unit, negated for a mirrored mesh) and its
        // interpolated normal (the face normal where the corners' normals cancel).
        const Real fl = sqrtOf(dot(ng, ng));
        const V3<Real> face = ng * select(fl > zero, sign / fl, zero);
        const Real w0 = broadcast<Real>(1.0) - u - v;
        const V3<Real> s = w0 * n0 + u * n1 + v * n2;
        const Real nl = sqrtOf(dot(s, s));
        g.normal = select3(nl > zero, s / nl, face);
        g.geometric = face;
        if (d.shadows) {
            for (int k = 0; k < n; ++k) {
                const int lane = lanes[k];
                LaneGeometry& lg = *new (&slots.lane[k]) LaneGeometry;
                lg.material = material;
                lg.object = mesh.object;
                lg.mesh = slot.mesh;
                lg.primitive = packet.hit.primID[lane];
                lg.b1 = u[k];
                lg.b2 = v[k];
                lg.nx = g.normal.x[k];
                lg.ny = g.normal.y[k];
                lg.nz = g.normal.z[k];
                lg.gx = face.x[k];
                lg.gy = face.y[k];
                lg.gz = face.z[k];
                g.lanes[k] = &lg;
            }
        }
        const LanesResult<Real> r =
            shadeLanes<Real>(o, dir, t, g, material, n, out.aovs, shadowRays);
        if (n == kW && !out.aovs) {
            storeLanes(&out.value[PacketOutput::kColor][row], r.color.x);
            storeLanes(&out.value[PacketOutput::kColor + 1][row], r.color.y);
            storeLanes(&out.value[PacketOutput::kColor + 2][row], r.color.z);
        } else {
            for (int k = 0; k < n; ++k) detail::storeLane(r, k, lanes[k], out);
        }
    }
    return true;
}

template <typename Real>
[[gnu::flatten, gnu::noinline]] ShadingContext::LanesResult<Real> ShadingContext::shadeLanes(
    const V3<Real>& o, const V3<Real>& dir, Real t, const LanesGeometry<Real>& g, int material,
    int active, bool aovs, std::uint64_t& shadowRays) const {
    constexpr int kW = kLaneCount<Real>;
    const SceneDescription& d = data_.description;
    HitGeometryT<Real> hit =
        hitGeometryT(o, dir, t, g.sphere, g.center, g.radius, g.normal, g.geometric);
    const V3<Real> hitPoint = hit.position;
    if (g.flat) {
        // SPEC §8: flat faces are shaded at their centroids, L and V taken there.
        for (int k = 0; k < kW; ++k) {
            const LaneGeometry* lane = g.lanes[k];
            if (!lane || !lane->flat) continue;
            const Vec3 to = towardsCentroid(*lane, Vec3(o.x[k], o.y[k], o.z[k]));
            hit.position.x[k] = lane->px;
            hit.position.y[k] = lane->py;
            hit.position.z[k] = lane->pz;
            setLane(hit.direction, k, to);
        }
    }
    const V3<Real>& p = hit.position;
    const V3<Real>& n = hit.normal;
    const V3<Real> v = toViewer(hit.direction);
    const Material& m = d.materials[material];
    const V3<Real> zero3{Real{}, Real{}, Real{}};

    LanesResult<Real> r;
    r.nDotL = Real{};
    // Set by either branch (zeroed only where lanes are then set one by one: the five sums
    // of 16 lanes are 960 bytes).
    SumsT<Real> sums;
    if (g.gouraud) {
        sums = {zero3, zero3, zero3, zero3, zero3};
        // SPEC §8: the vertex terms of the frame, interpolated (no per-pixel model).
        for (int k = 0; k < active; ++k) {
            const LaneGeometry& lane = *g.lanes[k];
            const bool front = lane.gx * dir.x[k] + lane.gy * dir.y[k] + lane.gz * dir.z[k] <= 0.0f;
            const GouraudTermsT<float> terms = gouraud_->interpolate<float>(lane, front);
            setLane(sums.ambient, k, terms.ambient);
            setLane(sums.diffuse, k, terms.diffuse);
            setLane(sums.specular, k, terms.specular);
        }
        if (m.emission != Rgb(0.0)) sums.emission = broadcast3<Real>(m.emission);
        sums.total = sums.ambient + sums.diffuse + sums.specular + sums.emission;
        if (aovs && !d.lights.empty()) {
            const LightTermsT<Real> first =
                lightTermsT(p, n, v, m, d.lights[0], d.model.specularModel,
                            broadcast3<Real>(Rgb(1.0)), Detail::sums);
            r.nDotL = first.nDotL;
        }
    } else {
        sums = directSums<Real>(p, n, v, m, g, active, r.nDotL, shadowRays);
    }
    Real opacity = broadcast<Real>(m.opacity);
    if (g.textured) {
        // The material's maps, lane by lane: factors on the terms (they are linear in ka·Od,
        // kd·Od and ks·Os) and on d.
        V3<Real> fa = broadcast3<Real>(Rgb(1.0)), fd = fa, fs = fa, fe = fa;
        for (int k = 0; k < active; ++k) {
            const SurfaceFactors f = factorsAt(*g.lanes[k]);
            setLane(fa, k, f.ambient);
            setLane(fd, k, f.diffuse);
            setLane(fs, k, f.specular);
            setLane(fe, k, f.emission);
            opacity[k] = static_cast<float>(f.opacity);
        }
        sums.ambient = sums.ambient * fa;
        sums.diffuse = sums.diffuse * fd;
        sums.specular = sums.specular * fs;
        sums.emission = sums.emission * fe;
        sums.total = sums.ambient + sums.diffuse + sums.specular + sums.emission;
    }
    r.s0 = broadcast<Real>(1.0);
    if (d.depthCue || aovs) {
        // The depth along the view axis (or, under radial depth cueing, the distance to the
        // eye) of the point the ray met, for depth cueing and the depth AOV.
        const bool radial = d.depthCue && d.depthCue->radial;
        const V3<Real> fromEye = hitPoint - broadcast3<Real>(eye_);
        r.depth = radial ? sqrtOf(dot(fromEye, fromEye)) : dot(fromEye, broadcast3<Real>(forward_));
    }
    if (d.depthCue) r.s0 = depthCueScaleT(*d.depthCue, r.depth);
    if (aovs) {
        r.ambient = sums.ambient;
        r.diffuse = sums.diffuse;
        r.specular = sums.specular;
        r.normal = n;
    }
    r.reflected = r.transmitted = zero3;
    const bool secondary =
        d.maxDepth >= 1 && (m.reflection != Rgb(0.0) || m.transmission != Rgb(0.0));
    // Without maps every lane has the material's opacity.
    bool dissolved = !g.textured && active > 0 && opacity[0] < 1.0f;
    for (int k = 0; g.textured && k < active; ++k) dissolved = dissolved || opacity[k] < 1.0f;
    dissolved = dissolved && d.maxDepth >= 1;
    V3<Real> behind = zero3;
    if (secondary || dissolved) {
        // Mirrors, glass and dissolved surfaces: the secondary rays lane by lane, in double.
        for (int k = 0; k < active; ++k) {
            const Vec3 position(p.x[k], p.y[k], p.z[k]);
            const Vec3 point(hitPoint.x[k], hitPoint.y[k], hitPoint.z[k]);
            const Vec3 direction(hit.direction.x[k], hit.direction.y[k], hit.direction.z[k]);
            const Vec3 sphereNormal =
                g.sphere[k]
                    ? glm::normalize(position - Vec3(g.center.x[k], g.center.y[k], g.center.z[k]))
                    : Vec3(0.0);
            const Vec3 outward = g.sphere[k]
                                     ? sphereNormal
                                     : Vec3(g.geometric.x[k], g.geometric.y[k], g.geometric.z[k]);
            const Vec3 shadingOutward =
                g.sphere[k] ? sphereNormal : Vec3(g.normal.x[k], g.normal.y[k], g.normal.z[k]);
            if (secondary) {
                const SecondaryTerms st =
                    secondaryTerms(position, outward, direction, m, 1, shadowRays, shadingOutward);
                setLane(r.reflected, k, st.reflected);
                setLane(r.transmitted, k, st.transmitted);
            }
            if (opacity[k] < 1.0f) {
                // MTL's dissolve: what lies behind, along the same ray.
                const Vec3 through = Vec3(dir.x[k], dir.y[k], dir.z[k]) /
                                     glm::length(Vec3(dir.x[k], dir.y[k], dir.z[k]));
                const Rgb c = traceSecondary(point + offset_ * through, through, 1, shadowRays);
                setLane(behind, k, c);
            }
        }
    }
    r.color = combineT<Real>({sums.total, r.reflected, r.transmitted, dissolved, opacity, behind},
                             d.depthCue ? &*d.depthCue : nullptr, r.s0)
                  .color;
    return r;
}

// The model's local terms at kW hits (shadeLanes, but for Gouraud meshes): the shadow rays lane
// by lane, each (lane, light) visibility in a buffer of the thread's, then shadeT; the first
// light's N·L into nDotL.
template <typename Real>
SumsT<Real> ShadingContext::directSums(const V3<Real>& p, const V3<Real>& n, const V3<Real>& v,
                                       const Material& m, const LanesGeometry<Real>& g, int active,
                                       Real& nDotL, std::uint64_t& shadowRays) const {
    constexpr int kW = kLaneCount<Real>;
    const SceneDescription& d = data_.description;
    // Shadow rays, lane by lane; per (lane, light) visibility in a buffer of the thread's.
    const std::size_t lightCount = d.lights.size();
    Rgb* visibility = nullptr;
    if (d.shadows) {
        visibility = visibilityBuffer(static_cast<std::size_t>(kW) * lightCount);
        for (int k = 0; k < kW; ++k) {
            Vec3 position(p.x[k], p.y[k], p.z[k]);
            const Vec3 normal(n.x[k], n.y[k], n.z[k]);
            if (g.lanes[k] && k < active) position = shadowOrigin(*g.lanes[k], position, normal);
            for (std::size_t j = 0; j < lightCount; ++j)
                visibility[k * lightCount + j] =
                    k < active ? lightVisibility(position, normal, d.lights[j], shadowRays)
                               : Rgb(1.0);
        }
    }
    const auto visibilityOf = [&](std::size_t light) {
        if (!d.shadows) return broadcast3<Real>(Rgb(1.0));
        V3<Real> f{};
        for (int k = 0; k < kW; ++k) {
            const Rgb& c = visibility[k * lightCount + light];
            setLane(f, k, c);
        }
        return f;
    };
    return shadeT<Real>(p, n, v, m, d.ambient, d.lights, d.model, visibilityOf, Detail::sums,
                        [&nDotL](std::size_t i, const LightTermsT<Real>& terms) {
                            if (i == 0) nDotL = terms.nDotL;
                        });
}

}  // namespace illum
