// SPDX-License-Identifier: Apache-2.0
#include <cstring>
#include <vector>

#include "illum/render/integrator.h"
#include "illum/shading/combine.h"
#include "illum/shading/depth_cue.h"
#include "illum/shading/terms_core.h"

namespace illum {

ShadingContext::FourResult ShadingContext::shadeFour(const V3<Float4>& o, const V3<Float4>& dir,
                                                     Float4 t, const FourGeometry& g, int material,
                                                     int active, bool aovs,
                                                     std::uint64_t& shadowRays) const {
    const SceneDescription& d = data_.description;
    HitGeometryT<Float4> hit =
        hitGeometryT(o, dir, t, g.sphere, g.center, g.radius, g.normal, g.geometric);
    const V3<Float4> hitPoint = hit.position;
    if (g.flat) {
        // SPEC §8: flat faces are shaded at their centroids, L and V taken there.
        for (int k = 0; k < kLanes4; ++k) {
            const LaneGeometry* lane = g.lanes[k];
            if (!lane || !lane->flat) continue;
            const Vec3 to = towardsCentroid(*lane, Vec3(o.x[k], o.y[k], o.z[k]));
            hit.position.x[k] = lane->px;
            hit.position.y[k] = lane->py;
            hit.position.z[k] = lane->pz;
            setLane(hit.direction, k, to);
        }
    }
    const V3<Float4>& p = hit.position;
    const V3<Float4>& n = hit.normal;
    const V3<Float4> v = toViewer(hit.direction);
    const Material& m = d.materials[material];
    const V3<Float4> zero3{Float4{}, Float4{}, Float4{}};

    FourResult r;
    r.nDotL = Float4{};
    SumsT<Float4> sums{zero3, zero3, zero3, zero3, zero3};
    if (g.gouraud) {
        // SPEC §8: the vertex terms of the frame, interpolated (no per-pixel model).
        for (int k = 0; k < active; ++k) {
            const LaneGeometry& lane = *g.lanes[k];
            const bool front = lane.gx * dir.x[k] + lane.gy * dir.y[k] + lane.gz * dir.z[k] <= 0.0f;
            const GouraudTermsT<float> terms = gouraud_->interpolate<float>(lane, front);
            setLane(sums.ambient, k, terms.ambient);
            setLane(sums.diffuse, k, terms.diffuse);
            setLane(sums.specular, k, terms.specular);
        }
        if (m.emission != Rgb(0.0)) sums.emission = broadcast3<Float4>(m.emission);
        sums.total = sums.ambient + sums.diffuse + sums.specular + sums.emission;
        if (aovs && !d.lights.empty()) {
            const LightTermsT<Float4> first =
                lightTermsT(p, n, v, m, d.lights[0], d.model.specularModel,
                            broadcast3<Float4>(Rgb(1.0)), Detail::sums);
            r.nDotL = first.nDotL;
        }
    } else {
        // Shadow rays, lane by lane; per (lane, light) visibility in a buffer that grows
        // once per thread, never per ray.
        const std::size_t lightCount = d.lights.size();
        thread_local std::vector<Rgb> visibility;
        if (d.shadows) {
            visibility.resize(static_cast<std::size_t>(kLanes4) * lightCount);
            for (int k = 0; k < kLanes4; ++k) {
                Vec3 position(p.x[k], p.y[k], p.z[k]);
                const Vec3 normal(n.x[k], n.y[k], n.z[k]);
                if (g.lanes[k] && k < active)
                    position = shadowOrigin(*g.lanes[k], position, normal);
                for (std::size_t j = 0; j < lightCount; ++j)
                    visibility[k * lightCount + j] =
                        k < active ? lightVisibility(position, normal, d.lights[j], shadowRays)
                                   : Rgb(1.0);
            }
        }
        const auto visibilityOf = [&](std::size_t light) {
            if (!d.shadows) return broadcast3<Float4>(Rgb(1.0));
            V3<Float4> f{};
            for (int k = 0; k < kLanes4; ++k) {
                const Rgb& c = visibility[k * lightCount + light];
                setLane(f, k, c);
            }
            return f;
        };
        sums = shadeT<Float4>(p, n, v, m, d.ambient, d.lights, d.model, visibilityOf, Detail::sums,
                              [&r](std::size_t i, const LightTermsT<Float4>& terms) {
                                  if (i == 0) r.nDotL = terms.nDotL;
                              });
    }
    Float4 opacity = broadcast<Float4>(m.opacity);
    if (g.textured) {
        // The material's maps, lane by lane: factors on the terms (they are linear in ka·Od,
        // kd·Od and ks·Os) and on d.
        V3<Float4> fa = broadcast3<Float4>(Rgb(1.0)), fd = fa, fs = fa, fe = fa;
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
    r.s0 = broadcast<Float4>(1.0);
    if (d.depthCue || aovs) {
        // The depth along the view axis (or, under radial depth cueing, the distance to the
        // eye) of the point the ray met, for depth cueing and the depth AOV.
        const bool radial = d.depthCue && d.depthCue->radial;
        const V3<Float4> fromEye = hitPoint - broadcast3<Float4>(eye_);
        r.depth =
            radial ? sqrtOf(dot(fromEye, fromEye)) : dot(fromEye, broadcast3<Float4>(forward_));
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
    bool dissolved = false;
    for (int k = 0; k < active; ++k) dissolved = dissolved || opacity[k] < 1.0f;
    dissolved = dissolved && d.maxDepth >= 1;
    V3<Float4> behind = zero3;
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
            const Vec3 shadingOutward = g.sphere[k]  ? sphereNormal
                                        : g.lanes[k] ? outwardShadingNormal(*g.lanes[k], position)
                                                     : outward;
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
    r.color = combineT<Float4>({sums.total, r.reflected, r.transmitted, dissolved, opacity, behind},
                               d.depthCue ? &*d.depthCue : nullptr, r.s0)
                  .color;
    return r;
}

}  // namespace illum
