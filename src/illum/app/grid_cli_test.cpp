// SPDX-License-Identifier: Apache-2.0
// `illum grid` end to end: the composed figure's cells are the single renders with the same
// --set, its labels are drawn large enough, and bad input writes nothing.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "illum/testing/png.h"
#include "illum/testing/run_command.h"

namespace illum {
namespace {

namespace fs = std::filesystem;
using testing::readPng;
using testing::Rgb8Image;
using testing::runIllum;

// A file of this test's own (ctest runs the tests in parallel: a shared scene file would be
// rewritten under another test's feet).
std::string gridTemp(const std::string& name) {
    return ::testing::TempDir() + "grid-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "-" + name;
}

// One sphere with a named material, lit from the upper left; `size` pixels square.
std::string sphereScene() {
    const std::string path = gridTemp("sphere.yaml");
    std::ofstream(path) << "camera: {eye: [0, 0, 20], look_at: [0, 0, 0], fov_y: 7.2}\n"
                           "lights:\n  - {type: point, position: [-10, 10, 15]}\n"
                           "materials:\n  ball: {ka: 0.1, kd: 0.45, ks: 0.1, n: 3}\n"
                           "objects:\n  - {type: sphere, center: [0, 0, 0], radius: 1, "
                           "material: ball}\n"
                           "output: {width: 40, height: 40}\n";
    return path;
}

// Where `part` lies in `whole`, pixel for pixel, or nothing.
std::optional<std::pair<int, int>> findExactly(const Rgb8Image& whole, const Rgb8Image& part) {
    const auto at = [](const Rgb8Image& im, int x, int y) {
        return &im.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(im.width) +
                        static_cast<std::size_t>(x)) *
                       3];
    };
    for (int y = 0; y + part.height <= whole.height; ++y)
        for (int x = 0; x + part.width <= whole.width; ++x) {
            bool same = true;
            for (int py = 0; same && py < part.height; ++py)
                same = std::equal(at(part, 0, py), at(part, 0, py) + 3 * part.width,
                                  at(whole, x, y + py));
            if (same) return std::pair{x, y};
        }
    return std::nullopt;
}

bool isInk(const Rgb8Image& im, int x, int y) {
    const std::uint8_t* p =
        &im.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(im.width) +
                 static_cast<std::size_t>(x)) *
                3];
    return p[0] < 128 && p[1] < 128 && p[2] < 128;
}

TEST(GridCli, CellsAreTheSingleRendersAndTheLabelsAreDrawn) {
    const std::string scene = sphereScene();
    const std::string out = gridTemp("fig.png");
    fs::remove(out);
    const auto r = runIllum("grid " + scene +
                            " --rows materials.ball.ks=0.1,0.5 --cols materials.ball.n=3,27 "
                            "--threads 2 -o " +
                            out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("illum grid: 2 x 2 cells of 40x40"), std::string::npos) << r.err;
    const Rgb8Image fig = readPng(out);

    // Each cell is the image `illum render` makes with the same --set, at its place: rows
    // top to bottom, columns left to right.
    std::pair<int, int> where[2][2];
    for (int row = 0; row < 2; ++row)
        for (int col = 0; col < 2; ++col) {
            const std::string single = gridTemp(fmt::format("cell-{}{}.png", row, col));
            const auto s = runIllum(fmt::format(
                "render {} -q --set materials.ball.ks={} --set materials.ball.n={} -o {}", scene,
                row == 0 ? "0.1" : "0.5", col == 0 ? "3" : "27", single));
            ASSERT_EQ(s.exitCode, 0) << s.err;
            const auto found = findExactly(fig, readPng(single));
            ASSERT_TRUE(found) << "cell " << row << "," << col << " is not in the figure";
            where[row][col] = *found;
        }
    EXPECT_EQ(where[0][0].second, where[0][1].second);
    EXPECT_LT(where[0][0].first, where[0][1].first);
    EXPECT_EQ(where[0][0].first, where[1][0].first);
    EXPECT_LT(where[0][0].second, where[1][0].second);

    // The column labels: ink above the first row of cells, its rows at least 2% of the
    // figure's height; the row labels: ink left of the first column.
    const int cellsTop = where[0][0].second, cellsLeft = where[0][0].first;
    int inkTop = fig.height, inkBottom = -1;
    for (int y = 0; y < cellsTop; ++y)
        for (int x = cellsLeft; x < cellsLeft + 40; ++x)
            if (isInk(fig, x, y)) {
                inkTop = std::min(inkTop, y);
                inkBottom = std::max(inkBottom, y);
            }
    ASSERT_GE(inkBottom, 0) << "no column label";
    EXPECT_GE(inkBottom - inkTop + 1, 0.02 * fig.height);
    int rowInk = 0;
    for (int y = cellsTop; y < cellsTop + 40; ++y)
        for (int x = 0; x < cellsLeft; ++x) rowInk += isInk(fig, x, y) ? 1 : 0;
    EXPECT_GT(rowInk, 20) << "no row label";
    // The caption below the cells.
    int captionInk = 0;
    for (int y = where[1][0].second + 40; y < fig.height; ++y)
        for (int x = 0; x < fig.width; ++x) captionInk += isInk(fig, x, y) ? 1 : 0;
    EXPECT_GT(captionInk, 20) << "no caption";
}

