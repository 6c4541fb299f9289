// SPDX-License-Identifier: Apache-2.0
#pragma once

// Text drawn with a real font (DejaVu Sans through stb_truetype) into 8-bit RGB pictures, and
// measured the same way for vector (SVG) output, so that a figure laid out once looks the same
// in both: the labels of `illum grid` and the drawn exercise of `illum eval --figure`.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace illum {

/// 8-bit RGB pixels, rows top first (writePng8's layout).
struct Rgb8Canvas {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;  ///< width·height·3 bytes

    Rgb8Canvas() = default;
    /// A canvas filled with one colour.
    Rgb8Canvas(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b);
    /// Blends `colour` over pixel (x, y) with coverage `alpha` in [0, 1]; outside: nothing.
    void blend(int x, int y, const std::uint8_t colour[3], float alpha);
};

/// The font file figures use: $ILLUM_FONT where set, else Debian's DejaVu Sans
/// (/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf, package fonts-dejavu-core). Throws Error
/// naming the file and the package when it is missing.
std::string figureFontPath();

/// The family name SVG text asks for, the font of figureFontPath() ("DejaVu Sans").
inline constexpr const char* kFigureFontFamily = "DejaVu Sans";

/// A TrueType font loaded from a file, measuring and drawing UTF-8 text at a pixel size (the
/// height from the highest ascender to the lowest descender). Immutable once loaded.
class Font {
  public:
    /// Loads `path`; throws Error when it cannot be read or is not a TrueType font.
    explicit Font(const std::string& path);
    ~Font();
    Font(Font&&) noexcept;
    Font& operator=(Font&&) noexcept;
    Font(const Font&) = delete;
    Font& operator=(const Font&) = delete;

    /// The font of figureFontPath(), loaded once per process; throws Error as figureFontPath.
    static const Font& figureFont();

    /// The advance width of `text` at `pixelSize`, kerning included, in pixels.
    double width(std::string_view text, double pixelSize) const;
    /// The distance from the baseline up to the ascender (> 0) and down to the descender
    /// (> 0), in pixels at `pixelSize`.
    double ascent(double pixelSize) const;
    double descent(double pixelSize) const;

    /// Draws `text` with its baseline starting at (x, baseline), antialiased, in `colour`.
    void draw(Rgb8Canvas& canvas, std::string_view text, double x, double baseline,
              double pixelSize, const std::uint8_t colour[3]) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// The code points of UTF-8 `text`; a malformed byte becomes U+FFFD.
std::vector<char32_t> decodeUtf8(std::string_view text);

}  // namespace illum
