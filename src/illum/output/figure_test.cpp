// SPDX-License-Identifier: Apache-2.0
// The figures' pieces: the words table and labels, the font, and a drawing written as SVG
// and as pixels.

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "illum/output/drawing.h"
#include "illum/output/figure_words.h"
#include "illum/output/text.h"
#include "illum/util/error.h"

namespace illum {
namespace {

TEST(FigureWords, LabelsInTheLecturesNotation) {
    EXPECT_EQ(axisLabel("materials.shiny.ks", "0.5"), "Ks = 0.5");
    EXPECT_EQ(axisLabel("materials.n27-ks050.n", "27"), "n = 27");
    EXPECT_EQ(axisLabel("materials.m.kd", "0.45"), "Kd = 0.45");
    EXPECT_EQ(axisLabel("ambient", "1"), "Ia = 1");
    EXPECT_EQ(axisLabel("lights.0.intensity", "2"), "Ip = 2");
    EXPECT_EQ(axisLabel("lights.1.attenuation", "quadratic"), "f_att = 1/d²");
    EXPECT_EQ(axisLabel("lights.0.attenuation", "none"), "f_att = 1");
    EXPECT_EQ(axisLabel("model.specular", "blinn"), "Blinn (N·H)ⁿ");
    // A value without a word is shown as written; a path without a symbol by its last key.
    EXPECT_EQ(axisLabel("materials.m.color", "[1, 0, 0]"), "Od = [1, 0, 0]");
    EXPECT_EQ(axisLabel("objects.0.radius", "2"), "radius = 2");
    EXPECT_EQ(symbolIdOf("lights.0.kq"), "symbol.lights.kq");
    EXPECT_EQ(axisLabel("lights.0", "{type: directional, direction: [0, -1, 0]}"),
              "directional light");
    EXPECT_EQ(axisLabel("lights.1", "{type: point, position: [0, 5, 0]}"), "point light");
}

TEST(FigureWords, EveryIdIsOnceInTheTable) {
    const auto& table = figureWordTable();
    for (std::size_t i = 0; i < table.size(); ++i)
        for (std::size_t j = i + 1; j < table.size(); ++j)
            EXPECT_NE(table[i].first, table[j].first);
    for (const char* id : {"grid.caption.columns", "grid.caption.rows", "exercise.surface",
                           "exercise.title", "exercise.plot.title"})
        EXPECT_NE(figureWord(id), id) << id;
}

// Every word of the table that is prose, not the lecture's notation, has its Portuguese;
// figureWord answers in the language set, and the symbols stay as they are.
TEST(FigureWords, ProseHasItsPortugueseAndSymbolsStay) {
    for (const auto& [id, english] : figureWordTable()) {
        const bool prose =
            id.rfind("value.lights.type.", 0) == 0 || id.rfind("value.model.viewer.", 0) == 0 ||
            id.rfind("value.model.shading.", 0) == 0 || id.rfind("grid.caption.", 0) == 0 ||
            id == "exercise.title" || id == "exercise.surface" || id == "exercise.light.path" ||
            id == "exercise.viewer.path" || id == "exercise.plot.title" ||
            id == "attenuation.plot.title" || id == "attenuation.plot.polynomial" ||
            id == "symbol.model.shadows";
        if (!prose) continue;
        EXPECT_NE(i18n::text(i18n::Lang::pt, english), english) << id << ": " << english;
    }
    setFigureLanguage(i18n::Lang::pt);
    EXPECT_EQ(figureWord("value.model.viewer.local"), "observador local");
    EXPECT_EQ(axisLabel("materials.shiny.ks", "0.5"), "Ks = 0.5");
    EXPECT_EQ(axisLabel("lights.0.attenuation", "quadratic"), "f_att = 1/d²");
    setFigureLanguage(i18n::Lang::en);
    EXPECT_EQ(figureWord("value.model.viewer.local"), "local viewer");
}

TEST(Text, Utf8Decoding) {
    EXPECT_EQ(decodeUtf8("a²·θ"), (std::vector<char32_t>{U'a', U'²', U'·', U'θ'}));
    EXPECT_EQ(decodeUtf8("\xff"), (std::vector<char32_t>{U'\uFFFD'}));
    EXPECT_EQ(decodeUtf8("\xc3"), (std::vector<char32_t>{U'\uFFFD'}));  // cut short
}

TEST(Text, TheFigureFontMeasuresAndDraws) {
    const Font& font = Font::figureFont();
    // Wider text is wider; the size scales the width linearly.
    EXPECT_GT(font.width("Ks = 0.25", 20), font.width("Ks = 0.5", 20));
    EXPECT_NEAR(font.width("n = 27", 40), 2.0 * font.width("n = 27", 20), 1e-6);
    // DejaVu Sans: ascender 0.928, descender 0.236 of the em; the pixel size is their sum.
    EXPECT_NEAR(font.ascent(100) + font.descent(100), 100.0, 1e-4);
    EXPECT_NEAR(font.ascent(100) / 100.0, 0.928 / (0.928 + 0.236), 0.01);

    Rgb8Canvas canvas(200, 60, 255, 255, 255);
    const std::uint8_t black[3] = {0, 0, 0};
    font.draw(canvas, "Ks = 0.5", 10, 40, 30, black);
    int inkTop = 60, inkBottom = -1, inkLeft = 200, inkRight = -1;
    for (int y = 0; y < 60; ++y)
        for (int x = 0; x < 200; ++x)
            if (canvas.rgb[(static_cast<std::size_t>(y) * 200 + static_cast<std::size_t>(x)) * 3] <
                128) {
                inkTop = std::min(inkTop, y);
                inkBottom = std::max(inkBottom, y);
                inkLeft = std::min(inkLeft, x);
                inkRight = std::max(inkRight, x);
            }
    // "K" stands on the baseline, a cap height (0.73 em ≈ 19 px at 30 px) above it.
    EXPECT_NEAR(inkBottom, 39, 1);
    EXPECT_NEAR(inkTop, 40 - 0.729 * 30 / (0.928 + 0.236), 2.0);
    EXPECT_NEAR(inkLeft, 10 + 2, 2);
    // The advance ends past the last glyph's ink by its right side bearing (about 2.5 px).
    EXPECT_NEAR(inkRight, 10 + font.width("Ks = 0.5", 30) - 2.5, 2.0);
}

TEST(Text, AFontThatIsNotOneIsAnError) {
    const std::string path = ::testing::TempDir() + "not-a-font.ttf";
    FILE* f = std::fopen(path.c_str(), "wb");
    std::fputs("hello", f);
    std::fclose(f);
    EXPECT_THROW(Font{path}, Error);
    EXPECT_THROW(Font{"/no/such/font.ttf"}, Error);
}

TEST(Drawing, Base64) {
    EXPECT_EQ(base64(""), "");
    EXPECT_EQ(base64("M"), "TQ==");
    EXPECT_EQ(base64("Ma"), "TWE=");
    EXPECT_EQ(base64("Man"), "TWFu");
    EXPECT_EQ(base64(std::string("\xff\xfe\x00", 3)), "//4A");
}

TEST(Drawing, SvgAndPixelsOfOneDrawing) {
    Drawing d;
    d.width = 100;
    d.height = 50;
    d.items.emplace_back(DrawLine{{{10, 25}, {90, 25}}, {255, 0, 0}, 4.0, false, true});
    d.items.emplace_back(DrawCircle{20, 10, 5, {0, 0, 255}, true, {}, 0.0});
    d.items.emplace_back(DrawText{50, 45, "a < b", 12, TextAnchor::middle, {0, 0, 0}});
    d.items.emplace_back(DrawPicture{80, 0, 2, 1, {1, 2, 3, 4, 5, 6}, true});
    const std::string svg = drawingSvg(d);
    EXPECT_NE(svg.find("<polyline points=\"10.00,25.00 "), std::string::npos) << svg;
    EXPECT_NE(svg.find("<polygon points=\"90.00,25.00 "), std::string::npos);  // the arrowhead
    EXPECT_NE(svg.find("<circle cx=\"20.00\" cy=\"10.00\" r=\"5.00\" fill=\"#0000ff\""),
              std::string::npos);
    EXPECT_NE(svg.find("text-anchor=\"middle\" fill=\"#000000\">a &lt; b</text>"),
              std::string::npos);
    EXPECT_NE(svg.find("<image x=\"80.00\" y=\"0.00\" width=\"2\" height=\"1\" "
                       "href=\"data:image/png;base64,iVBORw0KGgo"),
              std::string::npos);

    const Rgb8Canvas c = rasterize(d);
    const auto px = [&](int x, int y) {
        const std::size_t i = (static_cast<std::size_t>(y) * 100 + static_cast<std::size_t>(x)) * 3;
        return std::array<int, 3>{c.rgb[i], c.rgb[i + 1], c.rgb[i + 2]};
    };
    EXPECT_EQ(px(50, 25), (std::array<int, 3>{255, 0, 0}));      // on the line
    EXPECT_EQ(px(50, 35), (std::array<int, 3>{255, 255, 255}));  // off it
    EXPECT_EQ(px(85, 25), (std::array<int, 3>{255, 0, 0}));      // in the arrowhead
    EXPECT_EQ(px(20, 10), (std::array<int, 3>{0, 0, 255}));      // the disc
    EXPECT_EQ(px(80, 0), (std::array<int, 3>{1, 2, 3}));         // the picture, exactly
    EXPECT_EQ(px(81, 0), (std::array<int, 3>{4, 5, 6}));
    int ink = 0;
    for (int y = 35; y < 48; ++y)
        for (int x = 30; x < 70; ++x) ink += px(x, y)[0] < 128 ? 1 : 0;
    EXPECT_GT(ink, 10);  // the text
}

}  // namespace
}  // namespace illum
