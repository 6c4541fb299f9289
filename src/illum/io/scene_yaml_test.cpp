// SPDX-License-Identifier: Apache-2.0
#include "illum/io/scene_yaml.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace illum {
namespace {

// The diagnostic for a scene, or "" when it loads.
std::string sceneDiagnostic(const std::string& text,
                            const std::vector<std::string>& overrides = {}) {
    try {
        loadSceneString(text, "scene.yaml", overrides);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

const char* kMinimal =
    "materials:\n"
    "  shiny: {kd: 0.45, ks: 0.5, n: 27}\n"
    "objects:\n"
    "  - {type: sphere, center: [0, 0, 0], radius: 1, material: shiny}\n";

TEST(SceneYaml, ReadsTheCoreShape) {
    const SceneDescription s = loadSceneString(R"(
camera: {eye: [0, 0, 20], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 23.14}
ambient: [1, 0.5, 0.25]
background: [0.1, 0.2, 0.3]
lights:
  - {type: point, position: [-10, 10, 15], intensity: 1.0, attenuation: none}
  - {type: point, position: [0, 5, 5], intensity: [1, 0.9, 0.8], attenuation: polynomial, kc: 1, kl: 0.05, kq: 0.01}
  - {type: directional, direction: [0, -1, -1], intensity: 0.5}
  - {type: spot, position: [0, 5, 0], direction: [0, -1, 0], cutoff: 30, exponent: 8, intensity: 1}
materials:
  shiny: {ka: 0.1, kd: 0.45, ks: 0.5, n: 27, color: [1, 1, 1], specular_color: [1, 1, 1]}
  dull: {kd: [0.2, 0.3, 0.4]}
objects:
  - {type: sphere, center: [0, 0, 0], radius: 1, material: shiny}
  - {type: plane, point: [0, -1, 0], normal: [0, 2, 0], material: dull}
  - {type: box, min: [-1, -1, -1], max: [1, 1, 1], material: shiny, transform: [{rotate: [0, 1, 0, 90]}, {translate: [2, 0, 0]}]}
model: {specular: blinn, viewer: infinite, terms: [ambient, diffuse], shadows: true}
depth_cue: {front: 10, back: 40, sf: 1, sb: 0, color: [0.6, 0.6, 0.7]}
output: {width: 320, height: 200, samples: 4, encoding: linear}
)",
                                               "s.yaml");
    EXPECT_EQ(s.name, "s");
    EXPECT_DOUBLE_EQ(s.camera.fovY, 23.14);
    EXPECT_EQ(s.ambient, Rgb(1, 0.5, 0.25));
    ASSERT_EQ(s.lights.size(), 4u);
    EXPECT_EQ(s.lights[1].attenuation, AttenuationMode::polynomial);
    EXPECT_DOUBLE_EQ(s.lights[1].linear, 0.05);
    EXPECT_EQ(s.lights[2].type, LightType::directional);
    EXPECT_NEAR(s.lights[2].direction.y, -1.0 / std::sqrt(2.0), 1e-15);
    EXPECT_DOUBLE_EQ(s.lights[3].cutoffDegrees, 30.0);
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_EQ(s.materials[1].ambient, Rgb(0.2, 0.3, 0.4));  // ka = kd when absent
    ASSERT_EQ(s.objects.size(), 3u);
    EXPECT_EQ(s.objects[1].normal, Vec3(0, 1, 0));
    EXPECT_EQ(s.objects[1].material, 1);
    // rotate 90° about y, then translate: (1, 0, 0) → (0, 0, −1) → (2, 0, −1).
    const glm::dvec4 moved = s.objects[2].transform * glm::dvec4(1, 0, 0, 1);
    EXPECT_NEAR(moved.x, 2.0, 1e-12);
    EXPECT_NEAR(moved.z, -1.0, 1e-12);
    EXPECT_EQ(s.model.specularModel, SpecularModel::blinn);
    EXPECT_FALSE(s.model.specular);
    EXPECT_TRUE(s.infiniteViewer);
    EXPECT_TRUE(s.shadows);
    ASSERT_TRUE(s.depthCue);
    EXPECT_DOUBLE_EQ(s.depthCue->back, 40.0);
    EXPECT_EQ(s.output.width, 320);
    EXPECT_EQ(s.output.samples, 4);
    EXPECT_EQ(s.output.encoding, Encoding::linear);
}

TEST(SceneYaml, Defaults) {
    const SceneDescription s = loadSceneString(kMinimal, "scene.yaml");
    EXPECT_EQ(s.camera.eye, Vec3(0, 0, 20));
    EXPECT_EQ(s.ambient, Rgb(1.0));
    EXPECT_EQ(s.background, Rgb(0.0));
    EXPECT_EQ(s.output.width, 1920);
    EXPECT_EQ(s.output.height, 1080);
    EXPECT_EQ(s.output.samples, 1);
    EXPECT_EQ(s.output.encoding, Encoding::srgb);
    EXPECT_EQ(s.materials[0].ambient, Rgb(0.45));
    EXPECT_FALSE(s.depthCue);
    EXPECT_FALSE(s.shadows);
}

TEST(SceneYaml, ObjectWithoutMaterialGetsTheDefault) {
    const SceneDescription s = loadSceneString(
        "objects:\n  - {type: sphere, center: [0, 0, 0], radius: 1}\n", "scene.yaml");
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materialNames[0], "(default)");
}

// A bad scene, the text its error must point at (the first occurrence of `at`, or the end of
// the text when `at` is empty) and the message after "file:line:col: error: ".
struct BadScene {
    const char* name;
    const char* text;
    const char* at;
    const char* message;
};

// "scene.yaml:L:C" of the first occurrence of `at` in `text`, counted here by hand.
std::string positionOf(const std::string& text, const std::string& at) {
    const std::size_t offset = at.empty() ? text.size() : text.find(at);
    int line = 1;
    int column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "scene.yaml:" + std::to_string(line) + ":" + std::to_string(column);
}

class SceneYamlErrors : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneYamlErrors, NamesFileLineColumn) {
    const BadScene& bad = GetParam();
    EXPECT_EQ(sceneDiagnostic(bad.text), positionOf(bad.text, bad.at) + ": error: " + bad.message);
}

