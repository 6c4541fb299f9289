// SPDX-License-Identifier: Apache-2.0
#include "illum/render/gouraud.h"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "illum/render/integrator.h"

namespace illum {

GouraudCache::GouraudCache(const detail::SceneData& data, const ShadingContext& context)
    : data_(data) {
    // SPEC §8: the model at every vertex of such meshes, once per frame, lit from both sides.
    const SceneDescription& d = data.description;
    terms_.resize(data.geometry->meshes.size());
    for (std::size_t i = 0; i < data.geometry->meshes.size(); ++i) {
        const detail::MeshSet& m = data.geometry->meshes[i];
        if (m.mode != ShadingMode::gouraud) continue;
        std::vector<float>& out = terms_[i];
        out.assign(18 * m.vertexCount, 0.0f);
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, m.vertexCount, 1024),
            [&](const tbb::blocked_range<std::size_t>& r) {
                std::uint64_t rays = 0;
                std::vector<Rgb> visibility(d.lights.size(), Rgb(1.0));
                for (std::size_t vtx = r.begin(); vtx != r.end(); ++vtx) {
                    const auto id = static_cast<std::uint32_t>(vtx);
                    const Vec3 p = m.position(id);
                    const Vec3 outward = m.normal(id);
                    const Material& material =
                        d.materials[static_cast<std::size_t>(m.materialOfVertex(vtx))];
                    const Vec3 v = context.viewerDirectionFrom(p);
                    for (int side = 0; side < 2; ++side) {
                        const Vec3 n = side == 0 ? outward : -outward;
                        if (d.shadows)
                            for (std::size_t l = 0; l < d.lights.size(); ++l)
                                visibility[l] = context.lightVisibility(p, n, d.lights[l], rays);
                        const Breakdown b = shade(
                            {p, n}, v, material, d.ambient, d.lights, d.model,
                            d.shadows ? std::span<const Rgb>(visibility) : std::span<const Rgb>());
                        float* o = &out[18 * vtx + 9 * static_cast<std::size_t>(side)];
                        for (int c = 0; c < 3; ++c) {
                            o[c] = static_cast<float>(b.ambient[c]);
                            o[3 + c] = static_cast<float>(b.diffuse[c]);
                            o[6 + c] = static_cast<float>(b.specular[c]);
                        }
                    }
                }
            });
    }
}

}  // namespace illum
