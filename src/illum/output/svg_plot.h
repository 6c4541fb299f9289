// SPDX-License-Identifier: Apache-2.0
#pragma once

// A small SVG line plot, written by the project: series of (x, y) points with marked maxima,
// labelled axes. Used by `illum eval --plot` for the lecture's exercise.

#include <string>
#include <vector>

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
    double xMin = 0.0;
    double xMax = 1.0;
};

/// The plot as a standalone SVG document (640 × 400). Text is XML-escaped.
std::string plotSvg(const Plot& plot);

/// Writes plotSvg(plot) to `path` atomically; throws Error.
void writePlotSvg(const Plot& plot, const std::string& path);

}  // namespace illum
