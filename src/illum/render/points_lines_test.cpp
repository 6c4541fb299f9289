// SPDX-License-Identifier: Apache-2.0
// Points (spheres) and lines (round tubes) of models, rendered: OBJ `p` and `l` statements and
// a PLY point cloud with vertex colours, seen by an orthographic camera under one directional
// light along the view, against values worked out here from docs/model.md §3 and the pixel
// rays of §9.2; `explain` on the same pixels.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "illum/io/scene_yaml.h"
#include "illum/render/explain.h"
#include "illum/render/renderer.h"

namespace illum {
namespace {

constexpr double kPointKa = 0.2, kPointKd = 0.6;
const Rgb kPointOd(1.0, 0.5, 0.25);

std::string writeModelFile(const std::string& name, const std::string& text) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "illum-points";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

// An 8×8 orthographic view of height 4 down −z, a directional light along −z (L = (0, 0, 1)),
// Ia = Ip = 1, the model at the origin with point_radius 1.
Scene pointSceneOf(const std::string& modelPath, const Rgb& od = kPointOd) {
    const std::string text = fmt::format(
        "camera: {{eye: [0, 0, 10], look_at: [0, 0, 0], up: [0, 1, 0], type: "
        "orthographic, height: 4}}\n"
        "ambient: 1\n"
        "lights: [{{type: directional, direction: [0, 0, -1], intensity: 1}}]\n"
        "materials: {{m: {{ka: {}, kd: {}, ks: 0, color: [{}, {}, {}]}}}}\n"
        "objects: [{{type: mesh, file: \"{}\", material: m, point_radius: 1}}]\n"
        "output: {{width: 8, height: 8, encoding: linear}}\n",
        kPointKa, kPointKd, od.r, od.g, od.b, modelPath);
    return Scene(loadSceneString(text, "points.yaml"));
}

// SPEC §9.2, orthographic: pixel 4's centre is at (2·4.5/8 − 1)·2 = 0.25 from the axis, so
// pixel (4, 4) looks along −z through (0.25, −0.25). On the unit sphere at the origin
// N = (0.25, −0.25, √0.875); on the tube along x, N = (0, −0.25, √0.9375).
// SPEC §3: I = ka·Ia·Od + kd·Ip·Od·(N·L) with N·L = N_z.
const double kSphereI = kPointKa + kPointKd * std::sqrt(0.875);  // 0.761249
const double kTubeI = kPointKa + kPointKd * std::sqrt(0.9375);   // 0.780948

void expectPointPixel(const Image& image, int x, int y, const Rgb& want) {
    const Rgb got = image.rgb(x, y);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], want[c], 2e-4) << "pixel " << x << "," << y << " channel " << c;
}

TEST(PointsAndLines, ObjPointIsAShadedSphere) {
    const Scene scene = pointSceneOf(writeModelFile("point.obj", "v 0 0 0\np 1\n"));
    const Image image = render(scene);
    expectPointPixel(image, 4, 4, kPointOd * kSphereI);
    // (−1.75, 1.75) from the axis: outside the sphere, the background.
    expectPointPixel(image, 0, 0, Rgb(0.0));
    const PixelExplanation e = explainPixel(scene, 4, 4);
    ASSERT_TRUE(e.hit);
    EXPECT_NEAR(e.surface.normal.z, std::sqrt(0.875), 1e-5);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(e.breakdown.total[c], kPointOd[c] * kSphereI, 1e-5);
}

TEST(PointsAndLines, ObjLineIsAShadedTube) {
    const Scene scene = pointSceneOf(writeModelFile("line.obj", "v -3 0 0\nv 3 0 0\nl 1 2\n"));
    const Image image = render(scene);
    expectPointPixel(image, 4, 4, kPointOd * kTubeI);
    expectPointPixel(image, 0, 4, kPointOd * kTubeI);  // the same row further along the tube
    // Row 1 is 1.25 above the axis: outside the tube.
    expectPointPixel(image, 4, 1, Rgb(0.0));
    const PixelExplanation e = explainPixel(scene, 4, 4);
    ASSERT_TRUE(e.hit);
    EXPECT_NEAR(e.surface.normal.y, -0.25, 1e-3);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(e.breakdown.total[c], kPointOd[c] * kTubeI, 2e-4);
}

