// SPDX-License-Identifier: Apache-2.0
#include "illum/shading/optics.h"

#include <cmath>

#include <gtest/gtest.h>

namespace illum {
namespace {

constexpr double kOpticsTol = 1e-12;

TEST(Reflect, MirrorsAboutTheNormal) {
    const Vec3 r = reflect(glm::normalize(Vec3(1, -1, 0)), Vec3(0, 1, 0));
    EXPECT_NEAR(r.x, 1.0 / std::sqrt(2.0), kOpticsTol);
    EXPECT_NEAR(r.y, 1.0 / std::sqrt(2.0), kOpticsTol);
    EXPECT_NEAR(r.z, 0.0, kOpticsTol);
}

TEST(Reflect, OfMinusLIsTheLecturesR) {
    // R = 2N(N·L) − L with N = +y, L = (0.6, 0.8, 0): R = (−0.6, 0.8, 0).
    const Vec3 r = reflect(-Vec3(0.6, 0.8, 0.0), Vec3(0, 1, 0));
    EXPECT_NEAR(r.x, -0.6, kOpticsTol);
    EXPECT_NEAR(r.y, 0.8, kOpticsTol);
}

TEST(Refract, NormalIncidenceGoesStraightThrough) {
    const auto t = refract(Vec3(0, -1, 0), Vec3(0, 1, 0), 1.0 / 1.5);
    ASSERT_TRUE(t);
    EXPECT_NEAR(t->x, 0.0, kOpticsTol);
    EXPECT_NEAR(t->y, -1.0, kOpticsTol);
}

TEST(Refract, ThirtyDegreesIntoGlass) {
    // Snell: sin θr = sin 30° / 1.5 = 1/3, so T = (1/3, −√(8/9), 0), unit length.
    const Vec3 d(std::sin(M_PI / 6.0), -std::cos(M_PI / 6.0), 0.0);
    const auto t = refract(d, Vec3(0, 1, 0), 1.0 / 1.5);
    ASSERT_TRUE(t);
    EXPECT_NEAR(t->x, 1.0 / 3.0, kOpticsTol);
    EXPECT_NEAR(t->y, -std::sqrt(8.0 / 9.0), kOpticsTol);
    EXPECT_NEAR(glm::length(*t), 1.0, kOpticsTol);
}

TEST(Refract, CriticalAngleLeavingGlass) {
    // From glass (1.5) into air: sin θc = 1/1.5, θc ≈ 41.81°. Just below it the ray leaves
    // almost along the surface; just beyond, total internal reflection.
    const double critical = std::asin(1.0 / 1.5);
    const Vec3 n(0, 1, 0);  // the normal on the incident (inside) side
    const auto refractAt = [&](double theta) {
        return refract(Vec3(std::sin(theta), -std::cos(theta), 0.0), n, 1.5);
    };
    const auto below = refractAt(critical - 1e-4);
    ASSERT_TRUE(below);
    // sin θr = 1.5 sin θi, so the exit angle is close to 90°.
    EXPECT_NEAR(below->x, 1.5 * std::sin(critical - 1e-4), 1e-12);
    EXPECT_GT(below->x, 0.999);
    EXPECT_FALSE(refractAt(critical + 1e-4));
    EXPECT_FALSE(refractAt(60.0 * M_PI / 180.0));
}

TEST(SecondaryWeights, KrAndFilteredKtAndTotalInternalReflection) {
    Material glass;
    glass.reflection = Rgb(0.1);
    glass.transmission = Rgb(0.9);
    glass.transmissionColor = Rgb(1.0, 0.5, 0.25);
    const SecondaryWeights w = secondaryWeights(glass, false);
    EXPECT_EQ(w.reflected, Rgb(0.1));
    EXPECT_NEAR(w.transmitted.r, 0.9, 1e-15);
    EXPECT_NEAR(w.transmitted.g, 0.45, 1e-15);
    EXPECT_NEAR(w.transmitted.b, 0.225, 1e-15);
    // TIR: all of kt goes to the reflection (kr + kt = 1), nothing is transmitted.
    const SecondaryWeights tir = secondaryWeights(glass, true);
    EXPECT_NEAR(tir.reflected.r, 1.0, 1e-15);
    EXPECT_EQ(tir.transmitted, Rgb(0.0));
}

TEST(Schlick, NormalIncidenceIsF0AndGrazingIsOne) {
    // F0 = ((1 − 1.5)/(1 + 1.5))² = 0.04, either way across the interface.
    EXPECT_NEAR(schlick(1.0, 1.0, 1.5), 0.04, 1e-15);
    EXPECT_NEAR(schlick(1.0, 1.5, 1.0), 0.04, 1e-15);
    EXPECT_NEAR(schlick(0.0, 1.0, 1.5), 1.0, 1e-15);
    // cos θ = 0.5: 0.04 + 0.96·0.5^5 = 0.07.
    EXPECT_NEAR(schlick(0.5, 1.0, 1.5), 0.07, 1e-15);
}

TEST(SecondaryWeights, SchlickSplitsKrPlusKtOnlyWhenAsked) {
    Material glass;
    glass.reflection = Rgb(0.1);
    glass.transmission = Rgb(0.9);
    glass.transmissionColor = Rgb(1.0, 0.5, 0.25);
    // Without fresnel: the factor is ignored.
    EXPECT_EQ(secondaryWeights(glass, false, 0.3).reflected, Rgb(0.1));
    glass.fresnel = FresnelMode::schlick;
    const SecondaryWeights w = secondaryWeights(glass, false, 0.3);
    EXPECT_NEAR(w.reflected.r, 1.0 * 0.3, 1e-15);                             // (kr + kt)·F
    EXPECT_NEAR(w.transmitted.g, 0.9 * 0.7 * 0.5, 1e-15);                     // kt·(1 − F)·Tc
    EXPECT_NEAR(secondaryWeights(glass, true, 0.3).reflected.r, 1.0, 1e-15);  // TIR
}

TEST(ShadowTransmittance, KtTimesTcThroughGlassAndOneMinusDThroughADissolve) {
    Material glass;
    glass.transmission = Rgb(0.5);
    glass.transmissionColor = Rgb(1.0, 0.5, 0.25);
    const Rgb t = shadowTransmittance(glass, 1.0);
    EXPECT_NEAR(t.r, 0.5, 1e-15);
    EXPECT_NEAR(t.b, 0.125, 1e-15);
    EXPECT_EQ(shadowTransmittance(Material{}, 1.0), Rgb(0.0));  // opaque
    // d = 0.25 of a non-transmitting surface: 0.75 gets through.
    EXPECT_NEAR(shadowTransmittance(Material{}, 0.25).g, 0.75, 1e-15);
}

}  // namespace
}  // namespace illum
