// SPDX-License-Identifier: Apache-2.0
#include "illum/output/svg_plot.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "illum/output/drawing.h"
#include "illum/util/atomic_file.h"

namespace illum {

namespace {

constexpr double kWidth = 640, kHeight = 400;
constexpr double kLeft = 70, kRight = 150, kTop = 40, kBottom = 60;
const char* kColours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

// A "nice" tick step for a range (1, 2 or 5 times a power of ten).
double tickStep(double range) {
    const double raw = range / 5.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (raw <= m * magnitude) return m * magnitude;
    return 10.0 * magnitude;
}

// `v` in plain decimal notation (SMIL's clock values and keyTimes have no exponents), at most
// `decimals` places, trailing zeros dropped.
std::string decimal(double v, int decimals) {
    std::string text = fmt::format("{:.{}f}", v, decimals);
    if (text.find('.') != std::string::npos) {
        text.erase(text.find_last_not_of('0') + 1);
        if (text.back() == '.') text.pop_back();
    }
    return text == "-0" ? "0" : text;
}

// An SMIL <animate> of `attribute` stepping through `values`, one per frame, each held for
// period/n seconds, repeating: calcMode discrete, as a video shows its frames. Browsers play it
// in an <img> too.
std::string steppedAnimate(const char* attribute, const std::vector<double>& values,
                           double period) {
    std::string keyTimes, list;
    const double n = static_cast<double>(values.size());
    for (std::size_t k = 0; k < values.size(); ++k) {
        // 7 places keep k/n increasing for n up to a million.
        keyTimes += fmt::format("{}{}", k ? ";" : "", decimal(static_cast<double>(k) / n, 7));
        list += fmt::format("{}{:.2f}", k ? ";" : "", values[k]);
    }
    return fmt::format(
        "<animate attributeName=\"{}\" dur=\"{}s\" repeatCount=\"indefinite\" "
        "calcMode=\"discrete\" keyTimes=\"{}\" values=\"{}\"/>",
        attribute, decimal(period, 6), keyTimes, list);
}

}  // namespace

std::string plotSvg(const Plot& plot) {
    double yMax = 0.0;
    for (const PlotSeries& s : plot.series)
        for (double v : s.y) yMax = std::max(yMax, v);
    yMax = yMax > 0.0 ? yMax * 1.1 : 1.0;
    const double plotW = kWidth - kLeft - kRight, plotH = kHeight - kTop - kBottom;
    const double xRange = plot.xMax > plot.xMin ? plot.xMax - plot.xMin : 1.0;
    const auto sx = [&](double x) { return kLeft + (x - plot.xMin) / xRange * plotW; };
    const auto sy = [&](double y) { return kTop + plotH - y / yMax * plotH; };

    std::string svg = fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} "
        "{}\" "
        "font-family=\"sans-serif\" font-size=\"13\">\n"
        "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
        "<text x=\"{}\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">{}</text>\n",
        kWidth, kHeight, kWidth, kHeight, kLeft + plotW / 2, xmlEscape(plot.title));
    // Axes and ticks.
    svg += fmt::format("<g stroke=\"black\" fill=\"none\"><path d=\"M{} {} V{} H{}\"/></g>\n",
                       kLeft, kTop, kTop + plotH, kLeft + plotW);
    const double xStep = tickStep(xRange);
    for (double x = plot.xMin; x <= plot.xMax + 1e-9; x += xStep)
        svg += fmt::format(
            "<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"black\"/>"
            "<text x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">{4:g}</text>\n",
            sx(x), kTop + plotH, kTop + plotH + 5, kTop + plotH + 20, x);
    const double yStep = tickStep(yMax);
    for (double y = 0.0; y <= yMax + 1e-9; y += yStep)
        svg += fmt::format(
            "<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>"
            "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5:g}</text>\n",
            kLeft, sy(y), kLeft + plotW, kLeft - 6, sy(y) + 4, y);
    svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
                       kLeft + plotW / 2, kHeight - 15, xmlEscape(plot.xLabel));
    svg += fmt::format(
        "<text x=\"18\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 18 "
        "{0})\">{1}</text>\n",
        kTop + plotH / 2, xmlEscape(plot.yLabel));
    // Series, maxima and legend.
    for (std::size_t i = 0; i < plot.series.size(); ++i) {
        const PlotSeries& s = plot.series[i];
        const char* colour = kColours[i % 6];
        std::string points;
        for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k)
            points += fmt::format("{}{:.2f},{:.2f}", k ? " " : "", sx(s.x[k]), sy(s.y[k]));
        svg += fmt::format(
            "<polyline class=\"series\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\" "
            "points=\"{}\"/>\n",
            colour, points);
        if (s.marked >= 0 && s.marked < static_cast<int>(s.y.size())) {
            const double mx = sx(s.x[s.marked]), my = sy(s.y[s.marked]);
            svg += fmt::format(
                "<circle class=\"maximum\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"5\" fill=\"{}\"/>"
                "<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\" fill=\"{}\">{}</text>\n",
                mx, my, colour, mx, my - 10 - 15.0 * static_cast<double>(i), colour,
                xmlEscape(i18n::tr(plot.lang, "max {0} at t = {1}",
                                   fmt::format("{:.4g}", s.y[s.marked]),
                                   fmt::format("{:.4g}", s.x[s.marked]))));
        }
        const double ly = kTop + 10 + 20.0 * static_cast<double>(i);
        svg += fmt::format(
            "<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"{3}\" "
            "stroke-width=\"2\"/><text x=\"{4}\" y=\"{5:.1f}\">{6}</text>\n",
            kLeft + plotW + 15, ly, kLeft + plotW + 35, colour, kLeft + plotW + 40, ly + 4,
            xmlEscape(s.label));
    }
    // The animation: the current x as a dashed line (the first series' points), a ringed dot on
    // each series; their static attributes are point 0, what a viewer without SMIL shows.
    if (plot.animationSeconds > 0.0 && !plot.series.empty() && plot.series[0].x.size() >= 2) {
        const PlotSeries& first = plot.series[0];
        const std::size_t n = first.x.size();
        const double period =
            plot.animationSeconds * static_cast<double>(n) / static_cast<double>(n - 1);
        std::vector<double> xs;
        for (double x : first.x) xs.push_back(sx(x));
        svg += fmt::format(
            "<line class=\"now\" x1=\"{0:.2f}\" y1=\"{1}\" x2=\"{0:.2f}\" y2=\"{2}\" "
            "stroke=\"#444\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\">{3}{4}</line>\n",
            xs[0], kTop, kTop + plotH, steppedAnimate("x1", xs, period),
            steppedAnimate("x2", xs, period));
        for (std::size_t i = 0; i < plot.series.size(); ++i) {
            const PlotSeries& s = plot.series[i];
            const std::size_t m = std::min(s.x.size(), s.y.size());
            if (m < 2) continue;
            std::vector<double> cx, cy;
            for (std::size_t k = 0; k < m; ++k) {
                cx.push_back(sx(s.x[k]));
                cy.push_back(sy(s.y[k]));
            }
            const double seriesPeriod =
                plot.animationSeconds * static_cast<double>(m) / static_cast<double>(m - 1);
            svg += fmt::format(
                "<circle class=\"now\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"5\" fill=\"white\" "
                "stroke=\"{}\" stroke-width=\"2.5\">{}{}</circle>\n",
                cx[0], cy[0], kColours[i % 6], steppedAnimate("cx", cx, seriesPeriod),
                steppedAnimate("cy", cy, seriesPeriod));
        }
    }
    svg += "</svg>\n";
    return svg;
}

void writePlotSvg(const Plot& plot, const std::string& path) {
    writeFileAtomically(path, plotSvg(plot));
}

}  // namespace illum
