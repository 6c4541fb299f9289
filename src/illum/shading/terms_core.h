// SPDX-License-Identifier: Apache-2.0
#pragma once

// The model's formulas, written once as templates over the arithmetic type: `double` for the
// breakdown (eval, explain, tests) and float lanes for the renderer, which shades 4, 8 or 16
// hits of one material at a time (Float4, Float8, Float16: math/isa.h). terms.h wraps the
// double instantiation in the public API.

#include <limits>
#include <span>

#include "illum/math/lanes.h"
#include "illum/shading/terms.h"

namespace illum {

template <typename Real>
struct LightTermsT {
    V3<Real> toLight, reflected, halfway;
    Real distance, attenuation, spot, nDotL, rDotV, nDotH;
    V3<Real> diffuse, specular;
};

template <typename Real>
struct SumsT {
    V3<Real> ambient, diffuse, specular, emission, total;
};

/// The specular coefficient at N·L = `nDotL`: ks, or the lecture's W(θ) under
/// `specular_weight: schlick`, W(θ) = ks + (1 − ks)(1 − cos θ)^5 with cos θ = max(N·L, 0).
template <typename Real>
inline V3<Real> specularWeightT(const Material& material, Real nDotL) {
    const V3<Real> ks = broadcast3<Real>(material.specular);
    if (material.specularWeight == SpecularWeight::constant) return ks;
    const Real one = broadcast<Real>(1.0);
    const Real m = one - minOf(maxOf(nDotL, broadcast<Real>(0.0)), one);
    const Real m2 = m * m;
    const Real m5 = m2 * m2 * m;
    return ks + (broadcast3<Real>(Rgb(1.0)) - ks) * m5;
}

/// SPEC §4.1: f_att for a positional light at distance d (> 0).
template <typename Real>
inline Real distanceAttenuationT(const Light& light, Real d) {
    const Real one = broadcast<Real>(1.0);
    switch (light.attenuation) {
        case AttenuationMode::none:
            return one;  // "denominador 1"
        case AttenuationMode::linear:
            return one / d;  // unclamped, as in the lecture
        case AttenuationMode::quadratic:
            return one / (d * d);  // unclamped, as in the lecture
        case AttenuationMode::polynomial:
            // min(1, 1/(kc + kl·d + kq·d²)); a zero denominator gives +inf, so 1.
            return minOf(
                one, one / (broadcast<Real>(light.constant) + broadcast<Real>(light.linear) * d +
                            broadcast<Real>(light.quadratic) * d * d));
    }
    return one;
}

/// SPEC §4.3: OpenGL's spot factor max(−L·S, 0)^exponent inside the cone, 0 outside.
template <typename Real>
inline Real spotFactorT(const Light& light, const V3<Real>& toLight) {
    // A cut-off of 180° is OpenGL's "no cone": the light shines everywhere, unweighted.
    if (light.type != LightType::spot || light.cutoffDegrees >= 180.0) return broadcast<Real>(1.0);
    const V3<Real> s = broadcast3<Real>(safeNormalize(light.direction));
    const Real cosAngle = -dot(toLight, s);
    const Real cosCutoff = broadcast<Real>(std::cos(light.cutoffDegrees * (M_PI / 180.0)));
    const Real inside = powerOf(maxOf(cosAngle, broadcast<Real>(0.0)), light.spotExponent);
    return select(cosAngle < cosCutoff, broadcast<Real>(0.0), inside);
}

/// One light's terms at points `p` with unit normals `n`, seen from unit directions `v`.
template <typename Real>
inline LightTermsT<Real> lightTermsT(const V3<Real>& p, const V3<Real>& n, const V3<Real>& v,
                                     const Material& material, const Light& light,
                                     SpecularModel specularModel, const V3<Real>& visibility,
                                     Detail detail) {
    const Real zero = broadcast<Real>(0.0);
    LightTermsT<Real> t;
    t.spot = broadcast<Real>(1.0);
    if (light.type == LightType::directional) {
        t.toLight = broadcast3<Real>(-safeNormalize(light.direction));
        t.distance = broadcast<Real>(std::numeric_limits<double>::infinity());
        t.attenuation = broadcast<Real>(1.0);  // SPEC §4.2: directional lights have f_att = 1
    } else {
        const V3<Real> offset = broadcast3<Real>(light.position) - p;
        t.distance = sqrtOf(dot(offset, offset));
        // A light at the shaded point has no direction: L = 0 and it contributes nothing.
        const auto atPoint = t.distance == zero;
        t.toLight = offset / select(atPoint, broadcast<Real>(1.0), t.distance);
        t.spot = spotFactorT(light, t.toLight);
        t.attenuation = select(atPoint, zero, distanceAttenuationT(light, t.distance) * t.spot);
    }
    const V3<Real>& l = t.toLight;
    const bool phong = specularModel == SpecularModel::phong;
    t.nDotL = dot(n, l);
    t.reflected = (broadcast<Real>(2.0) * t.nDotL) * n - l;  // SPEC §2: R = 2N(N·L) − L
    t.rDotV = dot(t.reflected, v);
    t.halfway = {zero, zero, zero};
    t.nDotH = zero;
    if (!phong || detail == Detail::full) {
        const V3<Real> sum = l + v;  // SPEC §2: H = (L + V)/|L + V|, 0 where L = −V
        const Real length = sqrtOf(dot(sum, sum));
        const auto degenerate = length == zero;
        t.halfway = select3(degenerate, V3<Real>{zero, zero, zero},
                            sum / select(degenerate, broadcast<Real>(1.0), length));
        t.nDotH = dot(n, t.halfway);
    }

    // No diffuse where N·L ≤ 0 and, SPEC §3.3, no highlight from a light behind the surface.
    const auto lit = t.nDotL > zero;
    const V3<Real> incoming = t.attenuation * broadcast3<Real>(light.intensity) * visibility;
    // SPEC §3.2: diffuse (Lambert) — f_att·Ipλ·kd·Odλ·max(N·L, 0)
    const V3<Real> diffuse =
        incoming * broadcast3<Real>(material.diffuse * material.diffuseColor) * t.nDotL;
    // SPEC §3.3: specular — Phong max(R·V, 0)^nλ or Blinn max(N·H, 0)^nλ, per-channel exponent.
    const Real cosAlpha = maxOf(phong ? t.rDotV : t.nDotH, zero);
    const Rgb& e = material.shininess;
    V3<Real> highlight;
    highlight.x = powerOf(cosAlpha, e.r);
    highlight.y = e.g == e.r ? highlight.x : powerOf(cosAlpha, e.g);
    highlight.z = e.b == e.r ? highlight.x : powerOf(cosAlpha, e.b);
    const V3<Real> specular =
        material.specularWeight == SpecularWeight::constant
            ? incoming * broadcast3<Real>(material.specular * material.specularColor) * highlight
            : incoming * specularWeightT(material, t.nDotL) *
                  broadcast3<Real>(material.specularColor) * highlight;
    const V3<Real> none{zero, zero, zero};
    t.diffuse = select3(lit, diffuse, none);
    t.specular = select3(lit, specular, none);
    return t;
}

/// The whole model: ambient + Σ lights (diffuse + specular), honouring the term switches.
/// `visibilityOf(i)` is light i's visibility factor (1: unshadowed); `perLight(i, terms)`
/// sees every light's terms (pass a no-op and Detail::sums when nobody looks).
template <typename Real, typename VisibilityOf, typename PerLight>
inline SumsT<Real> shadeT(const V3<Real>& p, const V3<Real>& n, const V3<Real>& v,
                          const Material& material, const Rgb& ambientIntensity,
                          std::span<const Light> lights, const ModelOptions& options,
                          VisibilityOf&& visibilityOf, Detail detail, PerLight&& perLight) {
    const Real zero = broadcast<Real>(0.0);
    const V3<Real> none{zero, zero, zero};
    SumsT<Real> s{none, none, none, none, none};
    if (options.ambient) s.ambient = broadcast3<Real>(ambientTerm(material, ambientIntensity));
    for (std::size_t i = 0; i < lights.size(); ++i) {
        LightTermsT<Real> t = lightTermsT(p, n, v, material, lights[i], options.specularModel,
                                          visibilityOf(i), detail);
        if (!options.diffuse) t.diffuse = none;
        if (!options.specular) t.specular = none;
        s.diffuse += t.diffuse;
        s.specular += t.specular;
        perLight(i, t);
    }
    // SPEC §3.4: I = ambient + Σ_lights (diffuse + specular); plus MTL's Ke if a material has it.
    s.total = s.ambient + s.diffuse + s.specular;
    if (material.emission != Rgb(0.0)) {
        s.emission = broadcast3<Real>(material.emission);
        s.total += s.emission;
    }
    return s;
}

}  // namespace illum
