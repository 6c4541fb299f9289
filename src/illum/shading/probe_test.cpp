// SPDX-License-Identifier: Apache-2.0
#include "illum/shading/probe.h"

#include <cmath>

#include <gtest/gtest.h>

#include "illum/util/error.h"

namespace illum {
namespace {

// The exercise's set-up: a horizontal surface with ka = kd = 0.5, ks = 0, n = 1, points A, P,
// B on it, a light passing over it from (−5, 5, 0) to (5, 5, 0).
Probe exercise() {
    Probe probe;
    probe.material.ambient = Rgb(0.5);
    probe.material.diffuse = Rgb(0.5);
    probe.material.specular = Rgb(0.0);
    probe.material.shininess = Rgb(1.0);
    for (const auto& [name, x] : {std::pair{"A", -2.0}, {"P", 0.0}, {"B", 2.0}})
        probe.points.push_back({name, {{x, 0, 0}, {0, 1, 0}}});
    Light light;
    light.position = Vec3(-5, 5, 0);
    probe.lights.push_back(light);
    probe.viewer = Viewer{false, {5, 5, 0}, {0, 0, -1}};
    probe.sweep = Sweep{Segment{{-5, 5, 0}, {5, 5, 0}}, Segment{{5, 5, 0}, {-5, 5, 0}}, 11};
    return probe;
}

TEST(Probe, EvaluatesEveryPointAtTheStart) {
    Probe probe = exercise();
    probe.sweep.reset();
    const auto results = evaluate(probe);
    ASSERT_EQ(results.size(), 3u);
    // N·L at t = 0: A 5/√34, P 5/√50, B 5/√74; I = 0.5 + 0.5·N·L.
    EXPECT_NEAR(results[0].breakdown.total.r, 0.5 + 0.5 * 5.0 / std::sqrt(34.0), 1e-12);
    EXPECT_NEAR(results[1].breakdown.total.r, 0.5 + 0.5 * 5.0 / std::sqrt(50.0), 1e-12);
    EXPECT_NEAR(results[2].breakdown.total.r, 0.5 + 0.5 * 5.0 / std::sqrt(74.0), 1e-12);
    ASSERT_EQ(results[1].lights.size(), 1u);
    EXPECT_NEAR(results[1].lights[0].distance, std::sqrt(50.0), 1e-12);
}

TEST(Probe, SweepFindsTheLightOverheadForP) {
    const SweepResult result = evaluateSweep(exercise());
    ASSERT_EQ(result.samples.size(), 11u);
    EXPECT_DOUBLE_EQ(result.samples[5].t, 0.5);
    EXPECT_EQ(result.samples[5].light, Vec3(0, 5, 0));
    EXPECT_EQ(result.samples[5].viewer, Vec3(0, 5, 0));
    ASSERT_EQ(result.maxima.size(), 3u);
    // P is brightest with the light straight above it: I = 0.5 + 0.5·1.
    EXPECT_DOUBLE_EQ(result.maxima[1].t, 0.5);
    EXPECT_NEAR(result.maxima[1].intensity.r, 1.0, 1e-12);
    // A is brightest when the light is above x = −2: t = 0.3; B at x = 2: t = 0.7.
    EXPECT_NEAR(result.maxima[0].t, 0.3, 1e-12);
    EXPECT_NEAR(result.maxima[2].t, 0.7, 1e-12);
}

TEST(Probe, RejectsALightAtAPoint) {
    Probe probe = exercise();
    probe.sweep.reset();
    probe.lights[0].position = Vec3(2, 0, 0);
    EXPECT_THROW(evaluate(probe), Error);
}

TEST(Probe, RejectsAZeroNormal) {
    Probe probe = exercise();
    probe.points[0].surface.normal = Vec3(0.0);
    EXPECT_THROW(evaluate(probe), Error);
}

TEST(Probe, RejectsASweepThroughAPoint) {
    Probe probe = exercise();
    probe.sweep->light = Segment{{-5, -5, 0}, {5, 5, 0}};  // passes through P at t = 0.5
    EXPECT_THROW(evaluateSweep(probe), Error);
}

}  // namespace
}  // namespace illum
