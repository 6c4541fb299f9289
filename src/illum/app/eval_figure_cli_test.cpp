// SPDX-License-Identifier: Apache-2.0
// `illum eval --figure` (the exercise drawn) and `--attenuation-plot` end to end.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "illum/testing/png.h"
#include "illum/testing/run_command.h"

namespace illum {
namespace {

namespace fs = std::filesystem;
using testing::runIllum;

std::string figTemp(const std::string& name) { return ::testing::TempDir() + "evalfig-" + name; }

std::string readText(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const std::string kExercise = std::string(ILLUM_SOURCE_DIR) + "/examples/lecture/exercise.yaml";

TEST(EvalFigureCli, TheExerciseDrawnAsSvg) {
    const std::string out = figTemp("ex.svg");
    fs::remove(out);
    const auto r = runIllum("eval " + kExercise + " --figure " + out + " --figure-t 0.5");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string svg = readText(out);
    // The names of the geometry, the moment, and the plot's axes and series.
    for (const char* text :
         {">PL0<", ">PL1<", ">PV0<", ">PV1<", ">A<", ">P<", ">B<", ">N<", ">L<", ">t = 0.5<",
          ">surface (Ka = 0.5, Kd = 0.5, Ks = 0, n = 1)<", ">I at A, P and B against t<"})
        EXPECT_NE(svg.find(text), std::string::npos) << text;
    // Arrows: the two paths, and N and L at each of the three points.
    int heads = 0;
    for (auto at = svg.find("<polygon"); at != std::string::npos; at = svg.find("<polygon", at + 1))
        ++heads;
    EXPECT_EQ(heads, 2 + 2 * 3);
}

TEST(EvalFigureCli, TheExerciseDrawnAsPng) {
    const std::string out = figTemp("ex.png");
    fs::remove(out);
    const auto r = runIllum("eval " + kExercise + " --figure " + out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const testing::Rgb8Image png = testing::readPng(out);
    EXPECT_EQ(png.width, 1280);
    EXPECT_EQ(png.height, 560);
    // Not a blank page: dark text and the coloured curves.
    int dark = 0, red = 0;
    for (std::size_t i = 0; i < png.rgb.size(); i += 3) {
        dark += png.rgb[i] < 80 && png.rgb[i + 1] < 80 && png.rgb[i + 2] < 80;
        red += png.rgb[i] > 180 && png.rgb[i + 1] < 90 && png.rgb[i + 2] < 90;
    }
    EXPECT_GT(dark, 2000);
    EXPECT_GT(red, 300);
}

TEST(EvalFigureCli, BadFigureFlagsWriteNothing) {
    const std::string out = figTemp("bad.svg");
    fs::remove(out);
    auto r = runIllum("eval " + kExercise + " --figure " + out + " --figure-t 2");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--figure-t: must be in [0, 1] (got 2)"), std::string::npos) << r.err;
    r = runIllum("eval " + kExercise + " --figure " + figTemp("bad.gif"));
    EXPECT_EQ(r.exitCode, 2);
    r = runIllum("eval --point 0,0,0 --normal 0,1,0 --viewer 0,1,1 --light 0,1,0 --figure " + out);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--figure: only applies to a sweep"), std::string::npos) << r.err;
    r = runIllum("eval " + kExercise + " --figure-t 0.5");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_FALSE(fs::exists(out));
}

TEST(EvalFigureCli, AttenuationPlotOfTheFourModes) {
    const std::string out = figTemp("fatt.svg");
    fs::remove(out);
    const auto r = runIllum(
        "eval --point 0,0,0 --normal 0,1,0 --viewer 0,1,1 --light 0,1,0 --attenuation polynomial "
        "--kc 0.25 --kl 0.1 --kq "
        "0.01 --attenuation-plot " +
        out + " --distances 1:20");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string svg = readText(out);
    for (const char* label :
         {">1<", ">1/d<", ">1/d²<", ">polynomial<", "polynomial: Kc = 0.25, Kl = 0.1, Kq = 0.01"})
        EXPECT_NE(svg.find(label), std::string::npos) << label;
    const auto bad = runIllum(
        "eval --point 0,0,0 --normal 0,1,0 --viewer 0,1,1 --light 0,1,0 --attenuation-plot " + out +
        "x.svg --distances 5:1");
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("--distances: needs 0 < D0 < D1"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace illum
