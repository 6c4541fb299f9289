#pragma once

// Atmospheric attenuation, "depth cueing" (SPEC.md, "Atmospheric attenuation").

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

/// I' = s0·I + (1 − s0)·Idc.
Rgb applyDepthCue(const Rgb& color, double scale, const Rgb& atmosphere);

}  // namespace illum
