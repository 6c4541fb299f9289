// SPDX-License-Identifier: Apache-2.0
#include "illum/scene/analytic_shapes.h"

#include <cmath>
#include <cstring>
#include <limits>

#include "illum/math/lanes.h"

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

// Ray–sphere: |o + t·d − c|² = r². With oc = o − c, b = oc·d, q = oc·oc − r², a = d·d:
// t = (−b ∓ sqrt(b² − a·q))/a; the nearer root inside (tnear, tfar), else the farther one
// (a ray starting inside the sphere). Four lanes at a time where the packet allows.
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

Float4 load4(const float* p) {
    Float4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

template <bool kOcclusion>
void sphereIntersectN(int* valid, void* user, unsigned primID, unsigned geomID, RTCRayN* ray,
                      RTCHitN* hit, unsigned n, unsigned instID) {
    const auto* s = static_cast<const SphereSet*>(user);
    const float cx = s->centerX[primID], cy = s->centerY[primID], cz = s->centerZ[primID];
    const float r = s->radius[primID];
    unsigned i = 0;
    for (; i + 4 <= n; i += 4) {
        Mask4 active;
        std::memcpy(&active, valid + i, sizeof active);
        if (!(active[0] | active[1] | active[2] | active[3])) continue;
        const Float4 ox = load4(&RTCRayN_org_x(ray, n, i)) - cx;
        const Float4 oy = load4(&RTCRayN_org_y(ray, n, i)) - cy;
        const Float4 oz = load4(&RTCRayN_org_z(ray, n, i)) - cz;
        const Float4 dx = load4(&RTCRayN_dir_x(ray, n, i));
        const Float4 dy = load4(&RTCRayN_dir_y(ray, n, i));
        const Float4 dz = load4(&RTCRayN_dir_z(ray, n, i));
        const Float4 a = dx * dx + dy * dy + dz * dz;
        const Float4 b = ox * dx + oy * dy + oz * dz;
        const Float4 q = ox * ox + oy * oy + oz * oz - r * r;
        const Float4 disc = b * b - a * q;
        const Mask4 real = (active != 0) & (disc >= 0.0f);
        if (!(real[0] | real[1] | real[2] | real[3])) continue;
        const Float4 root = sqrtOf(maxOf(disc, Float4{}));
        const Float4 tnear = load4(&RTCRayN_tnear(ray, n, i));
        const Float4 tfar = load4(&RTCRayN_tfar(ray, n, i));
        const Float4 t0 = (-b - root) / a;
        const Float4 t1 = (-b + root) / a;
        const Mask4 near = (t0 > tnear) & (t0 < tfar);
        const Mask4 far = (t1 > tnear) & (t1 < tfar);
        const Mask4 ok = real & (near | far);
        const Float4 t = near ? t0 : t1;
        for (unsigned k = 0; k < 4; ++k) {
            if (!ok[k]) continue;
            recordHit<kOcclusion>(ray, hit, n, i + k, t[k], ox[k] + t[k] * dx[k],
                                  oy[k] + t[k] * dy[k], oz[k] + t[k] * dz[k], primID, geomID,
                                  instID);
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
        recordHit<kOcclusion>(ray, hit, n, i, t, ox + t * dx, oy + t * dy, oz + t * dz, primID,
                              geomID, instID);
    }
}

void sphereIntersect(const RTCIntersectFunctionNArguments* args) {
    sphereIntersectN<false>(args->valid, args->geometryUserPtr, args->primID, args->geomID,
                            RTCRayHitN_RayN(args->rayhit, args->N),
                            RTCRayHitN_HitN(args->rayhit, args->N), args->N,
                            args->context->instID[0]);
}

void sphereOccluded(const RTCOccludedFunctionNArguments* args) {
    sphereIntersectN<true>(args->valid, args->geometryUserPtr, args->primID, args->geomID,
                           args->ray, nullptr, args->N, args->context->instID[0]);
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

RTCGeometry newSphereGeometry(RTCDevice device, SphereSet& spheres) {
    return newUserGeometry(device, &spheres, spheres.radius.size(), sphereBounds, sphereIntersect,
                           sphereOccluded);
}

RTCGeometry newPlaneGeometry(RTCDevice device, PlaneSet& planes) {
    return newUserGeometry(device, &planes, planes.point.size(), planeBounds, planeIntersect,
                           planeOccluded);
}

}  // namespace illum::detail
