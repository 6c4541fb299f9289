// SPDX-License-Identifier: Apache-2.0
// `explainPixel`: its numbers against values worked out by hand from docs/model.md (the
// lecture's worked example, SPEC §11, with depth cueing, attenuation, a mirror, glass with and
// without Schlick's factor, and a dissolved surface), and its final value against the rendered
// image, exactly, at one sample per pixel.

#include "illum/render/explain.h"

#include <cctype>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "illum/io/scene_yaml.h"
#include "illum/render/renderer.h"

namespace illum {
namespace {

class ExplainLecture : public ::testing::TestWithParam<const char*> {};

TEST_P(ExplainLecture, TotalEqualsTheRenderedPixel) {
    const std::string path = std::string(ILLUM_SOURCE_DIR) + "/examples/" + GetParam() + ".yaml";
    const Scene scene(
        loadSceneFile(path, {"output.width=64", "output.height=36", "output.samples=1"}));
    const Image image = render(scene);
    int hits = 0;
    for (int y = 1; y < 36; y += 5) {
        for (int x = 2; x < 64; x += 7) {
            const PixelExplanation e = explainPixel(scene, x, y);
            const float* p = image.at(x, y);
            // The renderer's own path: the same floats.
            EXPECT_EQ(static_cast<float>(e.final.r), p[0]) << GetParam() << " " << x << "," << y;
            EXPECT_EQ(static_cast<float>(e.final.g), p[1]) << GetParam() << " " << x << "," << y;
            EXPECT_EQ(static_cast<float>(e.final.b), p[2]) << GetParam() << " " << x << "," << y;
            if (!e.hit) continue;
            ++hits;
            // The double breakdown, carried through the combining step, is the float pixel.
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(e.afterDepthCue[c], e.final[c], 2e-5 * (1.0 + std::fabs(e.final[c])))
                    << GetParam() << " " << x << "," << y;
        }
    }
    EXPECT_GT(hits, 0) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Scenes, ExplainLecture,
                         ::testing::Values("lecture/phong-grid", "lecture/ambient-only",
                                           "lecture/diffuse-only", "lecture/ambient-diffuse",
                                           "lecture/attenuation", "lecture/attenuation-faces",
                                           "lecture/phong-vs-blinn", "lecture/rgb",
                                           "lecture/depth-cue", "lecture/refraction", "mirror",
                                           "meshes", "obj/illum-models"),
                         [](const auto& param) {
                             std::string n = param.param;
                             for (char& c : n)
                                 c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                             return n;
                         });

// The worked example of SPEC §11 as a scene: the floor y = 0 seen from (0, 5, 5) by a 1 × 1
// image, whose one ray (through the image centre, SPEC §9.2) meets P = (0, 0, 0); the light at
// (0, 5, 0) straight above; ka = 0.1, kd = 0.45, ks = 0.5, n = 27, Ia = Ip = 1, and Od =
// (1, 0.5, 0.25) so that every channel differs. By hand: L = (0, 1, 0), d = 5, N·L = 1,
// R = (0, 1, 0), V = (0, 1, 1)/√2, R·V = 1/√2; ambient = 0.1·Od; diffuse = 0.45·Od;
// specular = 0.5·(1/√2)^27 = 0.5·2^−13.5 = 4.315837e-5 (Os = 1); I = 0.55·Od + 4.315837e-5.
std::string floorScene(const std::string& material, const std::string& extra = "",
                       const std::string& light = "") {
    return "camera: {eye: [0, 5, 5], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 30}\n"
           "ambient: 1\n"
           "background: [0.1, 0.2, 0.3]\n"
           "lights:\n"
           "  - {type: point, position: [0, 5, 0], intensity: 1" +
           light +
           "}\n"
           "materials:\n"
           "  m: {ka: 0.1, kd: 0.45, ks: 0.5, n: 27, color: [1, 0.5, 0.25]" +
           material +
           "}\n"
           "objects:\n"
           "  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: m}\n"
           "model: {shadows: true, max_depth: 4}\n"
           "output: {width: 1, height: 1}\n" +
           extra;
}

constexpr double kSpecular = 4.315837287515538e-05;  // 0.5·2^−13.5
constexpr double kOd[3] = {1.0, 0.5, 0.25};
constexpr double kBackground[3] = {0.1, 0.2, 0.3};
constexpr double kTol = 2e-6;  // Embree's float t puts P within about 1e-6 of the origin

PixelExplanation explainFloor(const std::string& text) {
    const Scene scene(loadSceneString(text, "floor.yaml"));
    return explainPixel(scene, 0, 0);
}

TEST(ExplainByHand, TheLecturesWorkedExample) {
    const PixelExplanation e = explainFloor(floorScene(""));
    ASSERT_TRUE(e.hit);
    EXPECT_NEAR(e.distance, std::sqrt(50.0), 1e-5);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(e.surface.position[c], 0.0, kTol);
        EXPECT_NEAR(e.surface.normal[c], c == 1 ? 1.0 : 0.0, 1e-12);
        EXPECT_NEAR(e.breakdown.toViewer[c], c == 0 ? 0.0 : 1.0 / std::sqrt(2.0), kTol);
    }
    ASSERT_EQ(e.lights.size(), 1u);
    const LightTerms& t = e.lights[0];
    EXPECT_NEAR(t.distance, 5.0, kTol);
    EXPECT_DOUBLE_EQ(t.attenuation, 1.0);
    EXPECT_NEAR(t.nDotL, 1.0, kTol);
    EXPECT_NEAR(t.rDotV, 0.7071067811865476, kTol);
    EXPECT_NEAR(t.nDotH, 0.9238795325112867, kTol);  // cos 22.5°
    const double expected[3] = {0.5500431583728752, 0.2750431583728752, 0.13754315837287517};
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(e.breakdown.ambient[c], 0.1 * kOd[c], 1e-12);
        EXPECT_NEAR(t.diffuse[c], 0.45 * kOd[c], 1e-5);
        EXPECT_NEAR(t.specular[c], kSpecular, 1e-8);
        EXPECT_NEAR(e.breakdown.total[c], expected[c], 1e-5);
        EXPECT_NEAR(e.composite[c], expected[c], 1e-5);
        EXPECT_NEAR(e.afterDepthCue[c], expected[c], 1e-5);
        EXPECT_NEAR(e.final[c], expected[c], 1e-5);
    }
    // SPEC §9.4: 8-bit sRGB, 255·(1.055·I^(1/2.4) − 0.055) = 195.69, 143.09, 103.68.
    EXPECT_EQ(e.final8[0], 196);
    EXPECT_EQ(e.final8[1], 143);
    EXPECT_EQ(e.final8[2], 104);
    EXPECT_FALSE(e.secondary);
    EXPECT_FALSE(e.depthCueScale.has_value());
}

