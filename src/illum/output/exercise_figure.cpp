// SPDX-License-Identifier: Apache-2.0
#include "illum/output/exercise_figure.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "illum/output/figure_words.h"

namespace illum {

namespace {

constexpr int kFigureW = 1280, kFigureH = 560;
constexpr double kPanelW = 620;  // each panel's width; the plot starts at kPanelW + gaps
constexpr Colour8 kInkColour{26, 26, 26}, kGrey{150, 150, 150}, kSurfaceColour{110, 110, 110};
constexpr Colour8 kLightColour{230, 150, 0}, kViewerColour{90, 40, 160};
// The plot's series colours, as svg_plot's (A red, P blue, B green).
constexpr Colour8 kSeries[] = {{214, 39, 40},   {31, 119, 180}, {44, 160, 44},
                               {148, 103, 189}, {255, 127, 14}, {140, 86, 75}};

Colour8 seriesColour(std::size_t i) { return kSeries[i % std::size(kSeries)]; }

std::string short6(double v) { return fmt::format("{:.4g}", v); }

// A "nice" tick step (1, 2 or 5 times a power of ten) for about five ticks over `range`.
double niceStep(double range) {
    const double raw = range / 5.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (raw <= m * magnitude) return m * magnitude;
    return 10.0 * magnitude;
}

// The side view's 2-D frame: `right` along the surface, `up` its normal.
struct SideView {
    Vec3 origin{0.0}, right{1.0, 0.0, 0.0}, up{0.0, 1.0, 0.0};
    double scale = 1.0, cx = 0.0, cy = 0.0;  // pixels per unit; where the origin lands

