#include "illum/shading/depth_cue.h"

namespace illum {

double depthCueScale(const DepthCue& cue, double depth) {
    if (depth <= cue.front) return cue.frontScale;
    if (depth >= cue.back) return cue.backScale;
    // The lecture's z decreases with distance from the observer.
    const double z0 = -depth;
    const double zf = -cue.front;
    const double zb = -cue.back;
    return cue.backScale + (z0 - zb) * (cue.frontScale - cue.backScale) / (zf - zb);
}

Rgb applyDepthCue(const Rgb& color, double scale, const Rgb& atmosphere) {
    return scale * color + (1.0 - scale) * atmosphere;
}

}  // namespace illum
