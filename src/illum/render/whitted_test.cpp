// SPDX-License-Identifier: Apache-2.0
// Mirrors and glass, end to end: a parallel-sided slab shifts what is behind it by the amount
// Snell's law gives (worked out here by hand), and a mirror returns kr times what it sees.

#include <cmath>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "illum/io/scene_yaml.h"
#include "illum/render/renderer.h"

namespace illum {
namespace {

Image renderText(const std::string& text) {
    return render(Scene(loadSceneString(text, "whitted.yaml")));
}

TEST(Glass, SlabShiftsTheViewByTheSnellOffset) {
    // An orthographic camera looks down −z at a backdrop that is black for x < 0 and white for
    // x > 0. A glass slab (η = 1.5, 1 thick) turned 30° about y sits in between: each ray leaves
    // it parallel to where it entered, shifted sideways, so the black/white edge moves.
    constexpr int kWidth = 800, kHeight = 40;
    const std::string scene = fmt::format(R"(
camera: {{type: orthographic, eye: [0, 0, 10], look_at: [0, 0, 0], up: [0, 1, 0], height: 1}}
ambient: 1
background: [0, 0, 0]
materials:
  glass: {{ka: 0, kd: 0, ks: 0, kt: 1, ior: 1.5}}
  white: {{ka: 1, kd: 0}}
  black: {{ka: 0, kd: 0}}
objects:
  - {{type: box, min: [-20, -20, -0.5], max: [20, 20, 0.5], material: glass, transform: [{{rotate: [0, 1, 0, 30]}}]}}
  - {{type: box, min: [-40, -40, -6.1], max: [0, 40, -6], material: black}}
  - {{type: plane, point: [0, 0, -7], normal: [0, 0, 1], material: white}}
output: {{width: {}, height: {}, encoding: linear}}
)",
                                          kWidth, kHeight);
    const Image image = renderText(scene);

    // By hand: the slab's normal is (sin 30°, 0, cos 30°); the ray D = (0, 0, −1) meets it at
    // θi = 30°, refracts to sin θr = sin 30°/1.5, and leaves shifted sideways (perpendicular to
    // D, in x) by t·sin(θi − θr)/cos θr. The normal leans towards +x, so the refracted ray bends
    // towards −x inside the glass: what a ray from x0 sees lies at x0 − shift.
    const double ti = 30.0 * M_PI / 180.0;
    const double tr = std::asin(std::sin(ti) / 1.5);
    const double shift = 1.0 * std::sin(ti - tr) / std::cos(tr);  // 0.1938
    // The edge is seen where x0 − shift = 0: at x0 = shift. Find the first white column.
    const double halfWidth = 0.5 * kWidth / kHeight;  // height/2 · W/H
    int firstWhite = -1;
    for (int x = 0; x < kWidth && firstWhite < 0; ++x)
        if (image.at(x, kHeight / 2)[0] > 0.5f) firstWhite = x;
    ASSERT_GE(firstWhite, 0);
    const double x0 = (2.0 * (firstWhite + 0.5) / kWidth - 1.0) * halfWidth;
    const double pixel = 2.0 * halfWidth / kWidth;
    EXPECT_NEAR(x0, shift, pixel) << "edge at " << x0 << ", expected " << shift;
    // Through the slab the white is attenuated by nothing (kt = 1, no Fresnel): exactly 1.
    EXPECT_FLOAT_EQ(image.at(kWidth - 10, kHeight / 2)[0], 1.0f);
}

TEST(Mirror, ReturnsKrTimesWhatItSees) {
    const std::string scene = R"(
camera: {type: orthographic, eye: [0, 0, 10], look_at: [0, 0, 0], up: [0, 1, 0], height: 2}
background: [0.2, 0.4, 0.6]
materials:
  mirror: {ka: 0, kd: 0, kr: 0.5}
objects:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: mirror}
output: {width: 8, height: 8, encoding: linear}
)";
    // The reflected ray goes back up +z and leaves the scene: 0.5 × the background.
    const Image image = renderText(scene);
    EXPECT_NEAR(image.at(3, 3)[0], 0.1, 1e-6);
    EXPECT_NEAR(image.at(3, 3)[1], 0.2, 1e-6);
    EXPECT_NEAR(image.at(3, 3)[2], 0.3, 1e-6);
    // With max_depth 0 no secondary ray is traced: the mirror's local terms alone (zero).
    const Image flat = renderText(std::string(scene) + "model: {max_depth: 0}\n");
    EXPECT_EQ(flat.at(3, 3)[0], 0.0f);
}

TEST(Glass, TotalInternalReflectionSendsTheTransmissionToTheReflection) {
    // A ray enters a glass sphere's top and meets its inside wall beyond the critical angle
    // only for grazing paths; simplest to check at the scene level that nothing is lost:
    // a fully transmissive sphere in a uniformly coloured world looks that colour everywhere.
    const Image image = renderText(R"(
camera: {eye: [0, 0, 6], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 30}
background: [0.3, 0.6, 0.9]
materials:
  glass: {ka: 0, kd: 0, ks: 0, kt: 1, ior: 1.5}
objects:
  - {type: sphere, center: [0, 0, 0], radius: 1, material: glass}
model: {max_depth: 12}
output: {width: 48, height: 48, encoding: linear}
)");
    int checked = 0;
    for (int y = 10; y < 38; ++y)
        for (int x = 10; x < 38; ++x) {
            const float* p = image.at(x, y);
            // Energy is kept by refraction and by TIR alike (kr + kt = 1), up to the depth cap.
            if (std::fabs(p[0] - 0.3f) > 1e-3f && p[0] != 0.0f) ADD_FAILURE() << x << "," << y;
            checked += p[0] != 0.0f ? 1 : 0;
        }
    EXPECT_GT(checked, 500);
}

}  // namespace
}  // namespace illum
