// SPDX-License-Identifier: Apache-2.0
#include "illum/io/animated_scene.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "illum/io/scene_yaml.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"

namespace illum {
namespace {

// Values worked by hand from the formulas of docs/animation.md, "Interpolation".
TEST(Interpolation, LinearStepAndHolds) {
    const std::vector<double> times = {0.0, 2.0};
    const std::vector<std::vector<double>> values = {{0.0, 4.0}, {10.0, -4.0}};
    EXPECT_EQ(interpolate(Interpolation::linear, times, values, 0.5),
              (std::vector<double>{2.5, 2.0}));
    EXPECT_EQ(interpolate(Interpolation::step, times, values, 1.999),
              (std::vector<double>{0.0, 4.0}));
    EXPECT_EQ(interpolate(Interpolation::step, times, values, 2.0),
              (std::vector<double>{10.0, -4.0}));
    // Before the first key and after the last, the end keys hold.
    const std::vector<double> late = {1.0, 3.0};
    EXPECT_EQ(interpolate(Interpolation::linear, late, values, 0.25), values[0]);
    EXPECT_EQ(interpolate(Interpolation::smooth, late, values, 3.5), values[1]);
}

TEST(Interpolation, SmoothIsMonotoneCubicHermite) {
    // Two keys: zero tangents at the ends, p(s) = 3s² − 2s³; at s = 1/4: 0.15625.
    EXPECT_DOUBLE_EQ(interpolate(Interpolation::smooth, {0.0, 1.0}, {{0.0}, {1.0}}, 0.25).front(),
                     0.15625);
    // Keys (0, 0), (1, 1), (3, 2): at t = 1 the slopes are 1 and 1/2, h0 = 1, h1 = 2, so
    // w1 = 2h1 + h0 = 5, w2 = h1 + 2h0 = 4 and m = 9 / (5/1 + 4/0.5) = 9/13; the end's m = 0.
    // At t = 2 (s = 1/2 on [1, 3], h = 2): 0.5·1 + 0.125·2·(9/13) + 0.5·2 − 0.125·2·0 = 87/52.
    const std::vector<double> times = {0.0, 1.0, 3.0};
    const std::vector<std::vector<double>> values = {{0.0}, {1.0}, {2.0}};
    EXPECT_NEAR(interpolate(Interpolation::smooth, times, values, 2.0).front(), 87.0 / 52.0, 1e-15);
    // No overshoot: a plateau stays flat and the values stay within the keys'.
    const std::vector<std::vector<double>> plateau = {{0.0}, {1.0}, {1.0}};
    for (double t = 0.0; t <= 3.0; t += 0.01) {
        const double v = interpolate(Interpolation::smooth, times, plateau, t).front();
        EXPECT_GE(v, 0.0);
        EXPECT_LE(v, 1.0);
        if (t >= 1.0) {
            EXPECT_DOUBLE_EQ(v, 1.0);
        }
    }
}

const char* kAnimated = R"(animation: {duration: 2, fps: 4}
camera: {eye: [0, 0, 20], look_at: [0, 0, 0]}
lights:
  - {type: point, position: {keys: [[0, [-6, 4, 0]], [2, [6, 4, 0]]]}, intensity: 1}
materials:
  shiny: {kd: 0.45, ks: {keys: [[0, 0.1], [1, 0.5]], interpolation: step}, n: 27}
model: {specular: {keys: [[0, phong], [1.5, blinn]], interpolation: step}}
objects:
  - {type: sphere, center: [0, 0, 0], radius: 1, material: shiny}
  - {type: box, min: [-1, -1, -1], max: [1, 1, 1], transform: [{translate: {keys: [[0, [0, 0, 0]], [2, [0, 2, 0]]], interpolation: smooth}}]}
)";

TEST(AnimatedScene, ValuesAtATime) {
    const AnimatedScene a = AnimatedScene::fromString(kAnimated, "anim.yaml");
    ASSERT_TRUE(a.animated());
    EXPECT_EQ(a.animation().frameCount(), 9);  // t = 0, 0.25, ..., 2: both ends
    EXPECT_EQ(a.animatedPaths(),
              (std::vector<std::string>{"lights.0.position", "materials.shiny.ks", "model.specular",
                                        "objects.1.transform.0.translate"}));
    const SceneDescription s = a.at(0.5);
    EXPECT_EQ(s.lights[0].position, Vec3(-3, 4, 0));
    EXPECT_EQ(s.materials[0].specular, Rgb(0.1));
    EXPECT_EQ(s.model.specularModel, SpecularModel::phong);
    EXPECT_FALSE(s.objects[0].dynamic);
    EXPECT_TRUE(s.objects[1].dynamic);
    // Smooth from 0 to 2 over [0, 2]: s = 1/4 gives 2·0.15625.
    EXPECT_DOUBLE_EQ(s.objects[1].transform[3][1], 0.3125);
    const SceneDescription end = a.at(2.0);
    EXPECT_EQ(end.lights[0].position, Vec3(6, 4, 0));
    EXPECT_EQ(end.materials[0].specular, Rgb(0.5));
    EXPECT_EQ(end.model.specularModel, SpecularModel::blinn);
    EXPECT_EQ(end.name, "anim");
    // The same time twice gives the same scene; a time outside the animation is an error.
    EXPECT_EQ(a.at(0.5).lights[0].position, s.lights[0].position);
    EXPECT_THROW(a.at(2.5), Error);
    EXPECT_THROW(a.at(-0.1), Error);
}

TEST(AnimatedScene, LoopLeavesOutTheLastFrame) {
    AnimationSettings settings;
    settings.duration = 2.0;
    settings.fps = 4.0;
    EXPECT_EQ(settings.frameCount(), 9);
    settings.loop = true;
    EXPECT_EQ(settings.frameCount(), 8);
    EXPECT_DOUBLE_EQ(settings.timeOf(3), 0.75);
    // A duration that is no whole number of frames: the frames within it, the last before it.
    settings.duration = 0.99;
    settings.fps = 24.0;
    settings.loop = false;
    EXPECT_EQ(settings.frameCount(), 24);  // t = 0 ... 23/24 = 0.958
    settings.loop = true;
    EXPECT_EQ(settings.frameCount(), 24);
    // 0.1 × 30 is 3.0000000000000004 in doubles: still 3 frame steps.
    settings.duration = 0.1;
    settings.fps = 30.0;
    settings.loop = false;
    EXPECT_EQ(settings.frameCount(), 4);
}

TEST(AnimatedScene, StillScenesLoadAsBefore) {
    const AnimatedScene a = AnimatedScene::fromString(
        "objects:\n  - {type: sphere, center: [0, 0, 0], radius: 1}\n", "still.yaml");
    EXPECT_FALSE(a.animated());
    EXPECT_EQ(a.animation().frameCount(), 1);
    EXPECT_EQ(a.at(0.0).objects.size(), 1u);
    EXPECT_THROW(a.at(0.5), Error);
}

TEST(AnimatedScene, OverridesReplaceOrAddKeys) {
    const AnimatedScene constant =
        AnimatedScene::fromString(kAnimated, "anim.yaml", {"lights.0.position=[1, 2, 3]"});
    EXPECT_EQ(constant.at(1.0).lights[0].position, Vec3(1, 2, 3));
    const AnimatedScene keyed = AnimatedScene::fromString(
        kAnimated, "anim.yaml", {"materials.shiny.n={keys: [[0, 1], [2, 201]]}"});
    EXPECT_EQ(keyed.at(1.0).materials[0].shininess, Rgb(101.0));
}

// The diagnostic for an animated scene, or "" when it loads.
std::string keyedDiagnostic(const std::string& text,
                            const std::vector<std::string>& overrides = {}) {
    try {
        (void)AnimatedScene::fromString(text, "anim.yaml", overrides);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

std::string withLight(const std::string& position) {
    return "animation: {duration: 2, fps: 4}\nlights:\n  - {type: point, position: " + position +
           "}\n";
}

TEST(AnimatedScene, KeyErrorsNameTheirPlace) {
    EXPECT_EQ(keyedDiagnostic(withLight("{keys: [[1, [0, 0, 0]], [0.5, [1, 1, 1]]]}")),
              "anim.yaml:3:54: error: keys must be in increasing time: 0.5 s after 1 s");
    EXPECT_EQ(keyedDiagnostic(withLight("{keys: [[1, [0, 0, 0]], [1, [1, 1, 1]]]}")),
              "anim.yaml:3:54: error: keys must be in increasing time: 1 s after 1 s");
    EXPECT_EQ(keyedDiagnostic(withLight("{keys: [[0, [0, 0, 0]], [3, [1, 1, 1]]]}")),
              "anim.yaml:3:54: error: the key's time 3 s is outside the animation, [0, 2] s");
    EXPECT_EQ(keyedDiagnostic(withLight("{keys: [[0, [0, 0, 0]], [1, [1, 1]]]}")),
              "anim.yaml:3:57: error: every key of 'lights.0.position' has the same shape: 2 "
              "numbers here, 3 numbers in the first key");
    // A shape the reader refuses, at the key's value.
    EXPECT_EQ(keyedDiagnostic(withLight("{keys: [[0, [0, 0]], [1, [1, 1]]]}")),
              "anim.yaml:3:41: error: expected [x, y, z], got a list");
    EXPECT_EQ(keyedDiagnostic(withLight("{keys: [[0, [0, 0, 0]]], interpolation: smoth}")),
              "anim.yaml:3:69: error: unknown value 'smoth' (did you mean 'smooth'?)");
    EXPECT_EQ(keyedDiagnostic(withLight("{keys: [[0, up], [1, down]]}")),
              "anim.yaml:3:41: error: 'up' is not a number: names and flags change only "
              "stepwise (interpolation: step)");
    EXPECT_EQ(keyedDiagnostic("lights:\n  - {type: point, position: {keys: [[0, [0, 0, 0]]]}}\n"),
              "anim.yaml:2:29: error: 'lights.0.position' has keys, but the scene has no "
              "'animation: {duration: SECONDS, fps: N}'");
    EXPECT_EQ(keyedDiagnostic("animation: {duration: 1}\nobjects:\n  - {type: mesh, file: {keys: "
                              "[[0, a.obj], [1, b.obj]], interpolation: step}}\n"),
              "anim.yaml:3:24: error: 'objects.0.file' cannot be animated: keys are for the "
              "camera, lights, materials, model, depth_cue and the objects' placement "
              "(docs/animation.md)");
    EXPECT_EQ(keyedDiagnostic("animation: {duration: 0}\n"),
              "anim.yaml:1:23: error: duration must be in (0, 86400] seconds (got 0)");
    EXPECT_EQ(keyedDiagnostic("animation: {duration: 1, fsp: 3}\n"),
              "anim.yaml:1:26: error: unknown key 'fsp' in animation (did you mean 'fps'?)");
    // An override's keys are checked the same way and name the override.
    EXPECT_EQ(keyedDiagnostic(withLight("[0, 0, 0]"), {"lights.0.intensity={keys: [[0, -1]]}"}),
              "--set lights.0.intensity={keys: [[0, -1]]}:1:13: error: intensity must be >= 0 "
              "(got -1)");
}

TEST(AnimatedScene, AnErrorInBetweenKeysNamesTheTime) {
    const AnimatedScene a = AnimatedScene::fromString(
        "animation: {duration: 1}\n"
        "camera: {eye: {keys: [[0, [0, 0, -5]], [1, [0, 0, 5]]]}, look_at: [0, 0, 0]}\n",
        "anim.yaml");
    try {
        (void)a.at(0.5);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "anim.yaml:2:67: error: look_at must differ from eye (at t = 0.5 s)");
    }
}

TEST(AnimatedScene, ExportKeepsTheKeys) {
    const std::string text = AnimatedScene::fromString(kAnimated, "anim.yaml").exportText();
    const AnimatedScene again = AnimatedScene::fromString(text, "again.yaml");
    EXPECT_EQ(again.animatedPaths().size(), 4u);
    EXPECT_EQ(again.at(0.5).lights[0].position, Vec3(-3, 4, 0));
    // Still scenes load through the same reader: loadSceneString is the scene at time 0.
    EXPECT_EQ(loadSceneString(kAnimated, "anim.yaml").lights[0].position, Vec3(-6, 4, 0));
}

// Frames where only the light moves share the first frame's geometry; a moving sphere builds
// its own.
TEST(AnimatedScene, FramesShareTheGeometryWhereTheObjectsStay) {
    const AnimatedScene a =
        AnimatedScene::fromString(kAnimated, "anim.yaml", {"objects.1.transform=[]"});
    const Scene first(a.at(0.0));
    const Scene next(a.at(0.25), &first);
    EXPECT_TRUE(next.sharesGeometryWith(first));
    const AnimatedScene moving = AnimatedScene::fromString(
        kAnimated, "anim.yaml",
        {"objects.0.center={keys: [[0, [0, 0, 0]], [2, [1, 0, 0]]]}", "objects.1.transform=[]"});
    const Scene start(moving.at(0.0));
    const Scene later(moving.at(0.25), &start);
    EXPECT_FALSE(later.sharesGeometryWith(start));
}

// Ten levels of ten aliases, 10^9 nodes expanded: refused as soon as it is parsed, before any
// walk over the tree (which would see every alias expanded).
TEST(AnimatedScene, NestedAliasesAreRefused) {
    std::string text = "a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
    for (int level = 1; level < 10; ++level) {
        text += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
        for (int i = 0; i < 10; ++i) text += (i ? ", *a" : "*a") + std::to_string(level - 1);
        text += "]\n";
    }
    EXPECT_EQ(keyedDiagnostic(text),
              "anim.yaml:5:45: error: aliases expand to more than 100000 nodes");
    // An override is its own document, refused the same way.
    std::string flow = "[&a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]";
    for (int level = 1; level < 10; ++level) {
        flow += ", &a" + std::to_string(level) + " [";
        for (int i = 0; i < 10; ++i) flow += (i ? ", *a" : "*a") + std::to_string(level - 1);
        flow += "]";
    }
    flow += "]";
    EXPECT_NE(keyedDiagnostic("camera: {eye: [0, 0, 5], look_at: [0, 0, 0]}\n", {"lights=" + flow})
                  .find(": error: aliases expand to more than 100000 nodes"),
              std::string::npos);
}

// A scene's few aliases (a colour, a material) load and render as the same scene spelled out.
TEST(AnimatedScene, AFewAliasesLoadAsSpelledOut) {
    const char* aliased = R"(camera: {eye: [0, 0, 6], look_at: [0, 0, 0]}
lights: [{type: point, position: [2, 3, 4], intensity: &bright 0.9}]
materials:
  red: &red {kd: &warm [0.8, 0.2, 0.1], ks: 0.3, n: 20}
  copy: *red
  tinted: {kd: *warm, ks: 0.1, n: 5}
objects:
  - {type: sphere, center: [-1, 0, 0], radius: 1, material: copy}
  - {type: sphere, center: [1, 0, 0], radius: *bright, material: tinted}
)";
    const char* spelled = R"(camera: {eye: [0, 0, 6], look_at: [0, 0, 0]}
lights: [{type: point, position: [2, 3, 4], intensity: 0.9}]
materials:
  red: {kd: [0.8, 0.2, 0.1], ks: 0.3, n: 20}
  copy: {kd: [0.8, 0.2, 0.1], ks: 0.3, n: 20}
  tinted: {kd: [0.8, 0.2, 0.1], ks: 0.1, n: 5}
objects:
  - {type: sphere, center: [-1, 0, 0], radius: 1, material: copy}
  - {type: sphere, center: [1, 0, 0], radius: 0.9, material: tinted}
)";
    RenderOptions options;
    options.width = 16;
    options.height = 12;
    options.threads = 1;
    const Image a = render(Scene(AnimatedScene::fromString(aliased, "a.yaml").at(0.0)), options);
    const Image b = render(Scene(AnimatedScene::fromString(spelled, "b.yaml").at(0.0)), options);
    EXPECT_EQ(a.pixels, b.pixels);
    EXPECT_NE(a.pixels, Image(16, 12).pixels);  // something was lit
    EXPECT_EQ(loadSceneString(aliased, "a.yaml").materials.size(), 3u);
}

}  // namespace
}  // namespace illum
