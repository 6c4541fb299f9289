// SPDX-License-Identifier: Apache-2.0
#include "illum/output/text.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>

#include <fmt/format.h>

#define STB_TRUETYPE_IMPLEMENTATION
#include <stb_truetype.h>

#include "illum/util/error.h"
#include "illum/util/file_text.h"

namespace illum {

namespace {

constexpr const char* kDebianFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

}  // namespace

Rgb8Canvas::Rgb8Canvas(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b)
    : width(w), height(h), rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3) {
    for (std::size_t i = 0; i < rgb.size(); i += 3) {
        rgb[i] = r;
        rgb[i + 1] = g;
        rgb[i + 2] = b;
    }
}

void Rgb8Canvas::blend(int x, int y, const std::uint8_t colour[3], float alpha) {
    if (x < 0 || y < 0 || x >= width || y >= height || !(alpha > 0.0f)) return;
    const float a = std::min(alpha, 1.0f);
    std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                            static_cast<std::size_t>(x)) *
                           3];
    for (int c = 0; c < 3; ++c)
        p[c] = static_cast<std::uint8_t>(
            std::lround(static_cast<float>(p[c]) * (1.0f - a) + static_cast<float>(colour[c]) * a));
}

std::string figureFontPath() {
    const char* env = std::getenv("ILLUM_FONT");
    std::string path = env && *env ? std::string(env) : std::string(kDebianFont);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(SourceLocation{path, 0, 0},
                    env && *env ? std::string("the font file named by ILLUM_FONT does not exist")
                                : std::string("the figure font DejaVu Sans is missing: install "
                                              "Debian's fonts-dejavu-core (or set ILLUM_FONT to a "
                                              ".ttf file)"));
    return path;
}

std::vector<char32_t> decodeUtf8(std::string_view text) {
    std::vector<char32_t> out;
    for (std::size_t i = 0; i < text.size();) {
        const auto b = static_cast<unsigned char>(text[i]);
        int extra = 0;
        char32_t cp = 0;
        if (b < 0x80) {
            cp = b;
        } else if ((b & 0xE0) == 0xC0) {
            extra = 1;
            cp = b & 0x1F;
        } else if ((b & 0xF0) == 0xE0) {
            extra = 2;
            cp = b & 0x0F;
        } else if ((b & 0xF8) == 0xF0) {
            extra = 3;
            cp = b & 0x07;
        } else {
            out.push_back(U'\uFFFD');
            ++i;
            continue;
        }
        bool ok = true;
        for (int k = 1; ok && k <= extra; ++k) {
            if (i + static_cast<std::size_t>(k) >= text.size()) {
                ok = false;
                break;
            }
            const auto c = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
            if ((c & 0xC0) != 0x80) {
                ok = false;
                break;
            }
            cp = (cp << 6) | (c & 0x3F);
        }
        if (!ok) {
            out.push_back(U'\uFFFD');
            ++i;
            continue;
        }
        out.push_back(cp);
        i += static_cast<std::size_t>(extra) + 1;
    }
    return out;
}

struct Font::Impl {
    std::string data;
    stbtt_fontinfo info{};
    int ascent = 0, descent = 0, lineGap = 0;  // font units

    double scale(double pixelSize) const {
        return static_cast<double>(stbtt_ScaleForPixelHeight(&info, static_cast<float>(pixelSize)));
    }
};

Font::Font(const std::string& path) : impl_(std::make_unique<Impl>()) {
    impl_->data = readFileText(path, "the font file");
    const auto* bytes = reinterpret_cast<const unsigned char*>(impl_->data.data());
    const int offset = stbtt_GetFontOffsetForIndex(bytes, 0);
    if (offset < 0 || !stbtt_InitFont(&impl_->info, bytes, offset))
        throw Error(SourceLocation{path, 0, 0}, "not a TrueType font");
    stbtt_GetFontVMetrics(&impl_->info, &impl_->ascent, &impl_->descent, &impl_->lineGap);
}

Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

const Font& Font::figureFont() {
    // Loaded on first use; a missing font throws on every call (nothing cached).
    static std::mutex mutex;
    static std::unique_ptr<Font> font;
    const std::lock_guard<std::mutex> lock(mutex);
    if (!font) font = std::make_unique<Font>(figureFontPath());
    return *font;
}

double Font::width(std::string_view text, double pixelSize) const {
    const double s = impl_->scale(pixelSize);
    const std::vector<char32_t> cps = decodeUtf8(text);
    double w = 0.0;
    for (std::size_t i = 0; i < cps.size(); ++i) {
        int advance = 0, bearing = 0;
        const int cp = static_cast<int>(cps[i]);
        stbtt_GetCodepointHMetrics(&impl_->info, cp, &advance, &bearing);
        w += static_cast<double>(advance) * s;
        if (i + 1 < cps.size())
            w += static_cast<double>(stbtt_GetCodepointKernAdvance(&impl_->info, cp,
                                                                   static_cast<int>(cps[i + 1]))) *
                 s;
    }
    return w;
}

double Font::ascent(double pixelSize) const {
    return static_cast<double>(impl_->ascent) * impl_->scale(pixelSize);
}

double Font::descent(double pixelSize) const {
    return -static_cast<double>(impl_->descent) * impl_->scale(pixelSize);
}

void Font::draw(Rgb8Canvas& canvas, std::string_view text, double x, double baseline,
                double pixelSize, const std::uint8_t colour[3]) const {
    const double scale = impl_->scale(pixelSize);
    const auto s = static_cast<float>(scale);
    const std::vector<char32_t> cps = decodeUtf8(text);
    double pen = x;
    std::vector<unsigned char> glyph;
    const int by = static_cast<int>(std::floor(baseline));
    const auto shiftY = static_cast<float>(baseline - by);
    for (std::size_t i = 0; i < cps.size(); ++i) {
        const int cp = static_cast<int>(cps[i]);
        int advance = 0, bearing = 0;
        stbtt_GetCodepointHMetrics(&impl_->info, cp, &advance, &bearing);
        const int bx = static_cast<int>(std::floor(pen));
        const auto shiftX = static_cast<float>(pen - bx);
        int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
        stbtt_GetCodepointBitmapBoxSubpixel(&impl_->info, cp, s, s, shiftX, shiftY, &x0, &y0, &x1,
                                            &y1);
        const int w = x1 - x0, h = y1 - y0;
        if (w > 0 && h > 0) {
            glyph.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
            stbtt_MakeCodepointBitmapSubpixel(&impl_->info, glyph.data(), w, h, w, s, s, shiftX,
                                              shiftY, cp);
            for (int gy = 0; gy < h; ++gy)
                for (int gx = 0; gx < w; ++gx) {
                    const unsigned char a =
                        glyph[static_cast<std::size_t>(gy) * static_cast<std::size_t>(w) +
                              static_cast<std::size_t>(gx)];
                    if (a)
                        canvas.blend(bx + x0 + gx, by + y0 + gy, colour,
                                     static_cast<float>(a) / 255.0f);
                }
        }
        pen += static_cast<double>(advance) * scale;
        if (i + 1 < cps.size())
            pen += static_cast<double>(stbtt_GetCodepointKernAdvance(
                       &impl_->info, cp, static_cast<int>(cps[i + 1]))) *
                   scale;
    }
}

}  // namespace illum
