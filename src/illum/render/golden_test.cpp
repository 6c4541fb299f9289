// SPDX-License-Identifier: Apache-2.0
// Small golden images of the lecture's scenes (tests/golden/*.png, at most 128 pixels wide):
// each scene is rendered at the golden's size and compared per channel with a tolerance, a cap
// on the differing pixels and a bound on the signed mean error, never a checksum. A failure
// writes <name>.actual.png and <name>.diff.png into the test's temporary folder. To regenerate
// after a reviewed change: ILLUM_GEN_REFERENCE=1 ctest -R Golden, then look at every image.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "illum/io/scene_yaml.h"
#include "illum/output/image_io.h"
#include "illum/render/renderer.h"
#include "illum/testing/png.h"

namespace illum {
namespace {

struct GoldenCase {
    const char* name;   // tests/golden/<name>.png
    const char* scene;  // examples/<scene>.yaml
    std::vector<std::string> overrides;
};

constexpr int kGoldenWidth = 128;
constexpr int kTolerance = 3;  // per channel, of 255
constexpr double kMaxDifferingFraction = 0.005;
constexpr double kMaxMeanError = 0.5;  // signed, in 8-bit steps

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesTheReference) {
    const GoldenCase& g = GetParam();
    const std::string scenePath = std::string(ILLUM_SOURCE_DIR) + "/examples/" + g.scene + ".yaml";
    const std::string goldenPath =
        std::string(ILLUM_SOURCE_DIR) + "/tests/golden/" + g.name + ".png";
    SceneDescription description = loadSceneFile(scenePath, g.overrides);
    const int height = static_cast<int>(std::lround(
        static_cast<double>(kGoldenWidth) * description.output.height / description.output.width));
    std::vector<std::string> sized = g.overrides;
    sized.push_back(fmt::format("output.width={}", kGoldenWidth));
    sized.push_back(fmt::format("output.height={}", height));
    description = loadSceneFile(scenePath, sized);
    const Encoding encoding = description.output.encoding;
    const Image image = render(Scene(std::move(description)));
    testing::Rgb8Image actual{image.width, image.height, toRgb8(image, encoding)};

    if (std::getenv("ILLUM_GEN_REFERENCE")) {
        testing::writePng(actual, goldenPath);
        GTEST_SKIP() << "wrote " << goldenPath;
    }
    ASSERT_TRUE(std::filesystem::exists(goldenPath)) << goldenPath << " is missing";
    const testing::Rgb8Image expected = testing::readPng(goldenPath);
    ASSERT_EQ(expected.width, actual.width);
    ASSERT_EQ(expected.height, actual.height);

    testing::Rgb8Image diff{actual.width, actual.height,
                            std::vector<std::uint8_t>(actual.rgb.size())};
    int differing = 0;
    double signedSum = 0.0;
    for (std::size_t p = 0; p < actual.rgb.size(); p += 3) {
        bool off = false;
        for (int c = 0; c < 3; ++c) {
            const int delta = actual.rgb[p + c] - expected.rgb[p + c];
            signedSum += delta;
            off = off || std::abs(delta) > kTolerance;
            diff.rgb[p + c] = static_cast<std::uint8_t>(std::min(255, 16 * std::abs(delta)));
        }
        differing += off ? 1 : 0;
    }
    const double pixels = static_cast<double>(actual.width) * actual.height;
    const double meanError = signedSum / (3.0 * pixels);
    const bool ok =
        differing <= kMaxDifferingFraction * pixels && std::fabs(meanError) <= kMaxMeanError;
    if (!ok) {
        const std::string base = ::testing::TempDir() + g.name;
        testing::writePng(actual, base + ".actual.png");
        testing::writePng(diff, base + ".diff.png");
        ADD_FAILURE() << g.name << ": " << differing << " pixels differ by more than " << kTolerance
                      << ", signed mean error " << meanError << "; wrote " << base
                      << ".actual.png and .diff.png";
    }
}

std::string goldenName(const ::testing::TestParamInfo<GoldenCase>& info) {
    std::string name = info.param.name;
    for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(
    Lecture, Golden,
    ::testing::Values(
        GoldenCase{"phong-grid", "lecture/phong-grid", {}},
        GoldenCase{"ambient-only", "lecture/ambient-only", {}},
        GoldenCase{"diffuse-only", "lecture/diffuse-only", {}},
        GoldenCase{"ambient-diffuse", "lecture/ambient-diffuse", {}},
        GoldenCase{"attenuation-none", "lecture/attenuation", {"lights.0.attenuation=none"}},
        GoldenCase{"attenuation-linear", "lecture/attenuation", {"lights.0.attenuation=linear"}},
        GoldenCase{
            "attenuation-quadratic", "lecture/attenuation", {"lights.0.attenuation=quadratic"}},
        GoldenCase{"attenuation-polynomial", "lecture/attenuation", {}},
        GoldenCase{"attenuation-faces", "lecture/attenuation-faces", {}},
        GoldenCase{
            "attenuation-faces-none", "lecture/attenuation-faces", {"lights.0.attenuation=none"}},
        GoldenCase{"phong-vs-blinn-phong", "lecture/phong-vs-blinn", {}},
        GoldenCase{"phong-vs-blinn-blinn", "lecture/phong-vs-blinn", {"model.specular=blinn"}},
        GoldenCase{"rgb", "lecture/rgb", {}}, GoldenCase{"depth-cue", "lecture/depth-cue", {}},
        GoldenCase{"refraction", "lecture/refraction", {}},
        GoldenCase{"meshes", "meshes", {"output.samples=1"}},
        GoldenCase{"obj-illum-models", "obj/illum-models", {"output.samples=1"}}),
    goldenName);

}  // namespace
}  // namespace illum
