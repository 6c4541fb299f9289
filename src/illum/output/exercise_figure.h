// SPDX-License-Identifier: Apache-2.0
#pragma once

// The lecture's exercise drawn (`illum eval --figure`): the assumed geometry of a probe with a
// sweep — the surface, its named points, the light's path PL0 → PL1 and the viewer's PV0 → PV1
// with arrows, N at each point and L at the current t — beside the plot of I(t) at each point
// with the current t marked. One Drawing, written as SVG or PNG (drawing.h).

#include "illum/output/drawing.h"
#include "illum/shading/probe.h"

namespace illum {

/// The figure of `probe` (which has a sweep; `result` = evaluateSweep(probe)) at sweep
/// position `t` in [0, 1]. The side view looks along the surface: up is the first point's
/// normal, right the light's direction of travel (the viewer's where the light stays put).
Drawing exerciseFigure(const Probe& probe, const SweepResult& result, double t);

}  // namespace illum