TEST(ExplainByHand, DepthCueing) {
    // SPEC §6: front 5, back 10, sf = 1, sb = 0; depth along the view axis √50 = 7.0711:
    // s0 = sb + (z0 − zb)(sf − sb)/(zf − zb) = (−7.0711 + 10)/(−5 + 10) = 0.585786;
    // I' = s0·I + (1 − s0)·Idc with Idc = (0.2, 0.3, 0.4).
    const PixelExplanation e = explainFloor(
        floorScene("", "depth_cue: {front: 5, back: 10, sf: 1, sb: 0, color: [0.2, 0.3, 0.4]}\n"));
    ASSERT_TRUE(e.depthCueScale.has_value());
    EXPECT_NEAR(*e.depth, 7.0710678118654755, 1e-5);
    EXPECT_NEAR(*e.depthCueScale, 0.5857864376269049, 1e-6);
    const double expected[3] = {0.40505053475891706, 0.2853806206488277, 0.24625634171243782};
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(e.composite[c], 0.55 * kOd[c] + kSpecular, 1e-5);
        EXPECT_NEAR(e.afterDepthCue[c], expected[c], 1e-5);
        EXPECT_NEAR(e.final[c], expected[c], 1e-5);
    }
}

TEST(ExplainByHand, QuadraticAttenuation) {
    // SPEC §4.1: f_att = 1/d² = 1/25: diffuse 0.45·0.04·Od = 0.018·Od, specular 0.04·4.3158e-5.
    const PixelExplanation e = explainFloor(floorScene("", "", ", attenuation: quadratic"));
    EXPECT_NEAR(e.lights[0].attenuation, 0.04, 1e-7);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(e.breakdown.diffuse[c], 0.018 * kOd[c], 1e-7);
        EXPECT_NEAR(e.breakdown.specular[c], 1.7263349150062153e-06, 1e-9);
        EXPECT_NEAR(e.final[c], 0.1 * kOd[c] + 0.018 * kOd[c] + 1.7263349150062153e-06, 1e-6);
    }
}

