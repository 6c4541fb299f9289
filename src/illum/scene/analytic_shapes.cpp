// SPDX-License-Identifier: Apache-2.0
#include "illum/scene/analytic_shapes.h"

#include <cmath>
#include <cstring>
#include <limits>

#include "illum/math/isa.h"
#include "illum/scene/sphere_lanes.h"

namespace illum::detail {

namespace {

void sphereBounds(const RTCBoundsFunctionArguments* args) {
    const auto* s = static_cast<const SphereSet*>(args->geometryUserPtr);
    const unsigned i = args->primID;
    RTCBounds* b = args->bounds_o;
    b->lower_x = s->centerX[i] - s->radius[i];
    b->lower_y = s->centerY[i] - s->radius[i];
    b->lower_z = s->centerZ[i] - s->radius[i];
    b->upper_x = s->centerX[i] + s->radius[i];
    b->upper_y = s->centerY[i] + s->radius[i];
    b->upper_z = s->centerZ[i] + s->radius[i];
}

template <bool kOcclusion>
inline void recordHit(RTCRayN* ray, RTCHitN* hit, unsigned n, unsigned i, float t, float nx,
                      float ny, float nz, unsigned primID, unsigned geomID, unsigned instID) {
    if constexpr (kOcclusion) {
        RTCRayN_tfar(ray, n, i) = -std::numeric_limits<float>::infinity();  // "occluded"
    } else {
        RTCRayN_tfar(ray, n, i) = t;
        RTCHitN_Ng_x(hit, n, i) = nx;
        RTCHitN_Ng_y(hit, n, i) = ny;
        RTCHitN_Ng_z(hit, n, i) = nz;
        RTCHitN_u(hit, n, i) = 0.0f;
        RTCHitN_v(hit, n, i) = 0.0f;
        RTCHitN_primID(hit, n, i) = primID;
        RTCHitN_geomID(hit, n, i) = geomID;
        RTCHitN_instID(hit, n, i, 0) = instID;
    }
}

void planeBounds(const RTCBoundsFunctionArguments* args) {
    const auto* p = static_cast<const PlaneSet*>(args->geometryUserPtr);
    const Vec3& n = p->normal[args->primID];
    const Vec3& o = p->point[args->primID];
    const float e = p->extent;
    RTCBounds* b = args->bounds_o;
    // Axis-aligned planes get thin bounds along their normal; others the whole cube.
    const auto slack = [](double oc) { return static_cast<float>(1e-4 * (1.0 + std::fabs(oc))); };
    const auto lo = [&](double nc, double oc) {
        return std::fabs(nc) == 1.0 ? static_cast<float>(oc) - slack(oc) : -e;
    };
    const auto hi = [&](double nc, double oc) {
        return std::fabs(nc) == 1.0 ? static_cast<float>(oc) + slack(oc) : e;
    };
    b->lower_x = lo(n.x, o.x);
    b->lower_y = lo(n.y, o.y);
    b->lower_z = lo(n.z, o.z);
    b->upper_x = hi(n.x, o.x);
    b->upper_y = hi(n.y, o.y);
    b->upper_z = hi(n.z, o.z);
}

// Ray–plane: (o + t·d − p)·n = 0, t = (p − o)·n / (d·n), within the bounding cube.
template <bool kOcclusion>
void planeIntersectN(int* valid, void* user, unsigned primID, unsigned geomID, RTCRayN* ray,
                     RTCHitN* hit, unsigned n, unsigned instID) {
    const auto* p = static_cast<const PlaneSet*>(user);
    const float nx = static_cast<float>(p->normal[primID].x);
    const float ny = static_cast<float>(p->normal[primID].y);
    const float nz = static_cast<float>(p->normal[primID].z);
    const float px = static_cast<float>(p->point[primID].x);
    const float py = static_cast<float>(p->point[primID].y);
    const float pz = static_cast<float>(p->point[primID].z);
    for (unsigned i = 0; i < n; ++i) {
        if (!valid[i]) continue;
        const float ox = RTCRayN_org_x(ray, n, i), oy = RTCRayN_org_y(ray, n, i),
                    oz = RTCRayN_org_z(ray, n, i);
        const float dx = RTCRayN_dir_x(ray, n, i), dy = RTCRayN_dir_y(ray, n, i),
                    dz = RTCRayN_dir_z(ray, n, i);
        const float dn = dx * nx + dy * ny + dz * nz;
        if (dn == 0.0f) continue;
        const float t = ((px - ox) * nx + (py - oy) * ny + (pz - oz) * nz) / dn;
        float& tfar = RTCRayN_tfar(ray, n, i);
        if (!(t > RTCRayN_tnear(ray, n, i) && t < tfar)) continue;
        const float hx = ox + t * dx, hy = oy + t * dy, hz = oz + t * dz;
        if (std::fabs(hx) > p->extent || std::fabs(hy) > p->extent || std::fabs(hz) > p->extent)
            continue;
        recordHit<kOcclusion>(ray, hit, n, i, t, nx, ny, nz, primID, geomID, instID);
    }
}

void planeIntersect(const RTCIntersectFunctionNArguments* args) {
    planeIntersectN<false>(args->valid, args->geometryUserPtr, args->primID, args->geomID,
                           RTCRayHitN_RayN(args->rayhit, args->N),
                           RTCRayHitN_HitN(args->rayhit, args->N), args->N,
                           args->context->instID[0]);
}

void planeOccluded(const RTCOccludedFunctionNArguments* args) {
    planeIntersectN<true>(args->valid, args->geometryUserPtr, args->primID, args->geomID, args->ray,
                          nullptr, args->N, args->context->instID[0]);
}

// A user geometry of `count` primitives described by `user`, with its callbacks.
RTCGeometry newUserGeometry(RTCDevice device, void* user, std::size_t count,
                            RTCBoundsFunction bounds, RTCIntersectFunctionN intersect,
                            RTCOccludedFunctionN occluded) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(count));
    rtcSetGeometryUserData(g, user);
    rtcSetGeometryBoundsFunction(g, bounds, nullptr);
    rtcSetGeometryIntersectFunction(g, intersect);
    rtcSetGeometryOccludedFunction(g, occluded);
    return g;
}

}  // namespace

RTCIntersectFunctionN sphereIntersectFunction() {
    // The lane width of the instruction set the renderer uses (math/isa.h).
    switch (activeIsa()) {
        case Isa::avx512:
            return sphereIntersectAvx512;
        case Isa::avx2:
            return sphereIntersectAvx2;
        case Isa::sse:
            break;
    }
    return sphereIntersectCallback<Float4>;
}

namespace {

// The occluded callback in the same lanes as sphereIntersectFunction's.
RTCOccludedFunctionN sphereOccludedFunction() {
    switch (activeIsa()) {
        case Isa::avx512:
            return sphereOccludedAvx512;
        case Isa::avx2:
            return sphereOccludedAvx2;
        case Isa::sse:
            break;
    }
    return sphereOccludedCallback<Float4>;
}

}  // namespace

RTCGeometry newSphereGeometry(RTCDevice device, SphereSet& spheres) {
    return newUserGeometry(device, &spheres, spheres.radius.size(), sphereBounds,
                           sphereIntersectFunction(), sphereOccludedFunction());
}

RTCGeometry newPlaneGeometry(RTCDevice device, PlaneSet& planes) {
    return newUserGeometry(device, &planes, planes.point.size(), planeBounds, planeIntersect,
                           planeOccluded);
}

}  // namespace illum::detail
