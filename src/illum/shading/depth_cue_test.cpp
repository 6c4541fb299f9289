// SPDX-License-Identifier: Apache-2.0
#include "illum/shading/depth_cue.h"

#include <gtest/gtest.h>

namespace illum {
namespace {

DepthCue typical() { return DepthCue{10.0, 40.0, 1.0, 0.0, Rgb(0.6, 0.6, 0.7)}; }

TEST(DepthCue, PlateauInFrontOfFront) {
    EXPECT_DOUBLE_EQ(depthCueScale(typical(), 0.0), 1.0);
    EXPECT_DOUBLE_EQ(depthCueScale(typical(), 9.99), 1.0);
    EXPECT_DOUBLE_EQ(depthCueScale(typical(), 10.0), 1.0);
}

TEST(DepthCue, PlateauBeyondBack) {
    EXPECT_DOUBLE_EQ(depthCueScale(typical(), 40.0), 0.0);
    EXPECT_DOUBLE_EQ(depthCueScale(typical(), 1000.0), 0.0);
}

TEST(DepthCue, LinearBetween) {
    // s0 = sb + (z0 − zb)(sf − sb)/(zf − zb): z0 = −25, zb = −40, zf = −10 → 15/30 = 0.5.
    EXPECT_NEAR(depthCueScale(typical(), 25.0), 0.5, 1e-15);
    EXPECT_NEAR(depthCueScale(typical(), 17.5), 0.75, 1e-15);
}

TEST(DepthCue, OtherScaleFactors) {
    DepthCue cue = typical();
    cue.frontScale = 0.8;
    cue.backScale = 0.2;
    // 0.2 + (−25 + 40)(0.6)/30 = 0.5; plateaus at 0.8 and 0.2.
    EXPECT_NEAR(depthCueScale(cue, 25.0), 0.5, 1e-15);
    EXPECT_DOUBLE_EQ(depthCueScale(cue, 1.0), 0.8);
    EXPECT_DOUBLE_EQ(depthCueScale(cue, 99.0), 0.2);
}

TEST(DepthCue, BlendsTowardsTheAtmosphere) {
    // I' = s0·I + (1 − s0)·Idc with s0 = 0.75, I = 1: 0.75 + 0.25·(0.6, 0.6, 0.7).
    const Rgb c = applyDepthCue(Rgb(1.0), 0.75, Rgb(0.6, 0.6, 0.7));
    EXPECT_NEAR(c.r, 0.9, 1e-15);
    EXPECT_NEAR(c.g, 0.9, 1e-15);
    EXPECT_NEAR(c.b, 0.925, 1e-15);
}

}  // namespace
}  // namespace illum