TEST(PointsAndLines, PlyPointCloudVertexColoursAreOd) {
    // One point, its colour (255, 51, 0): Od = (1, 0.2, 0) times the material's white.
    const Scene scene = pointSceneOf(
        writeModelFile(
            "cloud.ply",
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
            "property float z\nproperty uchar red\nproperty uchar green\n"
            "property uchar blue\nend_header\n0 0 0 255 51 0\n"),
        Rgb(1.0));
    const Image image = render(scene);
    expectPointPixel(image, 4, 4, Rgb(1.0, 0.2, 0.0) * kSphereI);
    const PixelExplanation e = explainPixel(scene, 4, 4);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(e.factors.diffuse[c], Rgb(1.0, 0.2, 0.0)[c], 1e-6) << c;
}

TEST(PointsAndLines, VertexColourHoldsAcrossALargePoint) {
    // A point seen 24 pixels across: blocks of pixels wholly inside it (shaded as one
    // primitive) and blocks at its edge (some pixels missing it) alike take its colour,
    // (255, 51, 0): every pixel that hits has green = 0.2 red, blue 0. (Blocks inside once
    // lost it: shaded white.)
    const std::string model = writeModelFile(
        "big.ply",
        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
        "property float z\nproperty uchar red\nproperty uchar green\n"
        "property uchar blue\nend_header\n0 0 0 255 51 0\n");
    const std::string text = fmt::format(
        "camera: {{eye: [0, 0, 10], look_at: [0, 0, 0], up: [0, 1, 0], type: "
        "orthographic, height: 4}}\n"
        "ambient: 1\n"
        "lights: [{{type: directional, direction: [0, 0, -1], intensity: 1}}]\n"
        "materials: {{m: {{ka: {}, kd: {}, ks: 0, color: [1, 1, 1]}}}}\n"
        "objects: [{{type: mesh, file: \"{}\", material: m, point_radius: 1.5}}]\n"
        "output: {{width: 32, height: 32, encoding: linear}}\n",
        kPointKa, kPointKd, model);
    const Image image = render(Scene(loadSceneString(text, "big.yaml")));
    int hits = 0;
    for (int y = 0; y < 32; ++y) {
        for (int x = 0; x < 32; ++x) {
            const Rgb c = image.rgb(x, y);
            if (c.r == 0.0) continue;
            ++hits;
            EXPECT_NEAR(c.g, 0.2 * c.r, 1e-5) << x << "," << y;
            EXPECT_EQ(c.b, 0.0) << x << "," << y;
        }
    }
    // π·12² ≈ 452 pixels of the circle; most of them in blocks wholly inside it.
    EXPECT_GT(hits, 400);
    EXPECT_LT(hits, 500);
}

TEST(PointsAndLines, DefaultRadiusIsAFractionOfTheModel) {
    // Two points 8 apart: the bounding box's diagonal is 8, the radius 8/200 = 0.04. A view of
    // height 0.1 on the second one, 9×9 pixels: pixel 7's centre is (2·7.5/9 − 1)·0.05 =
    // 0.0333 from the point (inside), pixel 8's 0.0444 (outside). ka = 1, no light: I = Od = 1.
    const std::string path = writeModelFile("two.obj", "v -4 0 0\nv 4 0 0\np 1 2\n");
    const std::string text = fmt::format(
        "camera: {{eye: [4, 0, 10], look_at: [4, 0, 0], type: orthographic, height: 0.1}}\n"
        "ambient: 1\nlights: []\n"
        "materials: {{m: {{ka: 1, kd: 0}}}}\n"
        "objects: [{{type: mesh, file: \"{}\", material: m}}]\n"
        "output: {{width: 9, height: 9, encoding: linear}}\n",
        path);
    const SceneDescription d = loadSceneString(text, "two.yaml");
    EXPECT_EQ(d.objects[0].pointRadius, 0.0);
    const Image image = render(Scene(d));
    expectPointPixel(image, 4, 4, Rgb(1.0));
    expectPointPixel(image, 7, 4, Rgb(1.0));
    expectPointPixel(image, 8, 4, Rgb(0.0));
}

}  // namespace
}  // namespace illum