TEST(GridCli, SvgHasVectorLabelsAndEmbeddedPanels) {
    const std::string out = gridTemp("fig.svg");
    fs::remove(out);
    const auto r = runIllum("grid " + sphereScene() +
                            " -q --cols materials.ball.n=3,27 --rows lights.0.attenuation=none,"
                            "quadratic --title 'Phong & n' -o " +
                            out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(out);
    const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
    int panels = 0;
    for (auto at = svg.find("href=\"data:image/png;base64,iVBORw0KGgo"); at != std::string::npos;
         at = svg.find("href=\"data:image/png;base64,iVBORw0KGgo", at + 1))
        ++panels;
    EXPECT_EQ(panels, 4);
    for (const char* label : {">n = 3<", ">n = 27<", ">f_att = 1<", ">f_att = 1/d²<",
                              ">Phong &amp; n<", "font-family=\"DejaVu Sans"})
        EXPECT_NE(svg.find(label), std::string::npos) << label;
    // The default caption in the lecture's manner.
    EXPECT_NE(svg.find("Left to right, n = 3, 27."), std::string::npos);
}

// --lang pt: the figure's words in Portuguese through the catalogue, the symbols as they are.
TEST(GridCli, LabelsAndCaptionInPortuguese) {
    const std::string out = gridTemp("fig-pt.svg");
    fs::remove(out);
    const auto r = runIllum("grid " + sphereScene() +
                            " -q --lang pt --cols materials.ball.n=3,27 --rows "
                            "'model.viewer=local,infinite' -o " +
                            out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(out);
    const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const char* text :
         {">n = 3<", ">observador local<", ">observador no infinito<",
          "Da esquerda para a direita, n = 3, 27.", "cima para baixo, observador local,"})
        EXPECT_NE(svg.find(text), std::string::npos) << text;
    EXPECT_EQ(svg.find("Left to right"), std::string::npos);
}

TEST(GridCli, PathsOfOneAxisVaryTogether) {
    const std::string out = gridTemp("zip.svg");
    const auto r =
        runIllum("grid " + sphereScene() +
                 " -q --width 200 --height 200 --cols lights.0.attenuation=none,linear --cols "
                 "lights.0.intensity=1,20 -o " +
                 out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(out);
    const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const char* label : {">f_att = 1<", ">Ip = 1<", ">f_att = 1/d<", ">Ip = 20<"})
        EXPECT_NE(svg.find(label), std::string::npos) << label;
    EXPECT_NE(svg.find("Left to right, f_att = 1, 1/d; Ip = 1, 20."), std::string::npos);
    // Two cells, not four.
    int panels = 0;
    for (auto at = svg.find("<image "); at != std::string::npos; at = svg.find("<image ", at + 1))
        ++panels;
    EXPECT_EQ(panels, 2);
}

TEST(GridCli, LabelsStayAtLeastTwoPercentOfTheFigure) {
    // Ten rows of narrow cells and a long column label: narrowed to fit its column the label
    // would be under 2% of the figure's height, so it is kept at 2%.
    const std::string out = gridTemp("tall.svg");
    const auto r =
        runIllum("grid " + sphereScene() +
                 " -q --width 24 --height 24 --rows materials.ball.n=1,2,3,4,5,6,7,8,9,10"
                 " --cols lights.0.attenuation=polynomial,none -o " +
                 out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(out);
    const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const double height = std::stod(svg.substr(svg.find("height=\"") + 8));
    int labels = 0;
    for (const char* label : {">f_att = min(1, 1/(Kc + Kl·d + Kq·d²))<", ">n = 10<"}) {
        const auto at = svg.find(label);
        ASSERT_NE(at, std::string::npos) << label;
        const auto size = svg.rfind("font-size=\"", at);
        EXPECT_GE(std::stod(svg.substr(size + 11)), 0.02 * height) << label;
        ++labels;
    }
    EXPECT_EQ(labels, 2);
}

TEST(GridCli, OneAxisAndAnEmptyCaption) {
    const std::string out = gridTemp("row.svg");
    // The scene after an axis is the scene, not the axis's second value.
    const auto r = runIllum("grid --cols model.specular=phong,blinn " + sphereScene() +
                            " -q --caption '' -o " + out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(out);
    const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(svg.find(">Blinn (N·H)ⁿ<"), std::string::npos);
    EXPECT_EQ(svg.find("Left to right"), std::string::npos);
}

// Each bad input: its exit code, its message, and no file.
void expectRefused(const std::string& args, int code, const std::string& message) {
    const std::string out = gridTemp("refused.png");
    fs::remove(out);
    const auto r = runIllum("grid " + sphereScene() + " " + args + " -o " + out);
    EXPECT_EQ(r.exitCode, code) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
}

TEST(GridCli, BadInputWritesNothing) {
    // Unknown paths: a material the scene lacks, a key no material has, a light out of range.
    expectRefused("--cols materials.nosuch.ks=0.1,0.5", 2,
                  "illum grid: error: --cols: the scene has no 'nosuch' in 'materials' (it has: "
                  "ball)");
    expectRefused("--cols materials.ball.kss=0.1,0.5", 2, "--cols materials.ball.kss=0.1");
    expectRefused("--rows lights.3.intensity=1,2", 2,
                  "'lights' has 1 entries, numbered from 0; there is no '3'");
    // Values of the wrong type or out of range, named by the flag.
    expectRefused("--rows materials.ball.n=3,abc", 2,
                  "illum grid: error: --rows materials.ball.n=abc:");
    expectRefused("--rows materials.ball.ks=0.1,-1", 2,
                  "illum grid: error: --rows materials.ball.ks=-1: ks must be >= 0");
    expectRefused("--cols model.specular=phong,blin", 2, "--cols model.specular=blin");
    // Empty lists and values, a missing '=', no axis, one path twice.
    expectRefused("--rows materials.ball.n=", 2,
                  "--rows: the list of values of 'materials.ball.n' is empty");
    expectRefused("--rows materials.ball.n=3,,5", 2, "an empty value in the list");
    expectRefused("--rows materials.ball.n", 2, "--rows: expected PATH=v1,v2,...");
    expectRefused("", 2, "give --rows, --cols or both");
    expectRefused("--rows materials.ball.n=1,2 --cols materials.ball.n=3", 2,
                  "'materials.ball.n' is varied twice");
    expectRefused("--cols materials.ball.n=1,2 --cols materials.ball.ks=0.1", 2,
                  "--cols materials.ball.ks: 1 values, and the first --cols has 2");
    // More than 64 cells without --allow-large.
    expectRefused(
        "--rows materials.ball.n=1,2,3,4,5,6,7,8,9 --cols materials.ball.ks=0,0.1,0.2,"
        "0.3,0.4,0.5,0.6,0.7",
        2, "72 cells (9 x 8) is more than 64: --allow-large");
    // Cells too large.
    expectRefused("--cols materials.ball.n=1,2 --width 20000 --height 10", 2,
                  "a cell of 20000x10 pixels: a figure's cells are at most 16384 pixels a side");
    // The figure's format.
    const auto r =
        runIllum("grid " + sphereScene() + " --cols materials.ball.n=1 -o " + gridTemp("fig.exr"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("a figure is written as .png or .svg"), std::string::npos);
}

TEST(GridCli, AllowLargeRendersMoreThan64Cells) {
    const std::string out = gridTemp("large.png");
    fs::remove(out);
    const auto r = runIllum("grid " + sphereScene() +
                            " -q --width 8 --height 8 --allow-large --rows "
                            "materials.ball.n=1,2,3,4,5,6,7,8,9 --cols materials.ball.ks=0,0.1,"
                            "0.2,0.3,0.4,0.5,0.6,0.7 -o " +
                            out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(out));
}

TEST(GridCli, AMissingFontIsAClearError) {
    const std::string out = gridTemp("nofont.png");
    fs::remove(out);
    const auto r =
        testing::runCommand("ILLUM_FONT=/no/such/font.ttf " + std::string(ILLUM_CLI_PATH) +
                            " grid " + sphereScene() + " --cols materials.ball.n=1,2 -o " + out);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("/no/such/font.ttf: error: the font file named by ILLUM_FONT does not "
                         "exist"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace illum
