// SPDX-License-Identifier: Apache-2.0
#pragma once

// Gouraud shading's cache: the model evaluated at every vertex of the Gouraud-shaded meshes
// once per frame, lit from the front and from the back, and its interpolation at a hit,
// written once for the double path (secondary rays, explain) and the float lanes.

#include <cstdint>
#include <vector>

#include "illum/render/geometry.h"
#include "illum/scene/scene_data.h"

namespace illum {

class ShadingContext;

/// The interpolated Gouraud terms at one hit: ambient, diffuse and specular, R, G, B each.
template <typename Real>
struct GouraudTermsT {
    Real ambient[3] = {};
    Real diffuse[3] = {};
    Real specular[3] = {};
};

class GouraudCache {
  public:
    /// Evaluates the model at the vertices of `data`'s Gouraud meshes (in parallel), with the
    /// viewer and shadows of `context`.
    GouraudCache(const detail::SceneData& data, const ShadingContext& context);

    /// The vertex terms of mesh `mesh`'s vertex `vertex`, lit from the front (the side its
    /// normal points to) or the back: ambient, diffuse, specular, 3 floats each.
    const float* vertexTerms(int mesh, std::uint32_t vertex, bool front) const {
        return &terms_[static_cast<std::size_t>(mesh)]
                      [18 * static_cast<std::size_t>(vertex) + (front ? 0 : 9)];
    }

    /// SPEC §8: the colours of the corners of `g`'s triangle (a Gouraud mesh hit), weighted
    /// by its barycentrics, in `Real` (double, or float for one renderer lane).
    template <typename Real>
    GouraudTermsT<Real> interpolate(const LaneGeometry& g, bool front) const {
        const detail::MeshSet& mesh = data_.geometry->meshes[static_cast<std::size_t>(g.mesh)];
        const std::uint32_t* t = mesh.indices + 3 * static_cast<std::size_t>(g.primitive);
        const Real b1 = g.b1, b2 = g.b2;
        const Real w[3] = {Real(1) - b1 - b2, b1, b2};
        GouraudTermsT<Real> r;
        for (int k = 0; k < 3; ++k) {
            const float* v = vertexTerms(g.mesh, t[k], front);
            for (int c = 0; c < 3; ++c) {
                r.ambient[c] += w[k] * static_cast<Real>(v[c]);
                r.diffuse[c] += w[k] * static_cast<Real>(v[3 + c]);
                r.specular[c] += w[k] * static_cast<Real>(v[6 + c]);
            }
        }
        return r;
    }

  private:
    const detail::SceneData& data_;
    /// Per mesh (empty unless Gouraud-shaded): 18 floats per vertex, the front and back
    /// ambient, diffuse and specular terms.
    std::vector<std::vector<float>> terms_;
};

}  // namespace illum
