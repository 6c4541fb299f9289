// SPDX-License-Identifier: Apache-2.0
// The renderer's lane widths (math/isa.h): the instruction set ILLUM_ISA names, and the same
// image from every instruction set this CPU runs. Each scene is rendered with the 4-lane
// baseline (ILLUM_ISA=sse) and again with 8 lanes (avx2) and 16 (avx512) where the CPU has
// them; the colour and every AOV must agree to 1e-6 (the lanes do the same float operations
// per hit, so in practice the bits are equal). Where the CPU has only SSE there is nothing
// to compare and the test says so.

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "illum/image/aov.h"
#include "illum/io/scene_yaml.h"
#include "illum/math/isa.h"
#include "illum/render/packet.h"
#include "illum/render/renderer.h"
#include "illum/testing/env_setting.h"
#include "illum/util/error.h"

namespace illum {
namespace {

// ILLUM_ISA set for the lifetime of the guard (null: unset), then put back as it was.
struct IsaSetting : testing::EnvSetting {
    explicit IsaSetting(const char* value) : EnvSetting("ILLUM_ISA", value) {}
};

TEST(Isa, LaneCounts) {
    EXPECT_EQ(laneCount(Isa::sse), 4);
    EXPECT_EQ(laneCount(Isa::avx2), 8);
    EXPECT_EQ(laneCount(Isa::avx512), 16);
}

TEST(Isa, BaselineAlwaysRunsAndTheWidestIsSupported) {
    EXPECT_TRUE(isaSupported(Isa::sse));
    EXPECT_TRUE(isaSupported(widestIsa()));
    // The widest: nothing wider is supported.
    if (widestIsa() == Isa::sse) {
        EXPECT_FALSE(isaSupported(Isa::avx2));
    }
    if (widestIsa() != Isa::avx512) {
        EXPECT_FALSE(isaSupported(Isa::avx512));
    }
    // AVX-512 implies AVX2 here (its files are built with -mavx2 -mfma too).
    if (isaSupported(Isa::avx512)) {
        EXPECT_TRUE(isaSupported(Isa::avx2));
    }
}

TEST(Isa, SettingNamesTheInstructionSet) {
    EXPECT_EQ(isaFromSetting("sse"), Isa::sse);
    EXPECT_EQ(isaFromSetting(nullptr), widestIsa());
    EXPECT_EQ(isaFromSetting(""), widestIsa());
    EXPECT_EQ(isaFromSetting("auto"), widestIsa());
    for (const Isa isa : {Isa::avx2, Isa::avx512}) {
        if (isaSupported(isa)) {
            EXPECT_EQ(isaFromSetting(std::string(nameOf(isa)).c_str()), isa);
        }
    }
    const IsaSetting setting("sse");
    EXPECT_EQ(activeIsa(), Isa::sse);
}

TEST(Isa, UnknownNameIsAnError) {
    try {
        isaFromSetting("avx3");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(),
                     "error: ILLUM_ISA=avx3: unknown instruction set (expected auto, sse, avx2 "
                     "or avx512)");
    }
    EXPECT_THROW(isaFromSetting("SSE"), Error);  // whole, case-sensitive names
}

TEST(Isa, InstructionSetTheCpuLacksIsAnError) {
    bool lacking = false;
    for (const Isa isa : {Isa::avx2, Isa::avx512}) {
        if (isaSupported(isa)) continue;
        lacking = true;
        EXPECT_THROW(isaFromSetting(std::string(nameOf(isa)).c_str()), Error) << nameOf(isa);
    }
    if (!lacking) GTEST_SKIP() << "this CPU runs every instruction set illum has lanes for";
}

TEST(Isa, RenderWithABadSettingFails) {
    const IsaSetting setting("avx3");
    EXPECT_THROW(render(Scene(loadSceneString(defaultSceneText(), "phong-grid.yaml"))), Error);
}

// A perspective camera looking a little askew, and the orthographic one of the same view.
std::vector<CameraDescription> testCameras() {
    CameraDescription perspective;
    perspective.eye = {0.3, -1.2, 20.0};
    perspective.lookAt = {0.5, 0.25, -1.0};
    perspective.up = {0.1, 1.0, 0.0};
    perspective.fovY = 23.141;
    CameraDescription orthographic = perspective;
    orthographic.orthographic = true;
    orthographic.height = 7.5;
    return {perspective, orthographic};
}

// The rays of a primary packet, every float of it, from `isa`'s lanes and from the baseline.
TEST(Isa, PrimaryRaysAreTheSameBitsInEveryInstructionSet) {
    int compared = 0;
    for (const CameraDescription& d : testCameras()) {
        const Camera camera(d, 1921, 1079);
        // Blocks across the image, at pixel centres and at strata of 3×3 and 4×4.
        for (const int x : {0, 4, 960, 1916})
            for (const int y : {0, 536, 1075})
                for (const double o : {0.5, 1.0 / 6.0, 0.875}) {
                    RTCRayHit16 baseline;
                    initPacket(baseline);
                    primaryRays(camera, Isa::sse, x, y, o, 1.0 - o, baseline);
                    // rawRays4 row by row: what the baseline's lanes must hold.
                    for (int r = 0; r < 4; ++r) {
                        float px[4], ox[4], oy[4], oz[4], dx[4], dy[4], dz[4];
                        for (int i = 0; i < 4; ++i) px[i] = static_cast<float>(x + i + o);
                        camera.rawRays4(px, y + r + (1.0 - o), ox, oy, oz, dx, dy, dz);
                        for (int i = 0; i < 4; ++i) {
                            ASSERT_EQ(baseline.ray.dir_x[4 * r + i], dx[i]);
                            ASSERT_EQ(baseline.ray.dir_y[4 * r + i], dy[i]);
                            ASSERT_EQ(baseline.ray.dir_z[4 * r + i], dz[i]);
                            ASSERT_EQ(baseline.ray.org_x[4 * r + i], ox[i]);
                            ASSERT_EQ(baseline.ray.org_y[4 * r + i], oy[i]);
                            ASSERT_EQ(baseline.ray.org_z[4 * r + i], oz[i]);
                        }
                    }
                    for (const Isa isa : {Isa::avx2, Isa::avx512}) {
                        if (!isaSupported(isa)) continue;
                        ++compared;
                        RTCRayHit16 wide;
                        initPacket(wide);
                        // Hits left over from an earlier trace, which primaryRays clears.
                        for (int lane = 0; lane < 16; ++lane) {
                            wide.ray.tfar[lane] = 1.0f;
                            wide.hit.geomID[lane] = 3;
                            wide.hit.instID[0][lane] = 2;
                        }
                        primaryRays(camera, isa, x, y, o, 1.0 - o, wide);
                        const auto same = [](const auto& a, const auto& b) {
                            return std::memcmp(&a, &b, sizeof a) == 0;
                        };
                        EXPECT_TRUE(same(wide.ray.org_x, baseline.ray.org_x)) << nameOf(isa);
                        EXPECT_TRUE(same(wide.ray.org_y, baseline.ray.org_y)) << nameOf(isa);
                        EXPECT_TRUE(same(wide.ray.org_z, baseline.ray.org_z)) << nameOf(isa);
                        EXPECT_TRUE(same(wide.ray.dir_x, baseline.ray.dir_x)) << nameOf(isa);
                        EXPECT_TRUE(same(wide.ray.dir_y, baseline.ray.dir_y)) << nameOf(isa);
                        EXPECT_TRUE(same(wide.ray.dir_z, baseline.ray.dir_z)) << nameOf(isa);
                        EXPECT_TRUE(same(wide.ray.tnear, baseline.ray.tnear)) << nameOf(isa);
                        EXPECT_TRUE(same(wide.ray.tfar, baseline.ray.tfar)) << nameOf(isa);
                        EXPECT_TRUE(same(wide.hit.geomID, baseline.hit.geomID)) << nameOf(isa);
                        EXPECT_TRUE(same(wide.hit.instID[0], baseline.hit.instID[0]))
                            << nameOf(isa);
                    }
                }
    }
    if (compared == 0) GTEST_SKIP() << "this CPU has only the SSE lanes: nothing to compare";
}

TEST(Isa, ScatteredRaysAreRawRaysAtsBitsInEveryInstructionSet) {
    // Adaptive refinement's rays, each at a position of its own (raysAt): the floats of
    // Camera::rawRaysAt in every instruction set, for 1 to 16 lanes, the lanes after them
    // left as they were.
    float px[16];
    double py[16];
    for (int i = 0; i < 16; ++i) {
        px[i] = static_cast<float>(37 * i % 1921) + static_cast<float>(i % 3 + 0.5) / 3.0f;
        py[i] = 61 * i % 1079 + (i % 4 + 0.5) / 4.0;
    }
    int compared = 0;
    for (const CameraDescription& d : testCameras()) {
        const Camera camera(d, 1921, 1079);
        for (int count = 1; count <= 16; ++count) {
            float ox[16], oy[16], oz[16], dx[16], dy[16], dz[16];
            camera.rawRaysAt(count, px, py, ox, oy, oz, dx, dy, dz);
            for (const Isa isa : {Isa::sse, Isa::avx2, Isa::avx512}) {
                if (!isaSupported(isa)) continue;
                compared += isa != Isa::sse;
                RTCRayHit16 packet;
                initPacket(packet);
                for (int lane = 0; lane < 16; ++lane) packet.ray.dir_x[lane] = -7.0f;
                raysAt(camera, isa, count, px, py, packet);
                for (int i = 0; i < count; ++i) {
                    ASSERT_EQ(packet.ray.dir_x[i], dx[i]) << nameOf(isa) << " " << i;
                    ASSERT_EQ(packet.ray.dir_y[i], dy[i]) << nameOf(isa) << " " << i;
                    ASSERT_EQ(packet.ray.dir_z[i], dz[i]) << nameOf(isa) << " " << i;
                    ASSERT_EQ(packet.ray.org_x[i], ox[i]) << nameOf(isa) << " " << i;
                    ASSERT_EQ(packet.ray.org_y[i], oy[i]) << nameOf(isa) << " " << i;
                    ASSERT_EQ(packet.ray.org_z[i], oz[i]) << nameOf(isa) << " " << i;
                }
                for (int lane = count; lane < 16; ++lane)
                    ASSERT_EQ(packet.ray.dir_x[lane], -7.0f) << nameOf(isa) << " " << lane;
            }
        }
    }
    if (compared == 0) GTEST_SKIP() << "this CPU has only the SSE lanes: nothing to compare";
}

struct IsaCase {
    const char* scene;  // examples/<scene>.yaml
    std::vector<std::string> overrides;
    int samples;
};

// The colour and every AOV of `c` rendered with ILLUM_ISA=`isa`, at an odd size (partial
// blocks and tiles at the edges), each image's pixels one after the other.
std::vector<Image> renderWith(const char* isa, const IsaCase& c) {
    const IsaSetting setting(isa);
    // Built under the setting too: the sphere callbacks' width is chosen with the scene.
    const Scene scene(loadSceneFile(
        std::string(ILLUM_SOURCE_DIR) + "/examples/" + c.scene + ".yaml", c.overrides));
    RenderOptions options;
    options.width = 157;
    options.height = 89;
    options.samples = c.samples;
    options.aovs = {Aov::ambient, Aov::diffuse, Aov::specular,  Aov::normal,      Aov::depth,
                    Aov::s0,      Aov::nDotL,   Aov::reflected, Aov::transmitted, Aov::samples};
    std::vector<Image> images(1);
    std::vector<Image> aovImages;
    renderInto(scene, images[0], options, nullptr, &aovImages);
    images.insert(images.end(), aovImages.begin(), aovImages.end());
    return images;
}

class IsaEquality : public ::testing::TestWithParam<IsaCase> {};

TEST_P(IsaEquality, EveryInstructionSetGivesTheBaselineImage) {
    const IsaCase& c = GetParam();
    const std::vector<Image> baseline = renderWith("sse", c);
    int compared = 0;
    for (const Isa isa : {Isa::avx2, Isa::avx512}) {
        if (!isaSupported(isa)) continue;
        ++compared;
        const std::vector<Image> wide = renderWith(std::string(nameOf(isa)).c_str(), c);
        ASSERT_EQ(wide.size(), baseline.size());
        for (std::size_t i = 0; i < wide.size(); ++i) {
            ASSERT_EQ(wide[i].pixels.size(), baseline[i].pixels.size());
            double worst = 0.0;
            std::size_t where = 0;
            for (std::size_t p = 0; p < wide[i].pixels.size(); ++p) {
                const double d = std::fabs(static_cast<double>(wide[i].pixels[p]) -
                                           static_cast<double>(baseline[i].pixels[p]));
                // NaN in one and not the other counts as a difference too.
                if (d > worst || (std::isnan(d) && !std::isnan(worst))) {
                    worst = d;
                    where = p;
                }
            }
            EXPECT_LE(worst, 1e-6)
                << nameOf(isa) << ", " << (i == 0 ? "colour" : "AOV " + std::to_string(i))
                << ": pixel " << where / 3 << " channel " << where % 3 << ": "
                << wide[i].pixels[where] << " against " << baseline[i].pixels[where];
        }
    }
    if (compared == 0) GTEST_SKIP() << "this CPU has only the SSE lanes: nothing to compare";
}

INSTANTIATE_TEST_SUITE_P(
    Examples, IsaEquality,
    ::testing::Values(
        IsaCase{"lecture/phong-grid", {}, 1},
        IsaCase{"lecture/phong-grid", {"model.specular=blinn", "model.shadows=true"}, 4},
        IsaCase{"lecture/ambient-only", {}, 1}, IsaCase{"lecture/diffuse-only", {}, 1},
        IsaCase{"lecture/ambient-diffuse", {}, 1}, IsaCase{"lecture/attenuation", {}, 1},
        IsaCase{"lecture/attenuation", {"lights.0.attenuation=linear"}, 1},
        IsaCase{"lecture/attenuation-faces", {}, 1}, IsaCase{"lecture/phong-vs-blinn", {}, 1},
        IsaCase{"lecture/rgb", {}, 1}, IsaCase{"lecture/depth-cue", {}, 1},
        IsaCase{"lecture/refraction", {}, 1}, IsaCase{"mirror", {}, 1}, IsaCase{"meshes", {}, 1},
        IsaCase{"obj/illum-models", {}, 4},
        // Adaptive sampling: the same pixels refined (its codes are gathered in the wider ones).
        IsaCase{"lecture/phong-grid", {"output.adaptive=true", "output.adaptive_threshold=2"}, 1},
        IsaCase{"meshes", {"output.adaptive=true"}, 4}));

}  // namespace
}  // namespace illum
