#include "illum/shading/depth_cue.h"

namespace illum {

double depthCueScale(const DepthCue& cue, double depth) { return depthCueScaleT(cue, depth); }

Rgb applyDepthCue(const Rgb& color, double scale, const Rgb& atmosphere) {
    return scale * color + (1.0 - scale) * atmosphere;
}

}  // namespace illum
