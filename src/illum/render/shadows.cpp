// SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <limits>
#include <vector>

#include "illum/render/integrator.h"
#include "illum/render/rays.h"
#include "illum/shading/optics.h"

namespace illum {

Rgb ShadingContext::lightVisibility(const Vec3& position, const Vec3& normal, const Light& light,
                                    std::uint64_t& shadowRays) const {
    Vec3 origin = position + offset_ * normal;
    Vec3 toLight;
    double distance = std::numeric_limits<double>::infinity();
    if (light.type == LightType::directional) {
        toLight = -light.direction;
    } else {
        toLight = light.position - origin;
        distance = glm::length(toLight);
        if (!(distance > offset_)) return Rgb(1.0);
        toLight /= distance;
    }
    if (glm::dot(toLight, normal) <= 0.0) return Rgb(1.0);  // unlit anyway: no ray needed
    RTCIntersectContext ictx;
    rtcInitIntersectContext(&ictx);
    if (!data_.anyTransparent) {
        RTCRay shadow;
        setRay(shadow, origin, toLight, static_cast<float>(distance - offset_));
        rtcOccluded1(data_.geometry->scene, &ictx, &shadow);
        ++shadowRays;
        return Rgb(shadow.tfar < 0.0f ? 0.0 : 1.0);  // Embree sets tfar = −inf when occluded
    }
    // Glass and dissolved surfaces let light through: kt·Tc (and 1 − d) at each one on the
    // way, no bending (no caustics); an opaque one stops it.
    Rgb through(1.0);
    double left = distance - offset_;
    constexpr int kMaxSurfaces = 64;
    for (int i = 0; i < kMaxSurfaces && left > 0.0; ++i) {
        RTCRayHit rh = rayHit(origin, toLight, static_cast<float>(std::min(left, 3.0e38)));
        rtcIntersect1(data_.geometry->scene, &ictx, &rh);
        ++shadowRays;
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return through;
        const LaneGeometry g =
            geometryOf(data_, rh.hit.instID[0], rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v);
        through *=
            shadowTransmittance(data_.description.materials[g.material], factorsAt(g).opacity);
        if (through == Rgb(0.0)) return through;
        const double t = static_cast<double>(rh.ray.tfar);
        origin += (t + offset_) * toLight;
        left -= t + offset_;
    }
    return through;
}

Rgb* ShadingContext::visibilityBuffer(std::size_t count) {
    // Per thread, grown once to the most lanes × lights asked for, never per ray.
    thread_local std::vector<Rgb> buffer;
    if (buffer.size() < count) buffer.resize(count);
    return buffer.data();
}

Vec3 ShadingContext::shadowOrigin(const LaneGeometry& g, const Vec3& p, const Vec3& facing) const {
    if (g.mesh < 0 || g.flat || glm::dot(facing, Vec3(g.gx, g.gy, g.gz)) < 0.0) return p;
    const detail::MeshSet& m = data_.geometry->meshes[static_cast<std::size_t>(g.mesh)];
    const std::uint32_t* t = m.indices + 3 * static_cast<std::size_t>(g.primitive);
    const double w[3] = {1.0 - g.b1 - g.b2, g.b1, g.b2};
    // Each vertex's tangent plane, p projected onto it, blended with the barycentrics.
    Vec3 q(0.0);
    for (int k = 0; k < 3; ++k) {
        const Vec3 v = m.position(t[k]);
        const Vec3 n = m.normal(t[k]);
        q += w[k] * (p - std::min(glm::dot(p - v, n), 0.0) * n);
    }
    return q;
}

}  // namespace illum
