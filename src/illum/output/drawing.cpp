// SPDX-License-Identifier: Apache-2.0
#include "illum/output/drawing.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "illum/output/image_io.h"
#include "illum/util/atomic_file.h"
#include "illum/util/error.h"

namespace illum {

namespace {

using Point = std::pair<double, double>;

std::string hexOf(Colour8 c) { return fmt::format("#{:02x}{:02x}{:02x}", c.r, c.g, c.b); }

// The arrowhead of a line ending at `tip` coming from `from`: a triangle, its length and
// half-width scaled with the line's thickness.
std::vector<Point> arrowHead(Point from, Point tip, double thickness) {
    const double dx = tip.first - from.first, dy = tip.second - from.second;
    const double len = std::hypot(dx, dy);
    if (len <= 0.0) return {};
    const double ux = dx / len, uy = dy / len;
    const double length = 4.0 * thickness + 6.0, half = 1.8 * thickness + 3.0;
    const Point base{tip.first - ux * length, tip.second - uy * length};
    return {tip,
            {base.first - uy * half, base.second + ux * half},
            {base.first + uy * half, base.second - ux * half}};
}

// The line's points with the last one pulled back under its arrowhead, so that a thick line
// does not show past the tip.
std::vector<Point> shaftOf(const DrawLine& line) {
    std::vector<Point> points = line.points;
    if (!line.arrow || points.size() < 2) return points;
    const Point tip = points.back(), from = points[points.size() - 2];
    const double dx = tip.first - from.first, dy = tip.second - from.second;
    const double len = std::hypot(dx, dy);
    const double back = std::min(len, 2.0 * line.thickness + 3.0);
    if (len > 0.0) points.back() = {tip.first - dx / len * back, tip.second - dy / len * back};
    return points;
}

// Dashes of a polyline: pieces `on` long every `on + off`.
std::vector<std::vector<Point>> dashesOf(const std::vector<Point>& points, double on, double off) {
    std::vector<std::vector<Point>> dashes;
    double phase = 0.0;  // distance into the current on+off period
    std::vector<Point> current;
    for (std::size_t i = 1; i < points.size(); ++i) {
        const Point a = points[i - 1], b = points[i];
        const double len = std::hypot(b.first - a.first, b.second - a.second);
        double s = 0.0;
        while (s < len) {
            const bool drawing = phase < on;
            const double step = std::min(len - s, (drawing ? on : on + off) - phase);
            const double t0 = s / len, t1 = (s + step) / len;
            const Point p0{a.first + (b.first - a.first) * t0,
                           a.second + (b.second - a.second) * t0};
            const Point p1{a.first + (b.first - a.first) * t1,
                           a.second + (b.second - a.second) * t1};
            if (drawing) {
                if (current.empty()) current.push_back(p0);
                current.push_back(p1);
            }
            s += step;
            phase += step;
            if (drawing && phase >= on && !current.empty()) {
                dashes.push_back(std::move(current));
                current.clear();
            }
            if (phase >= on + off) phase = 0.0;
        }
    }
    if (current.size() > 1) dashes.push_back(std::move(current));
    return dashes;
}

double segmentDistance(double px, double py, Point a, Point b) {
    const double dx = b.first - a.first, dy = b.second - a.second;
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0.0 ? ((px - a.first) * dx + (py - a.second) * dy) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(px - (a.first + t * dx), py - (a.second + t * dy));
}

// A polyline of `thickness`, antialiased by the distance of each pixel's centre to it (each
// pixel blended once, at its nearest segment, so that joints are not doubled).
void strokePolyline(Rgb8Canvas& canvas, const std::vector<Point>& points, double thickness,
                    Colour8 colour) {
    if (points.empty()) return;
    const std::uint8_t rgb[3] = {colour.r, colour.g, colour.b};
    const double r = thickness / 2.0;
    double x0 = points[0].first, x1 = x0, y0 = points[0].second, y1 = y0;
    for (const Point& p : points) {
        x0 = std::min(x0, p.first);
        x1 = std::max(x1, p.first);
        y0 = std::min(y0, p.second);
        y1 = std::max(y1, p.second);
    }
    const int ix0 = std::max(0, static_cast<int>(std::floor(x0 - r - 1)));
    const int ix1 = std::min(canvas.width - 1, static_cast<int>(std::ceil(x1 + r + 1)));
    const int iy0 = std::max(0, static_cast<int>(std::floor(y0 - r - 1)));
    const int iy1 = std::min(canvas.height - 1, static_cast<int>(std::ceil(y1 + r + 1)));
    for (int y = iy0; y <= iy1; ++y)
        for (int x = ix0; x <= ix1; ++x) {
            const double px = x + 0.5, py = y + 0.5;
            double d = std::hypot(px - points[0].first, py - points[0].second);
            for (std::size_t i = 1; i < points.size(); ++i)
                d = std::min(d, segmentDistance(px, py, points[i - 1], points[i]));
            const double alpha = std::clamp(r + 0.5 - d, 0.0, 1.0);
            if (alpha > 0.0) canvas.blend(x, y, rgb, static_cast<float>(alpha));
        }
}

// A filled triangle, antialiased with 4 × 4 samples per pixel.
void fillTriangle(Rgb8Canvas& canvas, const std::vector<Point>& t, Colour8 colour) {
    if (t.size() != 3) return;
    const std::uint8_t rgb[3] = {colour.r, colour.g, colour.b};
    const auto edge = [](Point a, Point b, double x, double y) {
        return (b.first - a.first) * (y - a.second) - (b.second - a.second) * (x - a.first);
    };
    const double area = edge(t[0], t[1], t[2].first, t[2].second);
    if (area == 0.0) return;
    const int ix0 =
        std::max(0, static_cast<int>(std::floor(std::min({t[0].first, t[1].first, t[2].first}))));
    const int ix1 =
        std::min(canvas.width - 1,
                 static_cast<int>(std::ceil(std::max({t[0].first, t[1].first, t[2].first}))));
    const int iy0 = std::max(
        0, static_cast<int>(std::floor(std::min({t[0].second, t[1].second, t[2].second}))));
    const int iy1 =
        std::min(canvas.height - 1,
                 static_cast<int>(std::ceil(std::max({t[0].second, t[1].second, t[2].second}))));
    for (int y = iy0; y <= iy1; ++y)
        for (int x = ix0; x <= ix1; ++x) {
            int inside = 0;
            for (int sy = 0; sy < 4; ++sy)
                for (int sx = 0; sx < 4; ++sx) {
                    const double px = x + (sx + 0.5) / 4.0, py = y + (sy + 0.5) / 4.0;
                    const double e0 = edge(t[0], t[1], px, py) * area;
                    const double e1 = edge(t[1], t[2], px, py) * area;
                    const double e2 = edge(t[2], t[0], px, py) * area;
                    if (e0 >= 0 && e1 >= 0 && e2 >= 0) ++inside;
                }
            if (inside) canvas.blend(x, y, rgb, static_cast<float>(inside) / 16.0f);
        }
}

void drawCircle(Rgb8Canvas& canvas, const DrawCircle& c) {
    const double outer = c.radius + c.strokeWidth / 2.0;
    const int ix0 = std::max(0, static_cast<int>(std::floor(c.cx - outer - 1)));
    const int ix1 = std::min(canvas.width - 1, static_cast<int>(std::ceil(c.cx + outer + 1)));
    const int iy0 = std::max(0, static_cast<int>(std::floor(c.cy - outer - 1)));
    const int iy1 = std::min(canvas.height - 1, static_cast<int>(std::ceil(c.cy + outer + 1)));
    const std::uint8_t fill[3] = {c.fill.r, c.fill.g, c.fill.b};
    const std::uint8_t stroke[3] = {c.stroke.r, c.stroke.g, c.stroke.b};
    for (int y = iy0; y <= iy1; ++y)
        for (int x = ix0; x <= ix1; ++x) {
            const double d = std::hypot(x + 0.5 - c.cx, y + 0.5 - c.cy);
            if (c.filled)
                canvas.blend(x, y, fill,
                             static_cast<float>(std::clamp(c.radius + 0.5 - d, 0.0, 1.0)));
            if (c.strokeWidth > 0.0)
                canvas.blend(x, y, stroke,
                             static_cast<float>(std::clamp(
                                 c.strokeWidth / 2.0 + 0.5 - std::abs(d - c.radius), 0.0, 1.0)));
        }
}

double anchoredX(const DrawText& t, const Font& font) {
    switch (t.anchor) {
        case TextAnchor::middle:
            return t.x - font.width(t.text, t.size) / 2.0;
        case TextAnchor::end:
            return t.x - font.width(t.text, t.size);
        case TextAnchor::start:
            break;
    }
    return t.x;
}

std::string pointsText(const std::vector<Point>& points) {
    std::string out;
    for (const Point& p : points)
        out += fmt::format("{}{:.2f},{:.2f}", out.empty() ? "" : " ", p.first, p.second);
    return out;
}

const char* anchorName(TextAnchor a) {
    switch (a) {
        case TextAnchor::middle:
            return "middle";
        case TextAnchor::end:
            return "end";
        case TextAnchor::start:
            break;
    }
    return "start";
}

bool endsWith(const std::string& s, const char* suffix) {
    const std::size_t n = std::strlen(suffix);
    if (s.size() < n) return false;
    std::string tail = s.substr(s.size() - n);
    std::transform(tail.begin(), tail.end(), tail.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return tail == suffix;
}

}  // namespace

std::string base64(const std::string& bytes) {
    static constexpr char kDigits[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        std::uint32_t v = 0;
        for (std::size_t k = 0; k < 3; ++k)
            v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
        out += kDigits[(v >> 18) & 63];
        out += kDigits[(v >> 12) & 63];
        out += n > 1 ? kDigits[(v >> 6) & 63] : '=';
        out += n > 2 ? kDigits[v & 63] : '=';
    }
    return out;
}

std::string drawingSvg(const Drawing& d) {
    std::string svg = fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
        "viewBox=\"0 0 {0} {1}\">\n<rect width=\"{0}\" height=\"{1}\" fill=\"{2}\"/>\n",
        d.width, d.height, hexOf(d.background));
    for (const DrawItem& item : d.items) {
        if (const auto* line = std::get_if<DrawLine>(&item)) {
            svg += fmt::format(
                "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{:.2f}\" "
                "stroke-linecap=\"round\" stroke-linejoin=\"round\"{}/>\n",
                pointsText(shaftOf(*line)), hexOf(line->colour), line->thickness,
                line->dashed ? fmt::format(" stroke-dasharray=\"{:.2f} {:.2f}\"",
                                           3.0 * line->thickness + 3.0, 2.0 * line->thickness + 3.0)
                             : "");
            if (line->arrow && line->points.size() >= 2)
                svg += fmt::format("<polygon points=\"{}\" fill=\"{}\"/>\n",
                                   pointsText(arrowHead(line->points[line->points.size() - 2],
                                                        line->points.back(), line->thickness)),
                                   hexOf(line->colour));
        } else if (const auto* c = std::get_if<DrawCircle>(&item)) {
            svg += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"{}\"{}/>\n",
                               c->cx, c->cy, c->radius, c->filled ? hexOf(c->fill) : "none",
                               c->strokeWidth > 0.0
                                   ? fmt::format(" stroke=\"{}\" stroke-width=\"{:.2f}\"",
                                                 hexOf(c->stroke), c->strokeWidth)
                                   : "");
        } else if (const auto* t = std::get_if<DrawText>(&item)) {
            svg += fmt::format(
                "<text x=\"{:.2f}\" y=\"{:.2f}\" font-family=\"{}, sans-serif\" "
                "font-size=\"{:.2f}\" text-anchor=\"{}\" fill=\"{}\">{}</text>\n",
                t->x, t->baseline, kFigureFontFamily, t->size, anchorName(t->anchor),
                hexOf(t->colour), xmlEscape(t->text));
        } else if (const auto* p = std::get_if<DrawPicture>(&item)) {
            svg += fmt::format(
                "<image x=\"{:.2f}\" y=\"{:.2f}\" width=\"{}\" height=\"{}\" "
                "href=\"data:image/png;base64,{}\"/>\n",
                p->x, p->y, p->width, p->height,
                base64(png8Bytes(p->rgb, p->width, p->height, p->srgb)));
        }
    }
    svg += "</svg>\n";
    return svg;
}

