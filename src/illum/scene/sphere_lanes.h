// SPDX-License-Identifier: Apache-2.0
#pragma once

// Embree's callbacks for spheres, written once over the lane type: a packet of n rays is
// intersected kLaneCount<Real> at a time, the rest one by one. Compiled for Float4 in
// analytic_shapes.cpp and for Float8 and Float16 in sphere_lanes_avx2.cpp and
// sphere_lanes_avx512.cpp, each built for its instruction set; newSphereGeometry installs the
// ones math/isa.h chose. Each lane goes through the same float operations at every width, so
// the hits are the same bits. Include this only in those files: their entry points are
// flattened, as render/shade_lanes.h explains. Internal to scene.

#include <embree3/rtcore.h>

#include <cstring>
#include <limits>

#include "illum/math/lanes.h"
#include "illum/scene/scene_data.h"

namespace illum::detail {

// Ray–sphere: |o + t·d − c|² = r². With oc = o − c, b = oc·d, q = oc·oc − r², a = d·d:
// t = (−b ∓ sqrt(b² − a·q))/a; the nearer root inside (tnear, tfar), else the farther one
// (a ray starting inside the sphere).
template <typename Real, bool kOcclusion>
[[gnu::flatten]] inline void sphereIntersectLanes(const int* valid, const SphereSet& s,
                                                  unsigned primID, unsigned geomID, RTCRayN* ray,
                                                  RTCHitN* hit, unsigned n, unsigned instID) {
    constexpr unsigned kW = kLaneCount<Real>;
    using Mask = MaskOf<Real>;
    const float cx = s.centerX[primID], cy = s.centerY[primID], cz = s.centerZ[primID];
    const float r = s.radius[primID];
    const auto lanes = [](float& first) { return loadLanes<Real>(&first); };
    unsigned i = 0;
    for (; i + kW <= n; i += kW) {
        Mask active;
        std::memcpy(&active, valid + i, sizeof active);
        active = active != 0;
        if (!anyOf(active)) continue;
        const Real ox = lanes(RTCRayN_org_x(ray, n, i)) - cx;
        const Real oy = lanes(RTCRayN_org_y(ray, n, i)) - cy;
        const Real oz = lanes(RTCRayN_org_z(ray, n, i)) - cz;
        const Real dx = lanes(RTCRayN_dir_x(ray, n, i));
        const Real dy = lanes(RTCRayN_dir_y(ray, n, i));
        const Real dz = lanes(RTCRayN_dir_z(ray, n, i));
        const Real a = dx * dx + dy * dy + dz * dz;
        const Real b = ox * dx + oy * dy + oz * dz;
        const Real q = ox * ox + oy * oy + oz * oz - r * r;
        const Real disc = b * b - a * q;
        const Mask real = active & (disc >= 0.0f);
        if (!anyOf(real)) continue;
        const Real root = sqrtOf(maxOf(disc, Real{}));
        const Real tnear = lanes(RTCRayN_tnear(ray, n, i));
        float& tfarFirst = RTCRayN_tfar(ray, n, i);
        const Real tfar = lanes(tfarFirst);
        const Real t0 = (-b - root) / a;
        const Real t1 = (-b + root) / a;
        const Mask near = (t0 > tnear) & (t0 < tfar);
        const Mask far = (t1 > tnear) & (t1 < tfar);
        const Mask ok = real & (near | far);
        if (!anyOf(ok)) continue;
        const Real t = near ? t0 : t1;
        // Lanes that hit take the new values, the others keep theirs: whole rows written.
        const auto update = [&](float& first, Real value) {
            storeLanes(&first, ok ? value : loadLanes<Real>(&first));
        };
        const auto updateId = [&](unsigned& first, unsigned id) {
            Mask old;
            std::memcpy(&old, &first, sizeof old);
            const Mask updated = ok ? Mask{} + static_cast<int>(id) : old;
            std::memcpy(&first, &updated, sizeof updated);
        };
        if constexpr (kOcclusion) {
            update(tfarFirst, broadcast<Real>(-std::numeric_limits<float>::infinity()));
        } else {
            update(tfarFirst, t);  // tfar is known to lie in [tnear, tfar): no reload needed
            update(RTCHitN_Ng_x(hit, n, i), ox + t * dx);
            update(RTCHitN_Ng_y(hit, n, i), oy + t * dy);
            update(RTCHitN_Ng_z(hit, n, i), oz + t * dz);
            update(RTCHitN_u(hit, n, i), Real{});
            update(RTCHitN_v(hit, n, i), Real{});
            updateId(RTCHitN_primID(hit, n, i), primID);
            updateId(RTCHitN_geomID(hit, n, i), geomID);
            updateId(RTCHitN_instID(hit, n, i, 0), instID);
        }
    }
    for (; i < n; ++i) {
        if (!valid[i]) continue;
        const float ox = RTCRayN_org_x(ray, n, i) - cx;
        const float oy = RTCRayN_org_y(ray, n, i) - cy;
        const float oz = RTCRayN_org_z(ray, n, i) - cz;
        const float dx = RTCRayN_dir_x(ray, n, i);
        const float dy = RTCRayN_dir_y(ray, n, i);
        const float dz = RTCRayN_dir_z(ray, n, i);
        const float a = dx * dx + dy * dy + dz * dz;
        const float b = ox * dx + oy * dy + oz * dz;
        const float q = ox * ox + oy * oy + oz * oz - r * r;
        const float disc = b * b - a * q;
        if (disc < 0.0f) continue;
        const float root = std::sqrt(disc);
        const float tnear = RTCRayN_tnear(ray, n, i);
        const float tfar = RTCRayN_tfar(ray, n, i);
        float t = (-b - root) / a;
        if (!(t > tnear && t < tfar)) {
            t = (-b + root) / a;
            if (!(t > tnear && t < tfar)) continue;
        }
        if constexpr (kOcclusion) {
            RTCRayN_tfar(ray, n, i) = -std::numeric_limits<float>::infinity();  // "occluded"
        } else {
            RTCRayN_tfar(ray, n, i) = t;
            RTCHitN_Ng_x(hit, n, i) = ox + t * dx;
            RTCHitN_Ng_y(hit, n, i) = oy + t * dy;
            RTCHitN_Ng_z(hit, n, i) = oz + t * dz;
            RTCHitN_u(hit, n, i) = 0.0f;
            RTCHitN_v(hit, n, i) = 0.0f;
            RTCHitN_primID(hit, n, i) = primID;
            RTCHitN_geomID(hit, n, i) = geomID;
            RTCHitN_instID(hit, n, i, 0) = instID;
        }
    }
}

/// Embree's intersect and occluded callbacks for a SphereSet in kLaneCount<Real> lanes.
template <typename Real>
[[gnu::flatten]] inline void sphereIntersectCallback(const RTCIntersectFunctionNArguments* args) {
    sphereIntersectLanes<Real, false>(
        args->valid, *static_cast<const SphereSet*>(args->geometryUserPtr), args->primID,
        args->geomID, RTCRayHitN_RayN(args->rayhit, args->N),
        RTCRayHitN_HitN(args->rayhit, args->N), args->N, args->context->instID[0]);
}
template <typename Real>
[[gnu::flatten]] inline void sphereOccludedCallback(const RTCOccludedFunctionNArguments* args) {
    sphereIntersectLanes<Real, true>(
        args->valid, *static_cast<const SphereSet*>(args->geometryUserPtr), args->primID,
        args->geomID, args->ray, nullptr, args->N, args->context->instID[0]);
}

/// The callbacks in 8 and 16 lanes (sphere_lanes_avx2.cpp, sphere_lanes_avx512.cpp).
void sphereIntersectAvx2(const RTCIntersectFunctionNArguments* args);
void sphereOccludedAvx2(const RTCOccludedFunctionNArguments* args);
void sphereIntersectAvx512(const RTCIntersectFunctionNArguments* args);
void sphereOccludedAvx512(const RTCOccludedFunctionNArguments* args);

}  // namespace illum::detail
