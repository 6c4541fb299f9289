// SPDX-License-Identifier: Apache-2.0
#pragma once

// A figure described once and written two ways: as SVG (vector lines and text, pictures
// embedded as PNG data URIs) and as an 8-bit picture (antialiased lines, the text drawn with
// the figure font of text.h) for PNG. `illum grid` lays out its labelled panels in one and
// `illum eval --figure` draws the lecture's exercise in one.

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "illum/output/text.h"

namespace illum {

struct Colour8 {
    std::uint8_t r = 0, g = 0, b = 0;
};

enum class TextAnchor { start, middle, end };

struct DrawLine {
    std::vector<std::pair<double, double>> points;  ///< a polyline, in pixels (y down)
    Colour8 colour;
    double thickness = 1.0;
    bool dashed = false;
    bool arrow = false;  ///< an arrowhead at the last point
};

struct DrawCircle {
    double cx = 0, cy = 0, radius = 1;
    Colour8 fill;
    bool filled = true;
    Colour8 stroke;
    double strokeWidth = 0.0;  ///< 0: no outline
};

struct DrawText {
    double x = 0, baseline = 0;
    std::string text;  ///< UTF-8
    double size = 12;  ///< pixels, as Font::width measures
    TextAnchor anchor = TextAnchor::start;
    Colour8 colour;
};

struct DrawPicture {
    double x = 0, y = 0;  ///< top-left corner; drawn at its own size, pixel for pixel
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  ///< 8-bit RGB rows, top first
    bool srgb = true;               ///< its codes are sRGB-encoded (the PNG's sRGB chunk)
};

using DrawItem = std::variant<DrawLine, DrawCircle, DrawText, DrawPicture>;

/// The items in painting order on a filled background.
struct Drawing {
    int width = 0, height = 0;
    Colour8 background{255, 255, 255};
    std::vector<DrawItem> items;
};

/// The drawing as a standalone SVG document; text is XML-escaped.
std::string drawingSvg(const Drawing& drawing);

/// The drawing as 8-bit pixels; pictures are copied exactly, pixel for pixel. Throws Error
/// when it has text and the figure font is missing.
Rgb8Canvas rasterize(const Drawing& drawing);

/// Writes the drawing to `path`, SVG or PNG by its extension (another is an Error naming
/// `path`), atomically (nothing under `path` on failure).
void writeDrawing(const Drawing& drawing, const std::string& path);

/// True when `path` ends in .png or .svg (the formats writeDrawing writes).
bool isDrawingPath(const std::string& path);

/// Standard base64 (RFC 4648, with padding) of `bytes`.
std::string base64(const std::string& bytes);

/// `text` with &, <, > and " escaped for XML (SVG text and attributes).
std::string xmlEscape(const std::string& text);

}  // namespace illum