Rgb8Canvas rasterize(const Drawing& d) {
    Rgb8Canvas canvas(d.width, d.height, d.background.r, d.background.g, d.background.b);
    for (const DrawItem& item : d.items) {
        if (const auto* line = std::get_if<DrawLine>(&item)) {
            const std::vector<Point> shaft = shaftOf(*line);
            if (line->dashed) {
                for (const auto& dash :
                     dashesOf(shaft, 3.0 * line->thickness + 3.0, 2.0 * line->thickness + 3.0))
                    strokePolyline(canvas, dash, line->thickness, line->colour);
            } else {
                strokePolyline(canvas, shaft, line->thickness, line->colour);
            }
            if (line->arrow && line->points.size() >= 2)
                fillTriangle(canvas,
                             arrowHead(line->points[line->points.size() - 2], line->points.back(),
                                       line->thickness),
                             line->colour);
        } else if (const auto* c = std::get_if<DrawCircle>(&item)) {
            drawCircle(canvas, *c);
        } else if (const auto* t = std::get_if<DrawText>(&item)) {
            const Font& font = Font::figureFont();
            const std::uint8_t rgb[3] = {t->colour.r, t->colour.g, t->colour.b};
            font.draw(canvas, t->text, anchoredX(*t, font), t->baseline, t->size, rgb);
        } else if (const auto* p = std::get_if<DrawPicture>(&item)) {
            const int x0 = static_cast<int>(std::lround(p->x));
            const int y0 = static_cast<int>(std::lround(p->y));
            for (int y = 0; y < p->height; ++y) {
                const int cy = y0 + y;
                if (cy < 0 || cy >= canvas.height) continue;
                for (int x = 0; x < p->width; ++x) {
                    const int cx = x0 + x;
                    if (cx < 0 || cx >= canvas.width) continue;
                    const std::size_t from =
                        (static_cast<std::size_t>(y) * static_cast<std::size_t>(p->width) +
                         static_cast<std::size_t>(x)) *
                        3;
                    const std::size_t to =
                        (static_cast<std::size_t>(cy) * static_cast<std::size_t>(canvas.width) +
                         static_cast<std::size_t>(cx)) *
                        3;
                    std::memcpy(&canvas.rgb[to], &p->rgb[from], 3);
                }
            }
        }
    }
    return canvas;
}

bool isDrawingPath(const std::string& path) {
    return endsWith(path, ".png") || endsWith(path, ".svg");
}

void writeDrawing(const Drawing& drawing, const std::string& path) {
    if (endsWith(path, ".svg")) {
        writeFileAtomically(path, drawingSvg(drawing));
    } else if (endsWith(path, ".png")) {
        const Rgb8Canvas canvas = rasterize(drawing);
        // Tagged sRGB unless a picture on it holds linear codes (as `illum render` writes
        // them with encoding: linear), so that those panels read as the single image does.
        bool srgb = true;
        for (const DrawItem& item : drawing.items)
            if (const auto* p = std::get_if<DrawPicture>(&item)) srgb = srgb && p->srgb;
        writePng8(canvas.rgb, canvas.width, canvas.height, path, srgb);
    } else {
        throw Error(SourceLocation{path, 0, 0}, "a figure is written as .png or .svg");
    }
}

std::string xmlEscape(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

}  // namespace illum