TEST(ExplainByHand, AMirrorAddsKrTimesWhatItReflects) {
    // SPEC §7.1, §7.3: D = (0, −1, −1)/√2 reflects to (0, 1, −1)/√2, which meets nothing: the
    // background. local + kr·I(reflected) with kr = 0.5.
    const PixelExplanation e = explainFloor(floorScene(", kr: 0.5"));
    ASSERT_TRUE(e.secondary);
    EXPECT_NEAR(e.reflectedDirection.x, 0.0, 1e-12);
    EXPECT_NEAR(e.reflectedDirection.y, 0.7071067811865476, 1e-6);
    EXPECT_NEAR(e.reflectedDirection.z, -0.7071067811865476, 1e-6);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(e.reflected[c], 0.5 * kBackground[c], 1e-12);
        EXPECT_NEAR(e.transmitted[c], 0.0, 1e-12);
        EXPECT_NEAR(e.final[c], 0.55 * kOd[c] + kSpecular + 0.5 * kBackground[c], 1e-5);
    }
}

TEST(ExplainByHand, GlassRefractsBySnellsLaw) {
    // SPEC §7.2: entering from air, η = 1/1.5, c = −N·D = 1/√2:
    // T = ηD + (ηc − sqrt(1 − η²(1 − c²)))N = (0, −0.881917, −0.471405); the ray then meets
    // nothing below the floor. kt·Tc·I(transmitted) with kt = 0.8, Tc = (1, 0.5, 0.5).
    const PixelExplanation e =
        explainFloor(floorScene(", kt: 0.8, ior: 1.5, transmission_color: [1, 0.5, 0.5]"));
    ASSERT_TRUE(e.secondary);
    EXPECT_TRUE(e.entering);
    EXPECT_FALSE(e.totalInternalReflection);
    EXPECT_NEAR(e.eta, 1.0 / 1.5, 1e-12);
    EXPECT_NEAR(e.transmittedDirection.x, 0.0, 1e-12);
    EXPECT_NEAR(e.transmittedDirection.y, -0.8819171036881968, 1e-6);
    EXPECT_NEAR(e.transmittedDirection.z, -0.4714045207910316, 1e-6);
    const double tc[3] = {1.0, 0.5, 0.5};
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(e.transmitted[c], 0.8 * tc[c] * kBackground[c], 1e-12);
        EXPECT_NEAR(e.final[c], 0.55 * kOd[c] + kSpecular + 0.8 * tc[c] * kBackground[c], 1e-5);
    }
}

TEST(ExplainByHand, SchlicksFactorSplitsGlassIntoMirrorAndWindow) {
    // SPEC §7.4: F0 = ((1 − 1.5)/(1 + 1.5))² = 0.04, F = F0 + (1 − F0)(1 − 1/√2)^5 = 0.0420693;
    // reflected (kr + kt)·F·I(R), transmitted kt·(1 − F)·Tc·I(T), both rays the background.
    const PixelExplanation e = explainFloor(floorScene(
        ", kr: 0.1, kt: 0.8, ior: 1.5, transmission_color: [1, 0.5, 0.5], fresnel: schlick"));
    const double reflected[3] = {0.003786234581193513, 0.007572469162387026, 0.011358703743580539};
    const double transmitted[3] = {0.07663445815005021, 0.07663445815005021, 0.11495168722507532};
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(e.reflected[c], reflected[c], 1e-7);
        EXPECT_NEAR(e.transmitted[c], transmitted[c], 1e-7);
        EXPECT_NEAR(e.final[c], 0.55 * kOd[c] + kSpecular + reflected[c] + transmitted[c], 1e-5);
    }
}

TEST(ExplainByHand, ADissolvedSurfaceBlendsWithWhatLiesBehind) {
    // MTL's dissolve, SPEC §7.3: d·I(surface) + (1 − d)·I(behind), d = 0.25, behind the
    // background.
    const PixelExplanation e = explainFloor(floorScene(", opacity: 0.25"));
    EXPECT_DOUBLE_EQ(e.factors.opacity, 0.25);
    const double expected[3] = {0.2125107895932188, 0.21876078959321882, 0.2593857895932188};
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(e.behind[c], kBackground[c], 1e-12);
        EXPECT_NEAR(e.composite[c], expected[c], 1e-5);
        EXPECT_NEAR(e.final[c], expected[c], 1e-5);
    }
}

TEST(Explain, OutsideTheImageIsAnError) {
    const Scene scene(
        loadSceneString(defaultSceneText(), "g.yaml", {"output.width=10", "output.height=10"}));
    EXPECT_THROW(explainPixel(scene, 10, 0), Error);
    EXPECT_THROW(explainPixel(scene, 0, -1), Error);
}

}  // namespace
}  // namespace illum
