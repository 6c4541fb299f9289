// SPDX-License-Identifier: Apache-2.0
#include "illum/io/probe_yaml.h"

#include <string>

#include <gtest/gtest.h>

#include "illum/io/model_yaml.h"
#include "illum/util/error.h"

namespace illum {
namespace {

// The diagnostic for `text`, or "" when it loads.
std::string diagnostic(const std::string& text) {
    try {
        loadProbeString(text, "probe.yaml");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(ProbeYaml, ReadsAWholeProbe) {
    const Probe probe = loadProbeString(R"(
points:
  - {name: A, position: [-2, 0, 0]}
  - [0, 0, 0]
normal: [0, 2, 0]
material: {kd: 0.5, ks: [0.1, 0.2, 0.3], n: 10, color: [1, 0.5, 0.25]}
ambient: 0.5
lights:
  - {type: point, position: [0, 5, 0], intensity: [1, 0.9, 0.8], attenuation: polynomial, kc: 1, kl: 0.1, kq: 0.01}
  - {type: directional, direction: [0, -3, 0]}
viewer: {direction: [0, 0, -2]}
model: {specular: blinn}
)",
                                        "probe.yaml");
    ASSERT_EQ(probe.points.size(), 2u);
    EXPECT_EQ(probe.points[0].name, "A");
    EXPECT_EQ(probe.points[1].surface.normal, Vec3(0, 1, 0));  // normalised
    EXPECT_EQ(probe.material.ambient, Rgb(0.5));               // ka = kd when absent
    EXPECT_EQ(probe.material.specular, Rgb(0.1, 0.2, 0.3));
    EXPECT_EQ(probe.ambientIntensity, Rgb(0.5));
    ASSERT_EQ(probe.lights.size(), 2u);
    EXPECT_EQ(probe.lights[0].attenuation, AttenuationMode::polynomial);
    EXPECT_DOUBLE_EQ(probe.lights[0].linear, 0.1);
    EXPECT_EQ(probe.lights[1].direction, Vec3(0, -1, 0));
    EXPECT_TRUE(probe.viewer.infinite);
    EXPECT_EQ(probe.options.specularModel, SpecularModel::blinn);
    EXPECT_FALSE(probe.sweep);
}

TEST(ProbeYaml, UnknownKeyWithSuggestionAndPosition) {
    EXPECT_EQ(diagnostic("points: [[0, 0, 0]]\nlights: [{position: [0, 1, 0]}]\n"
                         "viewer: {position: [0, 1, 1]}\nmaterial: {kd: 0.5, kss: 0.2}\n"),
              "probe.yaml:4:21: error: unknown key 'kss' in material (did you mean 'ks'?)");
}

TEST(ProbeYaml, NegativeCoefficientAtItsValue) {
    EXPECT_EQ(diagnostic("points: [[0, 0, 0]]\nlights: [{position: [0, 1, 0]}]\n"
                         "viewer: {position: [0, 1, 1]}\nmaterial: {kd: -0.5}\n"),
              "probe.yaml:4:16: error: kd must be >= 0 (got -0.5)");
}

TEST(ProbeYaml, WrongTypeAndSyntaxErrors) {
    EXPECT_EQ(diagnostic("points: [[0, zero, 0]]\n"),
              "probe.yaml:1:14: error: expected a number, got 'zero'");
    EXPECT_EQ(diagnostic("points: [[0, 0, 0]\n"),
              "probe.yaml:2:1: error: end of sequence flow not found");
    EXPECT_EQ(diagnostic("points: [[0, 0, 0]]\nlights: [{type: pointy, position: [0, 1, 0]}]\n"),
              "probe.yaml:2:17: error: unknown value 'pointy' (did you mean 'point'?)");
}

TEST(ProbeYaml, NanIsRejected) {
    EXPECT_EQ(diagnostic("points: [[0, .nan, 0]]\n"),
              "probe.yaml:1:14: error: '.nan' is not a finite number");
}

TEST(ProbeYaml, SweepNeedsAPositionalFirstLight) {
    EXPECT_EQ(
        diagnostic("points: [[0, 0, 0]]\nlights: [{type: directional, direction: [0, -1, 0]}]\n"
                   "viewer: {position: [0, 1, 1]}\n"
                   "sweep: {light: {from: [-1, 1, 0], to: [1, 1, 0]}}\n"),
        "probe.yaml:4:16: error: a light sweep moves the first light, which must be a point "
        "or spot light");
}

TEST(ProbeYaml, LightAtAPointIsRejected) {
    EXPECT_EQ(diagnostic("points: [[0, 0, 0]]\nlights: [{position: [0, 0, 0]}]\n"
                         "viewer: {position: [0, 1, 1]}\n"),
              "probe.yaml:2:9: error: light 1 is at point 1 itself: L is undefined");
}

// The names of the flags' values, and the messages that list them, come from the enums' tables
// in their order.
TEST(ProbeYaml, NamesOfFlagValuesComeFromTheTables) {
    EXPECT_EQ(yaml::parseAttenuation("polynomial"), AttenuationMode::polynomial);
    EXPECT_EQ(yaml::parseSpecularModel("blinn"), SpecularModel::blinn);
    const auto message = [](auto parse, const char* name) {
        try {
            parse(name);
        } catch (const Error& e) {
            return e.message();
        }
        return std::string();
    };
    EXPECT_EQ(message(yaml::parseAttenuation, "cubic"),
              "unknown attenuation 'cubic' (expected none, linear, quadratic or polynomial)");
    EXPECT_EQ(message(yaml::parseSpecularModel, "cook"),
              "unknown specular model 'cook' (expected phong or blinn)");
    EXPECT_EQ(yaml::nameList({"a", "b", "c"}), "a, b, c");
    EXPECT_EQ(yaml::nameList({"a", "b", "c"}, " or "), "a, b or c");
    EXPECT_EQ(yaml::nameList({"a"}, " or "), "a");
    EXPECT_EQ(yaml::nameList({}, " or "), "");
}

}  // namespace
}  // namespace illum
