// SPDX-License-Identifier: Apache-2.0
#include "illum/render/integrator.h"

namespace illum {

namespace {

constexpr double kRelativeOffset = 2e-5;  // of the scene's size

}  // namespace

ShadingContext::ShadingContext(const detail::SceneData& data, const Camera& camera)
    : data_(data),
      // An orthographic camera has no single eye: its viewer is at infinity.
      infiniteViewer_(data.description.infiniteViewer || camera.orthographic()),
      eye_(camera.eye()),
      forward_(camera.forward()),
      miss_(data.description.depthCue ? data.description.depthCue->color
                                      : data.description.background),
      offset_(kRelativeOffset * data.scale),
      isa_(activeIsa()) {
    gouraud_ = std::make_unique<const GouraudCache>(data, *this);
}

SurfaceFactors ShadingContext::factorsAt(const LaneGeometry& g) const {
    SurfaceFactors f;
    const Material& m = data_.description.materials[g.material];
    f.opacity = m.opacity;
    if (!g.textured) return f;
    const MaterialMaps& maps = data_.description.materialMaps[g.material];
    const auto rgb = [&](const TextureMap& map) {
        const glm::vec4 s = map.sample(g.u, g.v);
        return Rgb(s.r, s.g, s.b);
    };
    if (maps.ambient) f.ambient = rgb(maps.ambient);
    if (maps.diffuse) {
        f.diffuse = rgb(maps.diffuse);
        // MTL: without map_Ka the ambient follows the diffuse texture (ka·Od with Od textured).
        if (!maps.ambient) f.ambient = f.diffuse;
    }
    if (maps.specular) f.specular = rgb(maps.specular);
    if (maps.emission) f.emission = rgb(maps.emission);
    if (maps.opacity) f.opacity *= maps.opacity.sampleScalar(g.u, g.v);
    return f;
}

Breakdown ShadingContext::localTerms(const SurfaceHit& hit, const Vec3& toViewer,
                                     std::span<const Rgb> visibility,
                                     std::span<LightTerms> perLight) const {
    const SceneDescription& d = data_.description;
    const LaneGeometry& g = hit.geometry;
    const Material& m = d.materials[g.material];
    Breakdown b;
    if (g.gouraud) {
        // SPEC §8: the vertex terms, interpolated with the hit's barycentrics.
        const bool front = glm::dot(Vec3(g.gx, g.gy, g.gz), hit.direction) <= 0.0;
        const GouraudTermsT<double> v = gouraud_->interpolate<double>(g, front);
        b.toViewer = toViewer;
        b.ambient = Rgb(v.ambient[0], v.ambient[1], v.ambient[2]);
        b.diffuse = Rgb(v.diffuse[0], v.diffuse[1], v.diffuse[2]);
        b.specular = Rgb(v.specular[0], v.specular[1], v.specular[2]);
        b.emission = m.emission;
        for (LightTerms& l : perLight) l = LightTerms{};
    } else {
        b = shade({hit.position, hit.normal}, toViewer, m, d.ambient, d.lights, d.model, visibility,
                  perLight);
    }
    if (g.textured) {
        const SurfaceFactors f = factorsAt(g);
        b.ambient *= f.ambient;
        b.diffuse *= f.diffuse;
        b.specular *= f.specular;
        b.emission *= f.emission;
    }
    b.total = b.ambient + b.diffuse + b.specular + b.emission;
    return b;
}

}  // namespace illum
