// SPDX-License-Identifier: Apache-2.0
// Per-term images: they add up to the image, and each holds what it says.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "illum/io/scene_yaml.h"
#include "illum/render/renderer.h"

namespace illum {
namespace {

const std::vector<Aov> kAll = {Aov::ambient,   Aov::diffuse,     Aov::specular,
                               Aov::reflected, Aov::transmitted, Aov::normal,
                               Aov::depth,     Aov::s0,          Aov::nDotL};

void renderWithAovs(const std::string& path, const std::vector<std::string>& overrides,
                    Image& image, std::vector<Image>& aovs, SceneDescription& description) {
    description =
        loadSceneFile(std::string(ILLUM_SOURCE_DIR) + "/examples/lecture/" + path, overrides);
    const Scene scene(description);
    RenderOptions options;
    options.aovs = kAll;
    renderInto(scene, image, options, nullptr, &aovs);
    ASSERT_EQ(aovs.size(), kAll.size());
}

class AovSum : public ::testing::TestWithParam<const char*> {};

TEST_P(AovSum, TermsAddUpToTheImageBeforeDepthCueing) {
    Image image;
    std::vector<Image> aovs;
    SceneDescription d;
    renderWithAovs(GetParam(), {"output.width=48", "output.height=27"}, image, aovs, d);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        // Misses show the background, which is no term: only hits (a non-zero normal) count.
        const std::size_t first = i - i % 3;
        if (aovs[5].pixels[first] == 0.0f && aovs[5].pixels[first + 1] == 0.0f &&
            aovs[5].pixels[first + 2] == 0.0f)
            continue;
        const double sum = aovs[0].pixels[i] + aovs[1].pixels[i] + aovs[2].pixels[i] +
                           aovs[3].pixels[i] + aovs[4].pixels[i];
        const auto channel = static_cast<int>(i % 3);
        double expected = image.pixels[i];
        if (d.depthCue) {
            // image = mean over samples of s0·I + (1 − s0)·Idc; with s0 filtered too:
            // mean(s0·I) is not mean(s0)·mean(I) at edges, so compare where s0 is uniform.
            const double s0 = aovs[7].pixels[i];
            if (s0 <= 0.0) continue;  // the atmosphere only
            expected = (image.pixels[i] - (1.0 - s0) * d.depthCue->color[channel]) / s0;
        }
        EXPECT_NEAR(sum, expected, 2e-5 * (1.0 + std::fabs(expected))) << GetParam() << " " << i;
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, AovSum,
                         ::testing::Values("phong-grid.yaml", "rgb.yaml", "ambient-diffuse.yaml",
                                           "attenuation.yaml", "refraction.yaml"),
                         [](const auto& param) {
                             std::string n = param.param;
                             n = n.substr(0, n.find('.'));
                             for (char& c : n) c = c == '-' ? '_' : c;
                             return n;
                         });

TEST(Aov, DepthCueScaleAndDepthAtOneSample) {
    Image image;
    std::vector<Image> aovs;
    SceneDescription d;
    renderWithAovs("depth-cue.yaml", {"output.width=80", "output.height=45"}, image, aovs, d);
    const DepthCue& cue = *d.depthCue;
    int hits = 0;
    for (int y = 0; y < 45; ++y) {
        for (int x = 0; x < 80; ++x) {
            const double depth = aovs[6].rgb(x, y).r;
            const double s0 = aovs[7].rgb(x, y).r;
            if (depth == 0.0) {
                EXPECT_EQ(s0, 0.0);  // a miss: all atmosphere
                continue;
            }
            ++hits;
            // s0 from the depth, by the lecture's formula with positive distances.
            const double expected = depth <= cue.front ? cue.frontScale
                                    : depth >= cue.back
                                        ? cue.backScale
                                        : (cue.back - depth) / (cue.back - cue.front);
            EXPECT_NEAR(s0, expected, 1e-5);
            const Rgb sum = aovs[0].rgb(x, y) + aovs[1].rgb(x, y) + aovs[2].rgb(x, y);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(image.rgb(x, y)[c], s0 * sum[c] + (1 - s0) * cue.color[c], 2e-5);
        }
    }
    EXPECT_GT(hits, 100);
}

TEST(Aov, NormalsAreUnitAndFaceTheViewer) {
    Image image;
    std::vector<Image> aovs;
    SceneDescription d;
    renderWithAovs("phong-grid.yaml", {"output.width=96", "output.height=54"}, image, aovs, d);
    int hits = 0;
    for (int y = 0; y < 54; ++y)
        for (int x = 0; x < 96; ++x) {
            const Rgb n = aovs[5].rgb(x, y);
            if (n == Rgb(0.0)) continue;
            ++hits;
            EXPECT_NEAR(glm::length(n), 1.0, 1e-5);
            // N faces the pixel's centre ray (SPEC §9.2, camera eye (0, 0, 20), fov_y 23.141°).
            const double h = std::tan(23.141 * M_PI / 360.0);
            const double w = h * 96.0 / 54.0;
            const Vec3 dir((2.0 * (x + 0.5) / 96 - 1.0) * w, (1.0 - 2.0 * (y + 0.5) / 54) * h,
                           -1.0);
            EXPECT_LE(glm::dot(n, dir), 0.0);
            EXPECT_TRUE(aovs[3].rgb(x, y) == Rgb(0.0));  // no mirrors: nothing reflected
            EXPECT_TRUE(aovs[4].rgb(x, y) == Rgb(0.0));  // no glass: nothing transmitted
        }
    EXPECT_GT(hits, 500);
}

TEST(Aov, OnlyDiffuseEqualsTheDiffuseTerm) {
    Image image;
    std::vector<Image> aovs;
    SceneDescription d;
    renderWithAovs("phong-grid.yaml", {"output.width=48", "output.height=27"}, image, aovs, d);
    const Image diffuseOnly = render(
        Scene(loadSceneFile(std::string(ILLUM_SOURCE_DIR) + "/examples/lecture/phong-grid.yaml",
                            {"output.width=48", "output.height=27", "model.terms=[diffuse]"})));
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        EXPECT_NEAR(diffuseOnly.pixels[i], aovs[1].pixels[i], 1e-6);
}

}  // namespace
}  // namespace illum
