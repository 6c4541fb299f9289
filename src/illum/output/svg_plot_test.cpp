// SPDX-License-Identifier: Apache-2.0
#include "illum/output/svg_plot.h"

#include <regex>
#include <string>

#include <gtest/gtest.h>

namespace illum {
namespace {

int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

TEST(SvgPlot, SeriesMaximaAndLabels) {
    Plot plot;
    plot.title = "I <t>";
    plot.xLabel = "t";
    plot.yLabel = "I";
    plot.series.push_back({"A", {0.0, 0.5, 1.0}, {0.0, 2.0, 1.0}, 1});
    plot.series.push_back({"B & C", {0.0, 0.5, 1.0}, {1.0, 1.0, 1.0}, -1});
    const std::string svg = plotSvg(plot);
    EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    EXPECT_EQ(count(svg, "<polyline class=\"series\""), 2);
    EXPECT_EQ(count(svg, "<circle class=\"maximum\""), 1);
    EXPECT_NE(svg.find("I &lt;t&gt;"), std::string::npos);  // escaped
    EXPECT_NE(svg.find("B &amp; C"), std::string::npos);
    // The plot area is x 70..490, y 40..340; y runs to 1.1 × the largest value (2.2). The
    // maximum (0.5, 2) is at x = 70 + 0.5·420 = 280, y = 40 + 300 − 2/2.2·300 = 67.27.
    EXPECT_NE(svg.find("cx=\"280.00\" cy=\"67.27\""), std::string::npos) << svg;
    EXPECT_NE(svg.find("points=\"70.00,340.00 280.00,67.27 490.00,203.64\""), std::string::npos);
    EXPECT_NE(svg.find("max 2 at t = 0.5"), std::string::npos);
}

TEST(SvgPlot, StillPlotHasNoAnimation) {
    Plot plot;
    plot.series.push_back({"A", {0.0, 1.0}, {1.0, 2.0}, -1});
    const std::string svg = plotSvg(plot);
    EXPECT_EQ(svg.find("<animate"), std::string::npos);
    EXPECT_EQ(svg.find("class=\"now\""), std::string::npos);
}

TEST(SvgPlot, AnimatedMarkerAndDotsStepThroughThePoints) {
    Plot plot;
    plot.series.push_back({"A", {0.0, 0.5, 1.0}, {0.0, 2.0, 1.0}, 1});
    plot.series.push_back({"B", {0.0, 0.5, 1.0}, {1.0, 1.0, 1.0}, -1});
    plot.animationSeconds = 4.0;
    const std::string svg = plotSvg(plot);
    // Three points over 4 s are three frames 2 s apart (t = 0, 2, 4 s), each held 2 s: one loop
    // is 4·3/2 = 6 s, frame k from k/3 of it. The marker line and each dot animate two
    // attributes: 2 + 2·2 = 6 elements, all alike in timing.
    EXPECT_EQ(count(svg, "<animate "), 6) << svg;
    EXPECT_EQ(count(svg,
                    "dur=\"6s\" repeatCount=\"indefinite\" calcMode=\"discrete\" "
                    "keyTimes=\"0;0.3333333;0.6666667\""),
              6);
    // Screen positions as in SeriesMaximaAndLabels: x = 70 + 420·t; y = 340 − v/2.2·300, so
    // v = 0, 2, 1 are y = 340, 67.27, 203.64. The static attributes are point 0's.
    EXPECT_NE(svg.find("<line class=\"now\" x1=\"70.00\" y1=\"40\" x2=\"70.00\" y2=\"340\""),
              std::string::npos)
        << svg;
    EXPECT_NE(svg.find("attributeName=\"x1\" dur=\"6s\""), std::string::npos);
    EXPECT_EQ(count(svg, "values=\"70.00;280.00;490.00\""), 4);  // x1, x2 and both dots' cx
    EXPECT_NE(svg.find("<circle class=\"now\" cx=\"70.00\" cy=\"340.00\""), std::string::npos);
    EXPECT_NE(svg.find("attributeName=\"cy\" dur=\"6s\" repeatCount=\"indefinite\" "
                       "calcMode=\"discrete\" keyTimes=\"0;0.3333333;0.6666667\" "
                       "values=\"340.00;67.27;203.64\""),
              std::string::npos);
    EXPECT_NE(svg.find("values=\"203.64;203.64;203.64\""), std::string::npos);  // B, constant
    EXPECT_EQ(count(svg, "<circle class=\"now\""), 2);
    // The animation comes after the curves, so that the line and dots are drawn over them.
    EXPECT_LT(svg.rfind("<polyline"), svg.find("<line class=\"now\""));
    EXPECT_LT(svg.find("</circle>"), svg.find("</svg>"));
}

TEST(SvgPlot, AnimationLoopsWithAWebpOfTheSameFrames) {
    // The exercise: 49 samples, t = k/48, over 4 s: a WebP of 49 frames at 12 fps shows each
    // for 1/12 s and loops every 49/12 = 4.083333 s; so must the plot: dur = 4·49/48 s, frame
    // k from k/49 of it (1/49 = 0.0204082 to 7 places, 48/49 = 0.9795918).
    Plot plot;
    PlotSeries s{"P", {}, {}, -1};
    for (int k = 0; k <= 48; ++k) {
        s.x.push_back(k / 48.0);
        s.y.push_back(1.0);
    }
    plot.series.push_back(s);
    plot.animationSeconds = 4.0;
    const std::string svg = plotSvg(plot);
    EXPECT_EQ(count(svg, "dur=\"4.083333s\""), 4) << svg;
    EXPECT_EQ(count(svg, "keyTimes=\"0;0.0204082;0.0408163;"), 4);
    EXPECT_EQ(count(svg, ";0.9795918\" values="), 4);
    // The last two frames are at x = 70 + 420·47/48 = 481.25 and the right edge, 490: the line's
    // x1 and x2 and the dot's cx.
    EXPECT_EQ(count(svg, ";481.25;490.00\"/>"), 3);
}

}  // namespace
}  // namespace illum