    std::pair<double, double> operator()(const Vec3& p) const {
        const Vec3 d = p - origin;
        return {cx + scale * glm::dot(d, right), cy - scale * glm::dot(d, up)};
    }
};

DrawText label(double x, double baseline, std::string text, double size, TextAnchor anchor,
               Colour8 colour = kInkColour) {
    return DrawText{x, baseline, std::move(text), size, anchor, colour};
}

// Where the exercise's points, light and viewer are, at t and at the ends of their paths,
// and the side view that fits them into the left panel.
struct ExerciseGeometry {
    Vec3 light0, light1, viewer0, viewer1, lightNow, viewerNow;
    SideView view;
    double x0 = 0.0, x1 = 0.0, spanX = 0.0, spanY = 0.0;  // the drawn extent along `right`, up
};

ExerciseGeometry exerciseGeometry(const Probe& probe, double t) {
    ExerciseGeometry g;
    const Sweep& sweep = *probe.sweep;
    const Vec3 normal = glm::normalize(probe.points.front().surface.normal);
    const Vec3 light0 = g.light0 = sweep.light ? sweep.light->from : probe.lights.front().position;
    const Vec3 light1 = g.light1 = sweep.light ? sweep.light->to : light0;
    const Vec3 viewer0 = g.viewer0 = sweep.viewer ? sweep.viewer->from : probe.viewer.position;
    const Vec3 viewer1 = g.viewer1 = sweep.viewer ? sweep.viewer->to : viewer0;
    g.lightNow = light0 + t * (light1 - light0);
    g.viewerNow = viewer0 + t * (viewer1 - viewer0);

    // The side view: right along the light's travel (else the viewer's, else any direction
    // across the normal), projected onto the surface.
    SideView& view = g.view;
    view.up = normal;
    Vec3 along = light1 - light0;
    if (glm::length(along) == 0.0) along = viewer1 - viewer0;
    along -= glm::dot(along, normal) * normal;
    if (glm::length(along) < 1e-12)
        along = std::abs(normal.x) < 0.9 ? glm::cross(normal, Vec3(0, 0, 1))
                                         : glm::cross(normal, Vec3(0, 1, 0));
    view.right = glm::normalize(along);
    view.origin = probe.points.front().surface.position;
    // Fit everything drawn into the left panel.
    std::vector<Vec3> drawn = {light0, light1, viewer0, viewer1};
    for (const ProbePoint& p : probe.points) drawn.push_back(p.surface.position);
    double x0 = 1e300, x1 = -1e300, y0 = 0.0, y1 = -1e300;
    for (const Vec3& p : drawn) {
        const Vec3 q = p - view.origin;
        x0 = std::min(x0, glm::dot(q, view.right));
        x1 = std::max(x1, glm::dot(q, view.right));
        y0 = std::min(y0, glm::dot(q, view.up));
        y1 = std::max(y1, glm::dot(q, view.up));
    }
    const double spanX = std::max(x1 - x0, 1e-9), spanY = std::max(y1 - y0, 1e-9);
    g.x0 = x0;
    g.x1 = x1;
    g.spanX = spanX;
    g.spanY = spanY;
    const double areaW = kPanelW - 140, areaH = kFigureH - 230;
    view.scale = std::min(areaW / spanX, areaH / spanY);
    view.cx = 40 + 70 + (areaW - view.scale * spanX) / 2 - view.scale * x0;
    view.cy = 110 + areaH - (areaH - view.scale * spanY) / 2 + view.scale * y0;

    return g;
}

// The left panel: the titles, the surface and its material, the paths of the light and the
// viewer, the points with N and L at t, and the light and the viewer at t.
void drawSideView(Drawing& d, const Probe& probe, const ExerciseGeometry& g, double t) {
    const Sweep& sweep = *probe.sweep;
    const SideView& view = g.view;
    const Vec3 &light0 = g.light0, &light1 = g.light1, &viewer0 = g.viewer0, &viewer1 = g.viewer1;
    const Vec3 &lightNow = g.lightNow, &viewerNow = g.viewerNow;
    const double x0 = g.x0, x1 = g.x1, spanX = g.spanX, spanY = g.spanY;
    const double text = 22, small = 19;
    d.items.emplace_back(
        label(kFigureW / 2.0, 38, figureWord("exercise.title"), 24, TextAnchor::middle));
    d.items.emplace_back(label(40 + kPanelW / 2, 76,
                               fmt::format(fmt::runtime(figureWord("exercise.time")), short6(t)),
                               text, TextAnchor::middle));

    // The surface, a little beyond the drawn points, and its material.
    const auto [sx0, sy0] = view(view.origin + (x0 - 0.08 * spanX) * view.right);
    const auto [sx1, sy1] = view(view.origin + (x1 + 0.08 * spanX) * view.right);
    d.items.emplace_back(DrawLine{{{sx0, sy0}, {sx1, sy1}}, kSurfaceColour, 5.0, false, false});
    const Material& m = probe.material;
    d.items.emplace_back(label((sx0 + sx1) / 2, sy0 + 72,
                               fmt::format("{} ({}, {}, {}, {})", figureWord("exercise.surface"),
                                           axisLabel("materials.m.ka", short6(m.ambient.r)),
                                           axisLabel("materials.m.kd", short6(m.diffuse.r)),
                                           axisLabel("materials.m.ks", short6(m.specular.r)),
                                           axisLabel("materials.m.n", short6(m.shininess.r))),
                               small, TextAnchor::middle, kSurfaceColour));

    // The paths: the light's, and the viewer's beside it where the two lie on one line.
    // Plain variables, not structured bindings: the lambdas below capture them.
    const double l0x = view(light0).first, l0y = view(light0).second;
    const double l1x = view(light1).first, l1y = view(light1).second;
    auto [v0x, v0y] = view(viewer0);
    auto [v1x, v1y] = view(viewer1);
    const auto nearLine = [&](double px, double py) {
        const double dx = l1x - l0x, dy = l1y - l0y, len = std::hypot(dx, dy);
        return len > 0 && std::abs((px - l0x) * dy - (py - l0y) * dx) / len < 6.0;
    };
    const double viewerShift = nearLine(v0x, v0y) && nearLine(v1x, v1y) ? -34.0 : 0.0;
    v0y += viewerShift;
    v1y += viewerShift;
    if (sweep.light) {
        d.items.emplace_back(DrawLine{{{l0x, l0y}, {l1x, l1y}}, kLightColour, 2.5, true, true});
    }
    if (sweep.viewer) {
        d.items.emplace_back(DrawLine{{{v0x, v0y}, {v1x, v1y}}, kViewerColour, 2.5, true, true});
    }
    const auto endLabel = [&](double x, double y, const char* id, Colour8 c, double dy) {
        d.items.emplace_back(DrawCircle{x, y, 5, c, true, {}, 0.0});
        d.items.emplace_back(label(x, y + dy, figureWord(id), text, TextAnchor::middle, c));
    };
    endLabel(l0x, l0y, "exercise.pl0", kLightColour, 34);
    endLabel(l1x, l1y, "exercise.pl1", kLightColour, 34);
    endLabel(v0x, v0y, "exercise.pv0", kViewerColour, -14);
    endLabel(v1x, v1y, "exercise.pv1", kViewerColour, -14);

    // The points, their normals, and L at the current t (unit vectors drawn 1.6 units long
    // at most, so that they read as directions).
    const double arrow = std::min(90.0, 0.45 * view.scale * spanY);
    for (std::size_t i = 0; i < probe.points.size(); ++i) {
        const ProbePoint& p = probe.points[i];
        const auto [px, py] = view(p.surface.position);
        const Vec3 n = glm::normalize(p.surface.normal);
        const Vec3 toLight = glm::normalize(lightNow - p.surface.position);
        const double nx = glm::dot(n, view.right), ny = glm::dot(n, view.up);
        const double lx = glm::dot(toLight, view.right), ly = glm::dot(toLight, view.up);
        // L under N (they coincide where the light is straight above); L's name on its left
        // unless it leans right, N's on the right.
        d.items.emplace_back(DrawLine{
            {{px, py}, {px + arrow * lx, py - arrow * ly}}, kLightColour, 2.5, false, true});
        d.items.emplace_back(
            DrawLine{{{px, py}, {px + arrow * nx, py - arrow * ny}}, kInkColour, 2.5, false, true});
        d.items.emplace_back(label(px + arrow * nx + 8, py - arrow * ny + 6,
                                   figureWord("exercise.normal"), small, TextAnchor::start));
        const bool lRight = lx > 0.05;
        d.items.emplace_back(label(px + arrow * lx + (lRight ? 8 : -8), py - arrow * ly + 6,
                                   figureWord("exercise.light"), small,
                                   lRight ? TextAnchor::start : TextAnchor::end, kLightColour));
        d.items.emplace_back(DrawCircle{px, py, 7, seriesColour(i), true, kInkColour, 1.5});
        d.items.emplace_back(label(px, py + 34, p.name, text, TextAnchor::middle, seriesColour(i)));
    }
    // The light and the viewer now.
    const auto [lnx, lny] = view(lightNow);
    auto [vnx, vny] = view(viewerNow);
    vny += viewerShift;
    // Their names beside them, the light's to the left and the viewer's to the right, each on
    // a white band so that it reads over the dashed paths.
    const Font& font = Font::figureFont();
    const auto backed = [&](double x, double baseline, const std::string& word, TextAnchor anchor,
                            Colour8 colour) {
        const double w = font.width(word, small);
        const double from = anchor == TextAnchor::end ? x - w : x;
        const double mid = baseline - 0.35 * small;
        // A band of round-capped thickness small + 2, its caps within the text's ends.
        const double r = (small + 2) / 2;
        d.items.emplace_back(DrawLine{{{from + r - 3, mid}, {from + w - r + 3, mid}},
                                      {255, 255, 255},
                                      small + 2,
                                      false,
                                      false});
        d.items.emplace_back(label(x, baseline, word, small, anchor, colour));
    };
    backed(lnx - 18, lny + 7, figureWord("exercise.light.path"), TextAnchor::end, kLightColour);
    backed(vnx + 16, vny + 7, figureWord("exercise.viewer.path"), TextAnchor::start, kViewerColour);

    d.items.emplace_back(DrawCircle{lnx, lny, 12, {255, 210, 40}, true, kLightColour, 2.5});
    d.items.emplace_back(DrawCircle{vnx, vny, 10, {255, 255, 255}, true, kViewerColour, 2.5});
    d.items.emplace_back(DrawCircle{vnx, vny, 4, kViewerColour, true, {}, 0.0});
}

// The right panel: I(t) at each point, its maximum, and its value at t.
void drawPlot(Drawing& d, const Probe& probe, const SweepResult& result, double t) {
    const double text = 22, small = 19;
    // The plot of I(t) at each point, in the right panel.
    const double left = kPanelW + 120, right = kFigureW - 90, top = 110, bottom = kFigureH - 90;
    double iMin = 1e300, iMax = -1e300;
    const auto grey = [](const Rgb& c) { return (c.r + c.g + c.b) / 3.0; };
    for (const SweepSample& s : result.samples)
        for (const PointResult& r : s.points) {
            iMin = std::min(iMin, grey(r.breakdown.total));
            iMax = std::max(iMax, grey(r.breakdown.total));
        }
    const double step = niceStep(std::max(iMax - iMin, 1e-6));
    iMin = std::floor(iMin / step) * step;
    iMax = std::ceil(iMax / step) * step;
    if (iMax <= iMin) iMax = iMin + step;
    const auto px = [&](double tt) { return left + (right - left) * tt; };
    const auto py = [&](double i) { return bottom - (bottom - top) * (i - iMin) / (iMax - iMin); };
    d.items.emplace_back(
        label((left + right) / 2, 76, figureWord("exercise.plot.title"), text, TextAnchor::middle));
    for (double v = iMin; v <= iMax + step / 2; v += step) {
        d.items.emplace_back(
            DrawLine{{{left, py(v)}, {right, py(v)}}, {225, 225, 225}, 1.0, false, false});
        d.items.emplace_back(label(left - 10, py(v) + 6, short6(v), small, TextAnchor::end));
    }
    for (int k = 0; k <= 4; ++k) {
        const double tt = k / 4.0;
        d.items.emplace_back(
            DrawLine{{{px(tt), bottom}, {px(tt), bottom + 6}}, kInkColour, 1.5, false, false});
        d.items.emplace_back(label(px(tt), bottom + 28, short6(tt), small, TextAnchor::middle));
    }
    d.items.emplace_back(
        DrawLine{{{left, top}, {left, bottom}, {right, bottom}}, kInkColour, 1.5, false, false});
    d.items.emplace_back(label((left + right) / 2, bottom + 60, figureWord("exercise.plot.x"), text,
                               TextAnchor::middle));
    d.items.emplace_back(
        label(left - 10, top - 16, figureWord("exercise.plot.y"), text, TextAnchor::end));
    // The current t.
    d.items.emplace_back(DrawLine{{{px(t), top}, {px(t), bottom}}, kGrey, 2.0, true, false});
    for (std::size_t i = 0; i < probe.points.size(); ++i) {
        DrawLine curve{{}, seriesColour(i), 3.0, false, false};
        for (const SweepSample& s : result.samples)
            curve.points.emplace_back(px(s.t), py(grey(s.points[i].breakdown.total)));
        const auto end = curve.points.back();
        d.items.emplace_back(std::move(curve));
        const SweepMaximum& maximum = result.maxima[i];
        d.items.emplace_back(DrawCircle{px(maximum.t), py(grey(maximum.intensity)), 6,
                                        seriesColour(i), true, kInkColour, 1.5});
        d.items.emplace_back(label(right + 12, end.second + 7, probe.points[i].name, text,
                                   TextAnchor::start, seriesColour(i)));
        // I at the current t, interpolated between the samples around it.
        const std::size_t n = result.samples.size();
        const double at = t * static_cast<double>(n - 1);
        const std::size_t k = std::min(n - 2, static_cast<std::size_t>(std::floor(at)));
        const double f = n > 1 ? at - static_cast<double>(k) : 0.0;
        const double now = n > 1 ? (1 - f) * grey(result.samples[k].points[i].breakdown.total) +
                                       f * grey(result.samples[k + 1].points[i].breakdown.total)
                                 : grey(result.samples[0].points[i].breakdown.total);
        d.items.emplace_back(
            DrawCircle{px(t), py(now), 8, {255, 255, 255}, false, seriesColour(i), 3.0});
    }
}

}  // namespace

Drawing exerciseFigure(const Probe& probe, const SweepResult& result, double t) {
    Drawing d;
    d.width = kFigureW;
    d.height = kFigureH;
    drawSideView(d, probe, exerciseGeometry(probe, t), t);
    drawPlot(d, probe, result, t);
    return d;
}
}  // namespace illum
