// SPDX-License-Identifier: Apache-2.0
// Rendered pixels against colours the test works out itself, in double precision, from
// docs/model.md §9.2, §3: the camera ray, the hit point, all terms. Nothing here calls the shading
// module.

#include "illum/render/renderer.h"
#include "illum/render/tile_rows.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "illum/io/scene_yaml.h"

namespace illum {
namespace {

struct D3 {
    double x, y, z;
};
D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 operator*(double s, D3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dotp(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 crossp(D3 a, D3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
D3 unit(D3 a) { return (1.0 / std::sqrt(dotp(a, a))) * a; }

// SPEC §9.2: the ray through image position (px, py) of a W×H perspective camera.
struct TestCamera {
    D3 eye, lookAt, up;
    double fovY;
    int w, h;
    void ray(double px, double py, D3& origin, D3& dir) const {
        const D3 f = unit(lookAt - eye);
        const D3 r = unit(crossp(f, up));
        const D3 u = crossp(r, f);
        const double hh = std::tan(fovY * M_PI / 360.0);
        const double ww = hh * w / h;
        origin = eye;
        dir = unit(f + ((2.0 * px / w - 1.0) * ww) * r + ((1.0 - 2.0 * py / h) * hh) * u);
    }
};

std::optional<double> hitSphere(D3 o, D3 d, D3 c, double radius) {
    const D3 oc = o - c;
    const double b = dotp(oc, d);
    const double disc = b * b - (dotp(oc, oc) - radius * radius);
    if (disc < 0.0) return std::nullopt;
    return -b - std::sqrt(disc);
}

// I_λ = ka·Ia·Od + f_att·Ip·[kd·Od·max(N·L, 0) + ks·Os·max(R·V, 0)^n] (Phong) for one light.
D3 phongColour(D3 p, D3 n, D3 v, D3 lightPos, D3 ip, double fatt, double ka, double kd, double ks,
               double shininess, D3 od, D3 ia, bool blinn = false) {
    const D3 l = unit(lightPos - p);
    const double nl = dotp(n, l);
    D3 c{ka * ia.x * od.x, ka * ia.y * od.y, ka * ia.z * od.z};
    if (nl <= 0.0) return c;
    const D3 r = (2.0 * nl) * n - l;
    const double cosAlpha = std::max(blinn ? dotp(n, unit(l + v)) : dotp(r, v), 0.0);
    const double spec = ks * std::pow(cosAlpha, shininess);
    c.x += fatt * ip.x * (kd * od.x * nl + spec);
    c.y += fatt * ip.y * (kd * od.y * nl + spec);
    c.z += fatt * ip.z * (kd * od.z * nl + spec);
    return c;
}

void expectPixel(const Image& image, int x, int y, D3 expected, double tol = 2e-4) {
    const float* p = image.at(x, y);
    EXPECT_NEAR(p[0], expected.x, tol * (1.0 + std::fabs(expected.x))) << "pixel " << x << "," << y;
    EXPECT_NEAR(p[1], expected.y, tol * (1.0 + std::fabs(expected.y))) << "pixel " << x << "," << y;
    EXPECT_NEAR(p[2], expected.z, tol * (1.0 + std::fabs(expected.z))) << "pixel " << x << "," << y;
}

Image renderText(const std::string& text, int threads = 0) {
    const Scene scene(loadSceneString(text, "test.yaml"));
    RenderOptions options;
    options.threads = threads;
    return render(scene, options);
}

const char* kSphereScene = R"(
camera: {eye: [0, 0, 10], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 40}
ambient: [1, 1, 1]
background: [0.1, 0.2, 0.3]
lights:
  - {type: point, position: [-4, 5, 8], intensity: [1, 0.8, 0.6]}
materials:
  m: {ka: 0.1, kd: 0.6, ks: 0.5, n: 20, color: [1, 0.5, 0.25]}
objects:
  - {type: sphere, center: [0.3, -0.2, 0], radius: 1.5, material: m}
output: {width: 64, height: 48, encoding: linear}
)";

TEST(RenderPixels, SphereWithPhongMatchesTheSpec) {
    const Image image = renderText(kSphereScene);
    ASSERT_EQ(image.width, 64);
    const TestCamera cam{{0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 40.0, 64, 48};
    int hits = 0, misses = 0;
    for (int y = 0; y < 48; y += 3) {
        for (int x = 0; x < 64; x += 3) {
            D3 o, d;
            cam.ray(x + 0.5, y + 0.5, o, d);
            const auto t = hitSphere(o, d, {0.3, -0.2, 0}, 1.5);
            if (!t) {
                expectPixel(image, x, y, {0.1, 0.2, 0.3});
                ++misses;
                continue;
            }
            const D3 p = o + *t * d;
            const D3 n = unit(p - D3{0.3, -0.2, 0});
            expectPixel(image, x, y,
                        phongColour(p, n, (-1.0) * d, {-4, 5, 8}, {1, 0.8, 0.6}, 1.0, 0.1, 0.6, 0.5,
                                    20.0, {1, 0.5, 0.25}, {1, 1, 1}));
            ++hits;
        }
    }
    EXPECT_GT(hits, 20);
    EXPECT_GT(misses, 100);
}

TEST(RenderPixels, PlaneWithBlinnAndLinearAttenuation) {
    const Image image = renderText(R"(
camera: {eye: [0, 3, 6], look_at: [0, 0, -2], up: [0, 1, 0], fov_y: 50}
ambient: 0.5
lights:
  - {type: point, position: [1, 4, 0], intensity: 3, attenuation: linear}
materials:
  floor: {ka: 0.2, kd: 0.7, ks: 0.3, n: 8}
objects:
  - {type: plane, point: [0, -1, 0], normal: [0, 1, 0], material: floor}
model: {specular: blinn}
output: {width: 40, height: 30, encoding: linear}
)");
    const TestCamera cam{{0, 3, 6}, {0, 0, -2}, {0, 1, 0}, 50.0, 40, 30};
    int hits = 0;
    for (int y = 0; y < 30; y += 2) {
        for (int x = 0; x < 40; x += 3) {
            D3 o, d;
            cam.ray(x + 0.5, y + 0.5, o, d);
            if (d.y >= 0.0) continue;
            const double t = (-1.0 - o.y) / d.y;  // plane y = −1
            const D3 p = o + t * d;
            const double dist = std::sqrt(dotp(D3{1, 4, 0} - p, D3{1, 4, 0} - p));
            expectPixel(image, x, y,
                        phongColour(p, {0, 1, 0}, (-1.0) * d, {1, 4, 0}, {3, 3, 3}, 1.0 / dist, 0.2,
                                    0.7, 0.3, 8.0, {1, 1, 1}, {0.5, 0.5, 0.5}, true));
            ++hits;
        }
    }
    EXPECT_GT(hits, 100);
}

TEST(RenderPixels, OrthographicCameraAndInfiniteViewer) {
    const Image image = renderText(R"(
camera: {type: orthographic, eye: [0, 0, 10], look_at: [0, 0, 0], up: [0, 1, 0], height: 4}
lights:
  - {type: directional, direction: [0, 0, -1], intensity: 1}
materials:
  m: {ka: 0, kd: 0.5, ks: 0.5, n: 10}
objects:
  - {type: sphere, center: [0, 0, 0], radius: 1, material: m}
output: {width: 40, height: 40, encoding: linear}
)");
    // Pixel (x, y) looks along −z from (sx, sy, 10) with sx = (2(x + 0.5)/40 − 1)·2.
    for (const auto& [x, y] : {std::pair{20, 20}, {25, 14}, {12, 22}}) {
        const double sx = (2.0 * (x + 0.5) / 40 - 1.0) * 2.0;
        const double sy = (1.0 - 2.0 * (y + 0.5) / 40) * 2.0;
        const double z = std::sqrt(1.0 - sx * sx - sy * sy);
        // N = (sx, sy, z), L = V = (0, 0, 1): diffuse 0.5·z, R·V = 2z² − 1.
        const double spec = 0.5 * std::pow(std::max(2.0 * z * z - 1.0, 0.0), 10.0);
        const double c = 0.5 * z + spec;
        expectPixel(image, x, y, {c, c, c});
    }
    expectPixel(image, 0, 0, {0, 0, 0});  // outside the sphere: the black background
}

TEST(RenderPixels, DepthCueBlendsTowardsTheAtmosphere) {
    const Image image = renderText(R"(
camera: {eye: [0, 0, 0], look_at: [0, 0, -1], up: [0, 1, 0], fov_y: 30}
ambient: 1
materials:
  flat: {ka: 1, kd: 0, color: [1, 0, 0]}
objects:
  - {type: sphere, center: [0, 0, -25], radius: 2, material: flat}
depth_cue: {front: 10, back: 40, color: [0.6, 0.6, 0.7]}
output: {width: 20, height: 20, encoding: linear}
)");
    // The centre ray hits z = −23: s0 = (40 − 23)/(40 − 10) and I = (1, 0, 0) → blend.
    D3 o, d;
    const TestCamera cam{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 30.0, 20, 20};
    cam.ray(10.5, 10.5, o, d);
    const double t = *hitSphere(o, d, {0, 0, -25}, 2.0);
    const double depth = -(o + t * d).z;
    const double s0 = (40.0 - depth) / 30.0;
    expectPixel(image, 10, 10, {s0 + (1 - s0) * 0.6, (1 - s0) * 0.6, (1 - s0) * 0.7});
    expectPixel(image, 0, 0, {0.6, 0.6, 0.7});  // a miss gets Idc
}

TEST(RenderPixels, ShadowsLeaveOnlyAmbient) {
    const Image image = renderText(R"(
camera: {eye: [0, 6, 0.001], look_at: [0, 0, 0], up: [0, 0, -1], fov_y: 60}
ambient: 1
lights:
  - {type: point, position: [-6, 10, 0], intensity: 1}
materials:
  m: {ka: 0.25, kd: 0.5}
objects:
  - {type: sphere, center: [1, 2, 0], radius: 0.5, material: m}
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: m}
model: {shadows: true}
output: {width: 61, height: 61, encoding: linear}
)");
    // Floor pixels: in the sphere's shadow only the ambient term is left (0.25); elsewhere
    // 0.25 + 0.5·N·L. Pixels that see the sphere, or lie on the shadow's edge, are skipped.
    const TestCamera cam{{0, 6, 0.001}, {0, 0, 0}, {0, 0, -1}, 60.0, 61, 61};
    const D3 light{-6, 10, 0};
    const D3 centre{1, 2, 0};
    const auto blocked = [&](D3 p, double radius) {
        const D3 toLight = unit(light - p);
        const auto t = hitSphere(p, toLight, centre, radius);
        return t.has_value() && *t > 0.0;
    };
    int shadowed = 0, lit = 0;
    for (int y = 0; y < 61; ++y) {
        for (int x = 0; x < 61; ++x) {
            D3 o, d;
            cam.ray(x + 0.5, y + 0.5, o, d);
            if (hitSphere(o, d, centre, 0.6)) continue;
            const D3 p = o + (-o.y / d.y) * d;  // the floor, y = 0
            if (blocked(p, 0.56) != blocked(p, 0.44)) continue;
            const bool inShadow = blocked(p, 0.5);
            const double c = inShadow ? 0.25 : 0.25 + 0.5 * unit(light - p).y;
            expectPixel(image, x, y, {c, c, c});
            (inShadow ? shadowed : lit)++;
        }
    }
    EXPECT_GT(shadowed, 20);
    EXPECT_GT(lit, 1000);
}

TEST(RenderPixels, FourSamplesAverageTheStrata) {
    std::string text = kSphereScene;
    text.replace(text.find("width: 64, height: 48"), 21, "width: 16, height: 12, samples: 4");
    const Image image = renderText(text);
    const TestCamera cam{{0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 40.0, 16, 12};
    // Pixels near the silhouette mix sphere and background samples.
    for (const auto& [x, y] : {std::pair{8, 6}, {5, 4}, {11, 8}, {4, 6}, {12, 3}}) {
        D3 sum{0, 0, 0};
        for (const double oy : {0.25, 0.75}) {
            for (const double ox : {0.25, 0.75}) {
                D3 o, d;
                cam.ray(x + ox, y + oy, o, d);
                const auto t = hitSphere(o, d, {0.3, -0.2, 0}, 1.5);
                if (!t) {
                    sum = sum + D3{0.1, 0.2, 0.3};
                    continue;
                }
                const D3 p = o + *t * d;
                sum = sum + phongColour(p, unit(p - D3{0.3, -0.2, 0}), (-1.0) * d, {-4, 5, 8},
                                        {1, 0.8, 0.6}, 1.0, 0.1, 0.6, 0.5, 20.0, {1, 0.5, 0.25},
                                        {1, 1, 1});
            }
        }
        expectPixel(image, x, y, 0.25 * sum);
    }
}

TEST(TileRowsInOrder, HandsTilesOutTopToBottomAndRowsOutWhenTheirTilesAreDone) {
    // 40 × 20 pixels: tiles of 16, so 3 × 2 tiles, the last column 8 wide, the last row 4 high.
    TileRowsInOrder rows(40, 20);
    ASSERT_EQ(renderTileCount(40, 20), 6);
    for (int t = 0; t < 6; ++t) EXPECT_EQ(rows.nextTile(), t);
    EXPECT_EQ(rows.nextTile(), -1);
    EXPECT_EQ(rows.nextTile(), -1);
    // Row 0 of the image waits for tiles 0, 1 and 2, done out of order; the second row of
    // tiles (image rows 16 to 19) for 3, 4, 5, whichever row of tiles is done first.
    std::atomic<int> rowsSeen{0};
    std::thread reader([&] {
        for (int y = 0; y < 20; ++y) {
            if (!rows.waitForRow(y)) return;
            rowsSeen = y + 1;
        }
    });
    const auto settle = [] { std::this_thread::sleep_for(std::chrono::milliseconds(30)); };
    rows.tileDone(4);
    rows.tileDone(3);
    rows.tileDone(5);  // the second row of tiles complete, the first not
    rows.tileDone(2);
    rows.tileDone(0);
    settle();
    EXPECT_EQ(rowsSeen.load(), 0);
    rows.tileDone(1);  // both rows of tiles done: every image row
    reader.join();
    EXPECT_EQ(rowsSeen.load(), 20);
    EXPECT_TRUE(rows.waitForRow(19));  // no wait now
}

TEST(TileRowsInOrder, StopReleasesAWaitingReaderWithFalse) {
    TileRowsInOrder rows(32, 32);
    rows.tileDone(0);
    rows.tileDone(1);  // the first row of tiles: image rows 0 to 15
    EXPECT_TRUE(rows.waitForRow(15));
    std::atomic<int> result{-1};
    std::thread reader([&] { result = rows.waitForRow(16) ? 1 : 0; });
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    EXPECT_EQ(result.load(), -1);  // still waiting
    rows.stop();
    reader.join();
    EXPECT_EQ(result.load(), 0);
    EXPECT_FALSE(rows.waitForRow(0));
}

TEST(RenderDeterminism, SameBitsForAnyThreadCount) {
    const Scene scene(
        loadSceneString(defaultSceneText(), "phong-grid.yaml",
                        {"output.width=200", "output.height=120", "output.samples=4"}));
    RenderOptions one;
    one.threads = 1;
    RenderOptions two;
    two.threads = 2;
    RenderOptions many;
    many.threads = 7;
    const Image a = render(scene, one);
    const Image b = render(scene, two);
    const Image c = render(scene, many);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_TRUE(a.pixels == b.pixels);
    EXPECT_TRUE(a.pixels == c.pixels);
}

TEST(RenderDeterminism, NoNaNAndEveryPixelWritten) {
    // Degenerate but valid: a light inside a sphere, the viewer on a plane's line of sight.
    const Image image = renderText(R"(
camera: {eye: [0, 0, 5], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 60}
lights:
  - {type: point, position: [0, 0, 0], intensity: 1, attenuation: quadratic}
  - {type: spot, position: [0, 3, 0], direction: [0, -1, 0], cutoff: 20, exponent: 0}
materials:
  m: {kd: 0.5, ks: 0.5, n: 0}
objects:
  - {type: sphere, center: [0, 0, 0], radius: 1, material: m}
  - {type: plane, point: [0, -1, 0], normal: [0, 1, 0], material: m}
output: {width: 32, height: 32}
)");
    for (float v : image.pixels) EXPECT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace illum