std::string badSceneName(const ::testing::TestParamInfo<BadScene>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(
    Cases, SceneYamlErrors,
    ::testing::Values(
        BadScene{"Syntax", "camera: {eye: [0, 0, 20]\n", "", "end of map flow not found"},
        BadScene{"UnknownTopLevelKey", "camra: {eye: [0, 0, 1]}\n", "camra",
                 "unknown key 'camra' in scene (did you mean 'camera'?)"},
        BadScene{"UnknownMaterialKey", "materials:\n  m: {kd: 0.5, shininess: 3}\n", "shininess",
                 "unknown key 'shininess' in material (expected one of: ka, kd, ks, n, color, "
                 "specular_color, kr, kt, ior, transmission_color, emission, opacity, fresnel, "
                 "specular_weight, map_ka, map_kd, map_ks, map_d, map_ke)"},
        BadScene{"UnknownLightKeyNearMiss", "lights:\n  - {type: point, postion: [0, 1, 0]}\n",
                 "postion", "unknown key 'postion' in point light (did you mean 'position'?)"},
        BadScene{"DirectionOnPointLight",
                 "lights:\n  - {type: point, position: [0, 1, 0], direction: [0, -1, 0]}\n",
                 "direction",
                 "unknown key 'direction' in point light (expected one of: type, intensity, "
                 "position, attenuation, kc, kl, kq)"},
        BadScene{"WrongType", "ambient: bright\n", "bright", "expected a number, got 'bright'"},
        BadScene{"WrongVectorLength", "camera: {eye: [0, 20]}\n", "[0, 20]",
                 "expected [x, y, z], got a list"},
        BadScene{"NegativeKd", "materials:\n  m: {kd: -0.5}\n", "-0.5",
                 "kd must be >= 0 (got -0.5)"},
        BadScene{"NegativeExponent", "materials:\n  m: {kd: 0.5, n: -1}\n", "-1",
                 "n must be >= 0 (got -1)"},
        BadScene{"NanCoefficient", "materials:\n  m: {ks: .nan}\n", ".nan",
                 "'.nan' is not a finite number"},
        BadScene{"FovOutOfRange", "camera: {fov_y: 180}\n", "180",
                 "fov_y must be in (0, 180) degrees (got 180)"},
        BadScene{"UpParallelToView",
                 "camera: {eye: [0, 5, 0], look_at: [0, 0, 0], up: [0, 1, 0]}\n", "[0, 1, 0]",
                 "up must not be zero or parallel to the view direction"},
        BadScene{"ZeroWidth", "output: {width: 0}\n", "0}",
                 "width must be in [1, 65536] pixels (got 0)"},
        BadScene{"SamplesNotSquare", "output: {samples: 3}\n", "3}",
                 "samples must be a square k*k in [1, 1024] (1, 4, 9, 16, ...), got 3"},
        BadScene{"UndefinedMaterial",
                 "materials:\n  shiny: {kd: 0.5}\nobjects:\n"
                 "  - {type: sphere, center: [0, 0, 0], radius: 1, material: shiny2}\n",
                 "shiny2", "undefined material 'shiny2' (did you mean 'shiny'?)"},
        BadScene{"ZeroRadius", "objects:\n  - {type: sphere, center: [0, 0, 0], radius: 0}\n", "0}",
                 "radius must be > 0"},
        BadScene{"UnknownObjectType", "objects:\n  - {type: cylinder, min: [0, 0, 0]}\n",
                 "cylinder",
                 "unknown value 'cylinder' (expected one of: sphere, plane, box, mesh, "
                 "icosphere, torus, cube)"},
        BadScene{"BoxInsideOut", "objects:\n  - {type: box, min: [1, 1, 1], max: [0, 2, 2]}\n",
                 "[0, 2, 2]", "max must be greater than min on every axis"},
        BadScene{"BadAttenuation",
                 "lights:\n  - {type: point, position: [0, 1, 0], attenuation: cubic}\n", "cubic",
                 "unknown value 'cubic' (expected one of: none, linear, quadratic, polynomial)"},
        BadScene{"DepthCueBackBeforeFront", "depth_cue: {front: 10, back: 5}\n", "5}",
                 "back (5) must be greater than front (10)"}),
    badSceneName);

TEST(SceneYaml, OverridesReplaceValues) {
    const SceneDescription s =
        loadSceneString(kMinimal, "scene.yaml",
                        {"materials.shiny.n=200", "objects.0.radius=2", "output.width=64",
                         "camera.eye=[1, 2, 30]", "lights=[{position: [0, 9, 0]}]"});
    EXPECT_EQ(s.materials[0].shininess, Rgb(200.0));
    EXPECT_DOUBLE_EQ(s.objects[0].radius, 2.0);
    EXPECT_EQ(s.output.width, 64);
    EXPECT_EQ(s.camera.eye, Vec3(1, 2, 30));
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.lights[0].position, Vec3(0, 9, 0));
}

