// SPDX-License-Identifier: Apache-2.0
#pragma once

// A small SVG line plot, written by the project: series of (x, y) points with marked maxima,
// labelled axes, and optionally animated with SMIL (a marker at the current x, a dot on each
// series), which browsers play in an <img>. Used by `illum eval --plot` for the lecture's
// exercise.

#include <string>
#include <vector>

#include "illum/i18n/catalog.h"

namespace illum {

struct PlotSeries {
    std::string label;
    std::vector<double> x;
    std::vector<double> y;
    int marked = -1;  ///< index of the point to mark (the maximum), or −1
};

struct Plot {
    std::string title;
    std::string xLabel;
    std::string yLabel;
    std::vector<PlotSeries> series;
    i18n::Lang lang = i18n::Lang::en;  ///< of the plot's own words ("max … at t = …")
    double xMin = 0.0;
    double xMax = 1.0;
    /// > 0: animate the plot as a video of its points, in seconds from the first point to the
    /// last: point k of each series is frame k, shown from k·s to (k + 1)·s with
    /// s = animationSeconds/(points − 1), so one loop lasts animationSeconds·points/(points − 1)
    /// (an animation of duration animationSeconds with both ends as frames). A dashed vertical
    /// line marks the first series' x and a ringed dot sits on each series at its point; without
    /// SMIL they stay at point 0. 0: a still plot.
    double animationSeconds = 0.0;
};

/// The plot as a standalone SVG document (640 × 400). Text is XML-escaped.
/// Precondition: animationSeconds is 0 or in [0.001, 1e6] (SMIL times are written in plain
/// decimals, to the microsecond).
std::string plotSvg(const Plot& plot);

/// Writes plotSvg(plot) to `path` atomically; throws Error.
void writePlotSvg(const Plot& plot, const std::string& path);

}  // namespace illum
