// SPDX-License-Identifier: Apache-2.0
#pragma once

// Evaluating the model at points given by hand: the lecture's exercise. A probe holds one
// material, the lights and the viewer, and a list of surface points; an optional sweep moves
// the first light and the viewer together at the same speed from a start to an end position.

#include <optional>
#include <string>
#include <vector>

#include "illum/shading/terms.h"
#include "illum/shading/validate.h"

namespace illum {

struct ProbePoint {
    std::string name;  ///< optional label ("A", "P", "B")
    SurfacePoint surface;
};

struct Segment {
    Vec3 from{0.0};
    Vec3 to{0.0};
    Vec3 at(double t) const { return from + t * (to - from); }
};

/// Moves lights[0] (which must be positional) and/or the (local) viewer, t from 0 to 1 in
/// `samples` equal steps.
struct Sweep {
    std::optional<Segment> light;
    std::optional<Segment> viewer;
    int samples = 11;
};

struct Probe {
    std::vector<ProbePoint> points;
    Material material;
    Rgb ambientIntensity{1.0};  ///< Ia
    std::vector<Light> lights;
    Viewer viewer;
    ModelOptions options;
    std::optional<Sweep> sweep;
};

struct PointResult {
    ProbePoint point;
    Breakdown breakdown;
    std::vector<LightTerms> lights;
};

struct SweepSample {
    double t = 0.0;
    Vec3 light{0.0};
    Vec3 viewer{0.0};
    std::vector<PointResult> points;
};

/// The sample where a point's intensity (the sum of its channels) is greatest; the first such.
struct SweepMaximum {
    std::size_t point = 0;
    std::size_t sample = 0;
    double t = 0.0;
    Rgb intensity{0.0};
};

struct SweepResult {
    std::vector<SweepSample> samples;
    std::vector<SweepMaximum> maxima;  ///< one per point
};

/// What the model cannot evaluate in `probe`: bad ranges, a zero normal, a light or the viewer
/// at a point (also anywhere along a sweep). `field` is a model field (kd, intensity, ...) or
/// one of points, normal, lights, viewer, ambient, sweep, samples.
std::optional<Invalid> check(const Probe& probe);
/// Throws Error with check()'s message.
void validate(const Probe& probe);

/// The breakdown at every point of the probe (ignores the sweep).
std::vector<PointResult> evaluate(const Probe& probe);

/// Every sample of the probe's sweep, and the maximum per point. Requires probe.sweep.
SweepResult evaluateSweep(const Probe& probe);

/// What a sweep shows, from the terms: whether a point's specular term is zero at every
/// sample (then the viewer cannot matter), and the order of the points at t = 0.
struct SweepFindings {
    std::vector<bool> specularZero;       ///< per point
    std::vector<std::size_t> startOrder;  ///< point indices, brightest first, at t = 0
};
SweepFindings sweepFindings(const SweepResult& result);

}  // namespace illum
