// SPDX-License-Identifier: Apache-2.0
// The primary rays of a small scene of spheres (render/coverage.h, primarySpheres): which
// scenes take the spheres' own path, and that its images are Embree's, bit for bit, in every
// AOV, with uniform and adaptive sampling, perspective and orthographic cameras, spheres that
// overlap, cross the image's edges or lie behind the eye.

#include "illum/render/coverage.h"

#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "illum/image/aov.h"
#include "illum/io/scene_yaml.h"
#include "illum/render/renderer.h"
#include "illum/scene/camera.h"
#include "illum/testing/env_setting.h"

namespace illum {
namespace {

// ILLUM_PRIMARY_SPHERES set for the guard's lifetime (null: unset), then put back.
struct PrimarySpheresSetting : testing::EnvSetting {
    explicit PrimarySpheresSetting(const char* value)
        : EnvSetting("ILLUM_PRIMARY_SPHERES", value) {}
};

PrimarySpheres primaryOf(const Scene& scene) {
    const SceneDescription& d = scene.description();
    const Camera camera(d.camera, d.output.width, d.output.height);
    return primarySpheres(scene.data(), camera, d.output.width, d.output.height, 4);
}

std::string spheresSceneText(const std::string& camera, const std::string& objects,
                             const std::string& output = "width: 97, height: 61") {
    return fmt::format(R"(
camera: {}
ambient: [1, 1, 1]
background: [0.1, 0.2, 0.3]
lights:
  - {{type: point, position: [-4, 5, 8], intensity: [1, 0.8, 0.6]}}
materials:
  a: {{ka: 0.1, kd: 0.6, ks: 0.5, n: 20, color: [1, 0.5, 0.25]}}
  b: {{ka: 0.2, kd: 0.3, ks: 0.9, n: 80, color: [0.2, 0.5, 1]}}
objects:
{}
output: {{{}, encoding: linear}}
)",
                       camera, objects, output);
}

const char* kPerspective = "{eye: [0, 0, 10], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 40}";

// Two overlapping spheres, one across the image's left edge, one behind the eye.
const char* kSpheres = R"(  - {type: sphere, center: [0.3, -0.2, 0], radius: 1.5, material: a}
  - {type: sphere, center: [1.2, 0.4, 0.5], radius: 1.0, material: b}
  - {type: sphere, center: [-6.5, 1.0, -1], radius: 1.2, material: b}
  - {type: sphere, center: [0, 0, 14], radius: 1.0, material: a})";

// The colour and every AOV of `text`, rendered with the setting given.
std::vector<Image> renderEveryAov(const std::string& text, const char* setting,
                                  const std::vector<std::string>& overrides = {}) {
    const PrimarySpheresSetting guard(setting);
    const Scene scene(loadSceneString(text, "spheres.yaml", overrides));
    RenderOptions options;
    options.aovs.assign(kAllAovs.begin(), kAllAovs.end());
    Image image;
    std::vector<Image> images;
    renderInto(scene, image, options, nullptr, &images);
    images.insert(images.begin(), image);
    return images;
}

void expectEmbreesBits(const std::string& text, const std::vector<std::string>& overrides = {}) {
    const std::vector<Image> embree = renderEveryAov(text, "off", overrides);
    const std::vector<Image> own = renderEveryAov(text, nullptr, overrides);
    ASSERT_EQ(embree.size(), own.size());
    for (std::size_t i = 0; i < embree.size(); ++i) {
        ASSERT_EQ(embree[i].pixels.size(), own[i].pixels.size());
        std::size_t differ = 0;
        for (std::size_t k = 0; k < embree[i].pixels.size(); ++k)
            differ += embree[i].pixels[k] != own[i].pixels[k];
        EXPECT_EQ(differ, 0u) << "image " << i << " (0: the colour, then the AOVs)";
    }
}

TEST(PrimarySpheres, SmallSceneOfSpheresTakesTheirOwnPath) {
    const Scene scene(loadSceneString(spheresSceneText(kPerspective, kSpheres), "spheres.yaml"));
    const PrimarySpheres p = primaryOf(scene);
    ASSERT_NE(p.spheres, nullptr);
    EXPECT_NE(p.intersect, nullptr);
    // The sphere behind the eye is seen by no primary ray: three rectangles.
    EXPECT_EQ(p.prims, (std::vector<unsigned>{0, 1, 2}));
    ASSERT_EQ(p.rects.size(), 3u);
    EXPECT_LT(p.rects[2].x0, 0.0);  // across the left edge
    EXPECT_GT(p.rects[2].x1, 0.0);
    // Each row of blocks lists the rectangles that meet it, in order.
    const int rows = (61 + 3) / 4;
    ASSERT_EQ(p.rowFirst.size(), static_cast<std::size_t>(rows) + 1);
    for (int row = 0; row < rows; ++row) {
        std::vector<std::uint32_t> expected;
        for (std::uint32_t i = 0; i < 3; ++i)
            if (p.rects[i].y1 >= 4.0 * row && p.rects[i].y0 <= 4.0 * row + 4.0)
                expected.push_back(i);
        EXPECT_EQ(std::vector<std::uint32_t>(p.rowRects.begin() + p.rowFirst[row],
                                             p.rowRects.begin() + p.rowFirst[row + 1]),
                  expected)
            << "row " << row;
    }
}

TEST(PrimarySpheres, OtherScenesGoThroughEmbree) {
    const auto primary = [](const std::string& objects, const char* setting = nullptr) {
        const PrimarySpheresSetting guard(setting);
        const Scene scene(loadSceneString(spheresSceneText(kPerspective, objects), "s.yaml"));
        return primaryOf(scene).spheres != nullptr;
    };
    EXPECT_TRUE(primary(kSpheres));
    EXPECT_FALSE(primary(kSpheres, "off"));
    EXPECT_FALSE(primary(std::string(kSpheres) +
                         "\n  - {type: plane, point: [0, -2, 0], normal: [0, 1, 0], material: a}"));
    EXPECT_FALSE(primary(std::string(kSpheres) +
                         "\n  - {type: box, min: [2, 2, 0], max: [3, 3, 1], material: a}"));
    // The eye inside a sphere: it may cover any pixel.
    EXPECT_FALSE(primary("  - {type: sphere, center: [0, 0, 10], radius: 2, material: a}"));
    std::string many;
    for (std::size_t i = 0; i <= PrimarySpheres::kMaxPrimarySpheres; ++i)
        many +=
            fmt::format("  - {{type: sphere, center: [{}, 0, -20], radius: 0.1, material: a}}\n",
                        static_cast<double>(i) * 0.3 - 10.0);
    EXPECT_FALSE(primary(many));
}

TEST(PrimarySpheres, ImagesAreEmbreesBitForBit) {
    expectEmbreesBits(spheresSceneText(kPerspective, kSpheres));
    // Adaptive sampling, whose first pass takes the path (its refinement goes through Embree).
    expectEmbreesBits(spheresSceneText(kPerspective, kSpheres),
                      {"output.adaptive=true", "output.samples=9"});
    expectEmbreesBits(spheresSceneText(kPerspective, kSpheres), {"output.samples=4"});
    // Orthographic, and the lecture's grid.
    expectEmbreesBits(
        spheresSceneText("{eye: [0, 0, 10], look_at: [0, 0, 0], up: [0, 1, 0], "
                         "type: orthographic, height: 7}",
                         kSpheres));
    expectEmbreesBits(std::string(defaultSceneText()), {"output.width=192", "output.height=108"});
}

}  // namespace
}  // namespace illum
