// SPDX-License-Identifier: Apache-2.0
#pragma once

// The combining step, written once (SPEC §7.3, §6.1): what a ray sees at a hit is its local
// terms plus kr·I(reflected) + kt·I(transmitted); a dissolved surface (MTL's d) blends that with
// what lies behind it; depth cueing then blends the result with the atmosphere. Templates over
// the arithmetic type: float lanes for the renderer, double for secondary rays and explain.

#include "illum/math/lanes.h"
#include "illum/math/vec.h"
#include "illum/shading/depth_cue.h"

namespace illum {

/// MTL's dissolve: a surface of opacity d shows d·I(surface) + (1 − d)·I(behind), the ray
/// continued straight through.
template <typename Real, typename Colour>
inline Colour dissolveT(Real d, const Colour& surface, const Colour& behind) {
    return d * surface + (broadcast<Real>(1.0) - d) * behind;
}

/// The parts of a hit's colour, each already weighted.
template <typename Real>
struct HitPartsT {
    V3<Real> local;        ///< I of the local model (ambient + Σ diffuse + specular, Ke)
    V3<Real> reflected;    ///< kr·I(reflected ray), 0 without one
    V3<Real> transmitted;  ///< kt·Tc·I(transmitted ray), 0 without one
    bool dissolved = false;
    Real opacity{};   ///< d, where `dissolved`
    V3<Real> behind;  ///< I(the ray continued through), where `dissolved`
};

/// A hit's colour before and after depth cueing.
template <typename Real>
struct CombinedT {
    V3<Real> beforeDepthCue;
    V3<Real> color;
};

/// SPEC §7.3: local + kr·I(reflected) + kt·I(transmitted), then d·(…) + (1 − d)·I(behind) where
/// dissolved; SPEC §6.1: I' = s0·I + (1 − s0)·Idc where `depthCue` is given (primary rays).
template <typename Real>
inline CombinedT<Real> combineT(const HitPartsT<Real>& parts, const DepthCue* depthCue, Real s0) {
    CombinedT<Real> c;
    c.beforeDepthCue = parts.local + parts.reflected + parts.transmitted;
    if (parts.dissolved)
        c.beforeDepthCue = dissolveT(parts.opacity, c.beforeDepthCue, parts.behind);
    c.color = depthCue ? applyDepthCueT(c.beforeDepthCue, s0, depthCue->color) : c.beforeDepthCue;
    return c;
}

/// combineT in double on Rgb values (secondary rays, explain).
inline CombinedT<double> combine(const Rgb& local, const Rgb& reflected, const Rgb& transmitted,
                                 bool dissolved, double opacity, const Rgb& behind,
                                 const DepthCue* depthCue, double s0) {
    const auto v = [](const Rgb& c) { return V3<double>{c.r, c.g, c.b}; };
    return combineT<double>({v(local), v(reflected), v(transmitted), dissolved, opacity, v(behind)},
                            depthCue, s0);
}

inline Rgb toRgb(const V3<double>& v) { return {v.x, v.y, v.z}; }

}  // namespace illum
