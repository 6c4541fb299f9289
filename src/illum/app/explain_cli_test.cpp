// SPDX-License-Identifier: Apache-2.0
// `illum explain` end to end.

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "illum/testing/run_command.h"

namespace illum {
namespace {

using testing::runIllum;

TEST(ExplainCli, HighlightPixelPrintsTheLecturesTerms) {
    const auto r = runIllum("explain --pixel 1256,836");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* text :
         {"material 'n27-ks050'", "ambient_R = 0.1·1·1 = 0.1", "f_att = 1 (attenuation none)",
          "diffuse_R = f_att·Ip·kd·Od·(N·L) = 1·1·0.45·1·",
          "specular_R = f_att·Ip·ks·Os·max(R·V, 0)^n", "I = ambient + Σ(diffuse + specular)",
          "final (linear, as rendered)", "8-bit (linear)"})
        EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
}

TEST(ExplainCli, JsonFinalMatchesTheTerms) {
    const auto r = runIllum("explain --pixel 1256,836 --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["hit"].get<bool>());
    EXPECT_EQ(j["material"], "n27-ks050");
    // ka·Ia·Od = 0.1; the sum of the terms is the final value (no depth cue here).
    EXPECT_NEAR(j["ambient"][0].get<double>(), 0.1, 1e-12);
    const double sum = j["ambient"][0].get<double>() + j["lights"][0]["diffuse"][0].get<double>() +
                       j["lights"][0]["specular"][0].get<double>();
    EXPECT_NEAR(sum, j["final"][0].get<double>(), 1e-5);
    EXPECT_TRUE(j["depth_cue"].is_null());
}

TEST(ExplainCli, MissAndDepthCue) {
    auto r = runIllum("explain --pixel 0,0");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("no hit: the ray leaves the scene and gets the background (0, 0, 0)"),
              std::string::npos)
        << r.out;
    r = runIllum(std::string("explain ") + ILLUM_SOURCE_DIR +
                 "/examples/lecture/depth-cue.yaml --pixel 330,245 --width 800 --height 450");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("depth cue: depth along the view axis"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("I'_R = s0·I + (1 − s0)·Idc"), std::string::npos) << r.out;
}

TEST(ExplainCli, Errors) {
    EXPECT_EQ(runIllum("explain --pixel 5000,1").exitCode, 2);
    EXPECT_EQ(runIllum("explain --pixel 5").exitCode, 2);
    EXPECT_EQ(runIllum("explain").exitCode, 2);  // --pixel is required
    EXPECT_EQ(runIllum("explain /no/scene.yaml --pixel 1,1").exitCode, 1);
    EXPECT_EQ(runIllum("explain --pixel 1,1 --set model.specular=wrong").exitCode, 2);
}

}  // namespace
}  // namespace illum
