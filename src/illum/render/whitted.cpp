// SPDX-License-Identifier: Apache-2.0
#include <limits>
#include <vector>

#include "illum/render/integrator.h"
#include "illum/render/rays.h"
#include "illum/shading/combine.h"
#include "illum/shading/optics.h"

namespace illum {

namespace {

// Per-light visibility of one secondary hit; one buffer per thread and recursion is not
// needed because the buffer is consumed before the next level is traced.
std::vector<Rgb>& secondaryVisibility() {
    thread_local std::vector<Rgb> buffer;
    return buffer;
}

}  // namespace

SecondaryTerms ShadingContext::secondaryTerms(const Vec3& position, const Vec3& outward,
                                              const Vec3& direction, const Material& m, int depth,
                                              std::uint64_t& rays,
                                              const Vec3& shadingOutward) const {
    // SPEC §7.2–7.4: the interface decides the rays and their weights; they are traced here.
    const InterfaceRays ir =
        interfaceRays(direction, outward, shadingOutward, m, data_.description.ior);
    SecondaryTerms st;
    st.entering = ir.entering;
    st.reflectedDirection = ir.reflected;
    st.transmittedDirection = ir.transmitted;
    st.eta = ir.eta;
    st.totalInternalReflection = ir.totalInternalReflection;
    const Vec3& offsetSide = ir.offsetSide;
    const SecondaryWeights& w = ir.weights;
    if (w.transmitted != Rgb(0.0))
        st.transmitted = w.transmitted * traceSecondary(position - offset_ * offsetSide,
                                                        st.transmittedDirection, depth, rays);
    if (w.reflected != Rgb(0.0))
        st.reflected = w.reflected * traceSecondary(position + offset_ * offsetSide,
                                                    st.reflectedDirection, depth, rays);
    return st;
}

Rgb ShadingContext::traceSecondary(const Vec3& origin, const Vec3& direction, int depth,
                                   std::uint64_t& rays) const {
    const SceneDescription& d = data_.description;
    RTCRayHit rh = rayHit(origin, direction, std::numeric_limits<float>::infinity());
    RTCIntersectContext ictx;
    rtcInitIntersectContext(&ictx);
    rtcIntersect1(data_.geometry->scene, &ictx, &rh);
    ++rays;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return miss_;
    const float ng[3] = {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z};
    const LaneGeometry g =
        geometryOf(data_, rh.hit.instID[0], rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v,
                   lineNg(data_, rh.hit.instID[0], rh.hit.geomID, ng));
    const SurfaceHit h = surfaceHitOf(origin, direction, static_cast<double>(rh.ray.tfar), g);
    std::vector<Rgb>& visibility = secondaryVisibility();
    visibility.assign(d.lights.size(), Rgb(1.0));
    if (d.shadows && !g.gouraud) {
        const Vec3 from = shadowOrigin(g, h.position, h.normal);
        for (std::size_t i = 0; i < d.lights.size(); ++i)
            visibility[i] = lightVisibility(from, h.normal, d.lights[i], rays);
    }
    const Material& m = d.materials[g.material];
    // The viewer of a secondary hit is where its ray came from: V = −D.
    const Rgb local =
        localTerms(h, -h.direction,
                   d.shadows ? std::span<const Rgb>(visibility) : std::span<const Rgb>(), {})
            .total;
    if (depth >= d.maxDepth) return local;
    SecondaryTerms st;
    if (m.reflection != Rgb(0.0) || m.transmission != Rgb(0.0))
        st = secondaryTerms(h.hitPoint, outwardNormal(g, h.hitPoint), direction, m, depth + 1, rays,
                            outwardShadingNormal(g, h.hitPoint));
    const double alpha = factorsAt(g).opacity;
    const Rgb behind =
        alpha < 1.0 ? traceSecondary(h.hitPoint + offset_ * direction, direction, depth + 1, rays)
                    : Rgb(0.0);
    // No depth cueing on secondary rays: it applies once, to the primary ray's colour.
    const Rgb color =
        toRgb(combine(local, st.reflected, st.transmitted, alpha < 1.0, alpha, behind, nullptr, 1.0)
                  .color);
    return color;
}

}  // namespace illum