TEST(SceneYaml, OverrideErrorsNameTheOverride) {
    EXPECT_EQ(sceneDiagnostic(kMinimal, {"materials.shiny.n=-1"}),
              "--set materials.shiny.n=-1:1:1: error: n must be >= 0 (got -1)");
    EXPECT_EQ(sceneDiagnostic(kMinimal, {"objects.3.radius=2"}),
              "--set objects.3.radius=2: error: 'objects' has 1 entries, numbered from 0; there "
              "is no '3'");
    EXPECT_EQ(sceneDiagnostic(kMinimal, {"materials.shiny.shininess=3"}),
              "--set materials.shiny.shininess=3:1:1: error: unknown key 'shininess' in "
              "material (expected one of: ka, kd, ks, n, color, specular_color, kr, kt, ior, "
              "transmission_color, emission, opacity, fresnel, specular_weight, map_ka, map_kd, "
              "map_ks, map_d, map_ke)");
    EXPECT_EQ(sceneDiagnostic(kMinimal, {"model.shadows=maybe"}),
              "--set model.shadows=maybe:1:1: error: expected true or false, got 'maybe'");
    EXPECT_EQ(sceneDiagnostic(kMinimal, {"novalue"}),
              "--set novalue: error: expected key.path=value, e.g. materials.shiny.n=200");
    EXPECT_EQ(sceneDiagnostic(kMinimal, {"output.width=[1, 2"}),
              "--set output.width=[1, 2:1:1: error: end of sequence flow not found");
    try {
        loadSceneString(kMinimal, "scene.yaml", {"materials.shiny.n=-1"});
        FAIL();
    } catch (const Error& e) {
        EXPECT_TRUE(isOverrideError(e));
    }
}

TEST(SceneYaml, MissingFile) {
    try {
        loadSceneFile("/nonexistent/scene.yaml");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "/nonexistent/scene.yaml: error: cannot open the scene file");
        EXPECT_FALSE(isOverrideError(e));
    }
}

TEST(SceneYaml, EmbeddedDefaultIsTheLectureGrid) {
    const SceneDescription s = loadSceneString(defaultSceneText(), "phong-grid.yaml");
    EXPECT_EQ(s.objects.size(), 15u);
    EXPECT_EQ(s.materials.size(), 15u);
    EXPECT_EQ(s.output.width, 1920);
}

}  // namespace
}  // namespace illum
