// SPDX-License-Identifier: Apache-2.0
#include "illum/shading/depth_cue.h"

namespace illum {

double depthCueScale(const DepthCue& cue, double depth) { return depthCueScaleT(cue, depth); }

Rgb applyDepthCue(const Rgb& color, double scale, const Rgb& atmosphere) {
    const V3<double> c = applyDepthCueT(V3<double>{color.r, color.g, color.b}, scale, atmosphere);
    return {c.x, c.y, c.z};
}

}  // namespace illum
