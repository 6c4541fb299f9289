// SPDX-License-Identifier: Apache-2.0
#pragma once

// Atmospheric attenuation, "depth cueing" (docs/model.md §6).

#include "illum/math/lanes.h"
#include "illum/math/vec.h"

namespace illum {

/// Depth cueing with positive distances from the viewer: s0 = sf nearer than `front`,
/// s0 = sb beyond `back`, linear in between. Requires 0 ≤ front < back.
struct DepthCue {
    double front = 0.0;
    double back = 1.0;
    double frontScale = 1.0;  ///< sf
    double backScale = 0.0;   ///< sb
    Rgb color{0.0};           ///< Idc, the atmosphere's colour
    bool radial = false;      ///< depth is the distance to the eye, not eye-space depth
};

/// s0 = sb + (z0 − zb)(sf − sb)/(zf − zb) with z0 = −depth, zf = −front, zb = −back,
/// clamped to sf in front of `front` and to sb beyond `back`.
double depthCueScale(const DepthCue& cue, double depth);

/// depthCueScale for any arithmetic type (double, or the renderer's float lanes).
template <typename Real>
inline Real depthCueScaleT(const DepthCue& cue, Real depth) {
    // The lecture's z decreases with distance from the observer: z0 = −depth, zf = −front,
    // zb = −back; s0 = sb + (z0 − zb)(sf − sb)/(zf − zb), with plateaus outside [front, back].
    const Real sf = broadcast<Real>(cue.frontScale);
    const Real sb = broadcast<Real>(cue.backScale);
    const Real zb = broadcast<Real>(-cue.back);
    const Real zf = broadcast<Real>(-cue.front);
    const Real s0 = sb + (-depth - zb) * (sf - sb) / (zf - zb);
    return select(depth <= broadcast<Real>(cue.front), sf,
                  select(depth >= broadcast<Real>(cue.back), sb, s0));
}

/// I' = s0·I + (1 − s0)·Idc for any arithmetic type, per channel.
template <typename Real>
inline V3<Real> applyDepthCueT(const V3<Real>& color, Real scale, const Rgb& atmosphere) {
    return scale * color + (broadcast<Real>(1.0) - scale) * broadcast3<Real>(atmosphere);
}

/// I' = s0·I + (1 − s0)·Idc.
Rgb applyDepthCue(const Rgb& color, double scale, const Rgb& atmosphere);

}  // namespace illum
