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

}  // namespace
}  // namespace illum
