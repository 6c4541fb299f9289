// SPDX-License-Identifier: Apache-2.0
// Every expected value is worked out by hand from docs/model.md §2–4, in double precision, without
// calling the function under test.

#include "illum/shading/terms.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "illum/shading/validate.h"
#include "illum/util/error.h"

namespace illum {
namespace {

constexpr double kTol = 1e-12;

void expectRgb(const Rgb& actual, double r, double g, double b, double tol = kTol) {
    EXPECT_NEAR(actual.r, r, tol);
    EXPECT_NEAR(actual.g, g, tol);
    EXPECT_NEAR(actual.b, b, tol);
}

// The lecture's sphere-grid coefficients (ka = 0.1, kd = 0.45, ks = 0.5, n = 27), white.
Material gridMaterial() {
    Material m;
    m.ambient = Rgb(0.1);
    m.diffuse = Rgb(0.45);
    m.specular = Rgb(0.5);
    m.shininess = Rgb(27.0);
    return m;
}

Light pointLight(Vec3 position, Rgb intensity = Rgb(1.0)) {
    Light light;
    light.position = position;
    light.intensity = intensity;
    return light;
}

// Point at the origin, N = +y, light straight above at (0, 5, 0), viewer at (0, 5, 5):
// L = (0, 1, 0), d = 5, N·L = 1, R = L, V = (0, 1, 1)/√2, R·V = 1/√2,
// H = (0, 1 + 1/√2, 1/√2)/|…| so N·H = cos 22.5°.
struct LectureSetup {
    SurfacePoint surface{{0, 0, 0}, {0, 1, 0}};
    Viewer viewer{false, {0, 5, 5}, {0, 0, -1}};
    Light light = pointLight({0, 5, 0});
};

TEST(Ambient, IsKaTimesIaTimesOdPerChannel) {
    Material m;
    m.ambient = Rgb(0.1, 0.2, 0.3);
    m.diffuseColor = Rgb(0.5, 1.0, 0.25);
    // 0.1·1·0.5, 0.2·0.5·1, 0.3·2·0.25
    expectRgb(ambientTerm(m, Rgb(1.0, 0.5, 2.0)), 0.05, 0.1, 0.15);
}

TEST(Ambient, IsNeverAttenuatedAndIndependentOfGeometry) {
    Material m = gridMaterial();
    LectureSetup s;
    s.light.attenuation = AttenuationMode::quadratic;
    const Breakdown b = shade(s.surface, s.viewer, m, Rgb(1.0), std::vector<Light>{s.light}, {});
    expectRgb(b.ambient, 0.1, 0.1, 0.1);
}

TEST(Diffuse, LambertAtSixtyDegrees) {
    // L = (sin 60°, cos 60°, 0): light at 2L, d = 2, N·L = 0.5; 0.45·1·1·0.5 = 0.225.
    const Vec3 position(std::sqrt(3.0), 1.0, 0.0);
    Material m = gridMaterial();
    m.specular = Rgb(0.0);
    const LightTerms t = lightTerms({{0, 0, 0}, {0, 1, 0}}, Vec3(0, 0, 1), m, pointLight(position),
                                    SpecularModel::phong);
    EXPECT_NEAR(t.distance, 2.0, kTol);
    EXPECT_NEAR(t.nDotL, 0.5, kTol);
    EXPECT_NEAR(t.attenuation, 1.0, kTol);
    expectRgb(t.diffuse, 0.225, 0.225, 0.225);
}

TEST(Diffuse, DoesNotDependOnTheViewer) {
    const Material m = gridMaterial();
    const Light light = pointLight({1, 4, 2});
    const SurfacePoint s{{0, 0, 0}, {0, 1, 0}};
    const LightTerms a =
        lightTerms(s, glm::normalize(Vec3(0, 1, 1)), m, light, SpecularModel::phong);
    const LightTerms b =
        lightTerms(s, glm::normalize(Vec3(3, 1, -2)), m, light, SpecularModel::phong);
    EXPECT_EQ(a.diffuse, b.diffuse);
}

TEST(Elementary, TheLectureExampleTermByTerm) {
    LectureSetup s;
    const Material m = gridMaterial();
    std::vector<LightTerms> per(1);
    const std::vector<Light> lights{s.light};
    const Breakdown b = shade(s.surface, s.viewer, m, Rgb(1.0), lights, {}, {}, per);
    const double invSqrt2 = 1.0 / std::sqrt(2.0);
    const double cos225 = std::cos(M_PI / 8.0);
    EXPECT_NEAR(per[0].distance, 5.0, kTol);
    EXPECT_NEAR(per[0].attenuation, 1.0, kTol);
    EXPECT_NEAR(per[0].nDotL, 1.0, kTol);
    EXPECT_NEAR(per[0].rDotV, invSqrt2, kTol);
    EXPECT_NEAR(per[0].nDotH, cos225, kTol);
    expectRgb(b.toViewer, 0.0, invSqrt2, invSqrt2);
    expectRgb(b.ambient, 0.1, 0.1, 0.1);
    expectRgb(b.diffuse, 0.45, 0.45, 0.45);
    // ks·(1/√2)^27 = 0.5·2^-13.5
    const double spec = 0.5 * std::pow(2.0, -13.5);
    expectRgb(b.specular, spec, spec, spec);
    expectRgb(b.total, 0.55 + spec, 0.55 + spec, 0.55 + spec);
}

TEST(Specular, BlinnUsesTheHalfwayVectorAndDiffersFromPhong) {
    LectureSetup s;
    const Material m = gridMaterial();
    const LightTerms phong =
        lightTerms(s.surface, Vec3(0, 1, 1) / std::sqrt(2.0), m, s.light, SpecularModel::phong);
    const LightTerms blinn =
        lightTerms(s.surface, Vec3(0, 1, 1) / std::sqrt(2.0), m, s.light, SpecularModel::blinn);
    const double phongSpec = 0.5 * std::pow(std::cos(M_PI / 4.0), 27.0);  // α = 45°
    const double blinnSpec = 0.5 * std::pow(std::cos(M_PI / 8.0), 27.0);  // N·H: 22.5°
    expectRgb(phong.specular, phongSpec, phongSpec, phongSpec);
    expectRgb(blinn.specular, blinnSpec, blinnSpec, blinnSpec);
    EXPECT_GT(blinn.specular.r, 100.0 * phong.specular.r);  // a much wider highlight
    EXPECT_EQ(phong.diffuse, blinn.diffuse);
}

TEST(Specular, ExponentIsPerChannel) {
    LectureSetup s;
    Material m = gridMaterial();
    m.shininess = Rgb(1.0, 2.0, 4.0);
    const LightTerms t =
        lightTerms(s.surface, Vec3(0, 1, 1) / std::sqrt(2.0), m, s.light, SpecularModel::phong);
    // 0.5·(1/√2)^1, 0.5·(1/√2)^2, 0.5·(1/√2)^4
    expectRgb(t.specular, 0.5 / std::sqrt(2.0), 0.25, 0.125);
}

TEST(Specular, MirrorDirectionAtGrazingIncidenceWithN200) {
    // Light 89° from N; the viewer exactly along R gives R·V = 1, so Is = ks·Ip even at n = 200,
    // and 5° off the mirror direction cos(5°)^200.
    const double theta = 89.0 * M_PI / 180.0;
    const Vec3 l(std::sin(theta), std::cos(theta), 0.0);
    const Vec3 r(-std::sin(theta), std::cos(theta), 0.0);
    Material m = gridMaterial();
    m.shininess = Rgb(200.0);
    const SurfacePoint s{{0, 0, 0}, {0, 1, 0}};
    const LightTerms onMirror = lightTerms(s, r, m, pointLight(10.0 * l), SpecularModel::phong);
    EXPECT_NEAR(onMirror.rDotV, 1.0, 1e-12);
    expectRgb(onMirror.specular, 0.5, 0.5, 0.5, 1e-9);
    expectRgb(onMirror.diffuse, 0.45 * std::cos(theta), 0.45 * std::cos(theta),
              0.45 * std::cos(theta), 1e-12);

    const double off = theta - 5.0 * M_PI / 180.0;  // V tilted 5° towards N within the plane
    const Vec3 v(-std::sin(off), std::cos(off), 0.0);
    const LightTerms offMirror = lightTerms(s, v, m, pointLight(10.0 * l), SpecularModel::phong);
    const double expected = 0.5 * std::pow(std::cos(5.0 * M_PI / 180.0), 200.0);
    expectRgb(offMirror.specular, expected, expected, expected, 1e-12);
}

TEST(Specular, NoHighlightFromALightBehindTheSurface) {
    // Light below the surface, viewer at its mirror direction: N·L < 0, nothing at all.
    const Material m = gridMaterial();
    const SurfacePoint s{{0, 0, 0}, {0, 1, 0}};
    const LightTerms t = lightTerms(s, glm::normalize(Vec3(-1, -1, 0)), m, pointLight({1, -1, 0}),
                                    SpecularModel::phong);
    EXPECT_LT(t.nDotL, 0.0);
    EXPECT_GT(t.rDotV, 0.99);  // R·V alone would light it
    expectRgb(t.diffuse, 0, 0, 0);
    expectRgb(t.specular, 0, 0, 0);
}

TEST(Specular, NoHighlightWhenTheLightGrazesExactly) {
    const Material m = gridMaterial();
    const LightTerms t = lightTerms({{0, 0, 0}, {0, 1, 0}}, Vec3(-1, 0, 0), m,
                                    pointLight({3, 0, 0}), SpecularModel::phong);
    EXPECT_EQ(t.nDotL, 0.0);
    expectRgb(t.specular, 0, 0, 0);
    expectRgb(t.diffuse, 0, 0, 0);
}

TEST(Specular, ExponentZeroGivesOneWhereLit) {
    // n = 0: (·)^0 = 1 wherever N·L > 0, even with R·V < 0.
    LectureSetup s;
    Material m = gridMaterial();
    m.shininess = Rgb(0.0);
    const LightTerms t = lightTerms(s.surface, Vec3(0, -1, 0), m, s.light, SpecularModel::phong);
    EXPECT_LT(t.rDotV, 0.0);
    expectRgb(t.specular, 0.5, 0.5, 0.5);
}

TEST(Colour, FoleyFormWithOdAndOsPerChannel) {
    // I_λ = ka·Ia_λ·Od_λ + f_att·Ip_λ·[kd·Od_λ·(N·L) + ks·Os_λ·(R·V)^n]; R·V = 1 here.
    Material m;
    m.ambient = Rgb(0.2);
    m.diffuse = Rgb(0.5);
    m.specular = Rgb(0.4);
    m.shininess = Rgb(10.0);
    m.diffuseColor = Rgb(1.0, 0.5, 0.0);
    m.specularColor = Rgb(0.0, 0.5, 1.0);
    const SurfacePoint s{{0, 0, 0}, {0, 1, 0}};
    const Viewer viewer{false, {0, 3, 0}, {0, 0, -1}};
    const std::vector<Light> lights{pointLight({0, 2, 0}, Rgb(1.0, 0.8, 0.6))};
    const Breakdown b = shade(s, viewer, m, Rgb(0.5, 1.0, 1.0), lights, {});
    expectRgb(b.ambient, 0.2 * 0.5 * 1.0, 0.2 * 1.0 * 0.5, 0.0);
    expectRgb(b.diffuse, 1.0 * 0.5 * 1.0, 0.8 * 0.5 * 0.5, 0.0);
    expectRgb(b.specular, 0.0, 0.8 * 0.4 * 0.5, 0.6 * 0.4 * 1.0);
    expectRgb(b.total, 0.1 + 0.5, 0.1 + 0.2 + 0.16, 0.24);
}

TEST(Attenuation, ModesAtDistanceFour) {
    Light light;
    light.attenuation = AttenuationMode::none;
    EXPECT_DOUBLE_EQ(distanceAttenuation(light, 4.0), 1.0);
    light.attenuation = AttenuationMode::linear;
    EXPECT_DOUBLE_EQ(distanceAttenuation(light, 4.0), 0.25);
    light.attenuation = AttenuationMode::quadratic;
    EXPECT_DOUBLE_EQ(distanceAttenuation(light, 4.0), 0.0625);
    light.attenuation = AttenuationMode::polynomial;
    light.constant = 1.0;
    light.linear = 0.5;
    light.quadratic = 0.25;
    EXPECT_DOUBLE_EQ(distanceAttenuation(light, 4.0), 1.0 / (1.0 + 2.0 + 4.0));
}

TEST(Attenuation, LinearAndQuadraticAreUnclampedNearTheLight) {
    Light light;
    light.attenuation = AttenuationMode::linear;
    EXPECT_DOUBLE_EQ(distanceAttenuation(light, 0.5), 2.0);
    light.attenuation = AttenuationMode::quadratic;
    EXPECT_DOUBLE_EQ(distanceAttenuation(light, 0.5), 4.0);
}

TEST(Attenuation, PolynomialIsClampedAtOne) {
    Light light;
    light.attenuation = AttenuationMode::polynomial;
    light.constant = 0.5;  // 1/0.5 = 2 → min(1, 2) = 1
    light.linear = 0.0;
    light.quadratic = 0.0;
    EXPECT_DOUBLE_EQ(distanceAttenuation(light, 1.0), 1.0);
    light.constant = 0.0;  // all zero: 1/0 = ∞ → 1, never NaN
    EXPECT_DOUBLE_EQ(distanceAttenuation(light, 1.0), 1.0);
}

TEST(Attenuation, AppliesToDiffuseAndSpecularButNotAmbient) {
    LectureSetup s;
    s.light.attenuation = AttenuationMode::quadratic;  // d = 5 → 1/25
    const Material m = gridMaterial();
    const Breakdown b = shade(s.surface, s.viewer, m, Rgb(1.0), std::vector<Light>{s.light}, {});
    const double spec = 0.5 * std::pow(2.0, -13.5) / 25.0;
    expectRgb(b.ambient, 0.1, 0.1, 0.1);
    expectRgb(b.diffuse, 0.45 / 25.0, 0.45 / 25.0, 0.45 / 25.0);
    expectRgb(b.specular, spec, spec, spec);
}

TEST(Lights, DirectionalHasConstantLAndNoAttenuation) {
    Light light;
    light.type = LightType::directional;
    light.direction = glm::normalize(Vec3(0, -1, -1));
    light.attenuation = AttenuationMode::quadratic;  // ignored: f_att = 1
    const Material m = gridMaterial();
    for (const Vec3& p : {Vec3(0, 0, 0), Vec3(100, 0, -40)}) {
        const LightTerms t =
            lightTerms({p, {0, 1, 0}}, Vec3(0, 1, 0), m, light, SpecularModel::phong);
        EXPECT_NEAR(t.toLight.y, 1.0 / std::sqrt(2.0), kTol);
        EXPECT_NEAR(t.toLight.z, 1.0 / std::sqrt(2.0), kTol);
        EXPECT_DOUBLE_EQ(t.attenuation, 1.0);
        EXPECT_TRUE(std::isinf(t.distance));
        expectRgb(t.diffuse, 0.45 / std::sqrt(2.0), 0.45 / std::sqrt(2.0), 0.45 / std::sqrt(2.0));
    }
}

TEST(Lights, SpotFactorInsideAndOutsideTheCone) {
    Light spot;
    spot.type = LightType::spot;
    spot.position = Vec3(0, 4, 0);
    spot.direction = Vec3(0, -1, 0);
    spot.cutoffDegrees = 30.0;
    spot.spotExponent = 2.0;
    Material m = gridMaterial();
    m.specular = Rgb(0.0);
    // Point (3, 0, 0): angle off axis atan(3/4) = 36.87° > 30° → dark.
    const LightTerms outside =
        lightTerms({{3, 0, 0}, {0, 1, 0}}, Vec3(0, 1, 0), m, spot, SpecularModel::phong);
    EXPECT_DOUBLE_EQ(outside.spot, 0.0);
    expectRgb(outside.diffuse, 0, 0, 0);
    // Point (1, 0, 0): cos = 4/√17, factor (4/√17)² = 16/17; N·L = 4/√17.
    const LightTerms inside =
        lightTerms({{1, 0, 0}, {0, 1, 0}}, Vec3(0, 1, 0), m, spot, SpecularModel::phong);
    EXPECT_NEAR(inside.spot, 16.0 / 17.0, kTol);
    const double expected = 16.0 / 17.0 * 0.45 * 4.0 / std::sqrt(17.0);
    expectRgb(inside.diffuse, expected, expected, expected);
}

TEST(Viewer, InfiniteViewerHasConstantV) {
    const Viewer viewer{true, {0, 0, 0}, glm::normalize(Vec3(0, -1, -1))};
    for (const Vec3& p : {Vec3(0, 0, 0), Vec3(7, -3, 2)}) {
        const Vec3 v = toViewer(viewer, p);
        expectRgb(v, 0.0, 1.0 / std::sqrt(2.0), 1.0 / std::sqrt(2.0));
    }
}

TEST(Viewer, LocalViewerDependsOnThePoint) {
    const Viewer viewer{false, {0, 4, 0}, {0, 0, -1}};
    expectRgb(toViewer(viewer, {3, 0, 0}), -0.6, 0.8, 0.0);
}

TEST(Model, TermSwitchesDropTerms) {
    LectureSetup s;
    ModelOptions options;
    options.ambient = false;
    options.specular = false;
    const Breakdown b =
        shade(s.surface, s.viewer, gridMaterial(), Rgb(1.0), std::vector<Light>{s.light}, options);
    expectRgb(b.total, 0.45, 0.45, 0.45);
}

TEST(Model, TwoLightsAddAndVisibilityScales) {
    LectureSetup s;
    Material m = gridMaterial();
    m.specular = Rgb(0.0);
    const std::vector<Light> lights{s.light, pointLight({0, 2, 0}, Rgb(0.5))};
    const std::vector<Rgb> visibility{Rgb(1.0), Rgb(0.0, 1.0, 0.5)};
    const Breakdown b = shade(s.surface, s.viewer, m, Rgb(1.0), lights, {}, visibility);
    // 0.1 + 0.45 + 0.5·0.45·(0, 1, 0.5)
    expectRgb(b.total, 0.55, 0.55 + 0.225, 0.55 + 0.1125);
}

TEST(Robustness, DegenerateGeometryNeverGivesNaN) {
    const Material m = gridMaterial();
    const SurfacePoint s{{0, 0, 0}, {0, 1, 0}};
    // Light at the point itself.
    const LightTerms atPoint =
        lightTerms(s, Vec3(0, 1, 0), m, pointLight({0, 0, 0}), SpecularModel::blinn);
    // V exactly opposite L: H = 0/0.
    const LightTerms opposite =
        lightTerms(s, Vec3(0, -1, 0), m, pointLight({0, 1, 0}), SpecularModel::blinn);
    // Viewer at the point: V = 0.
    const Breakdown viewerAtPoint = shade(s, Viewer{false, {0, 0, 0}, {0, 0, -1}}, m, Rgb(1.0),
                                          std::vector<Light>{pointLight({0, 1, 0})}, {});
    for (const Rgb& c : {atPoint.diffuse, atPoint.specular, opposite.diffuse, opposite.specular,
                         viewerAtPoint.total}) {
        EXPECT_TRUE(isFinite(c));
    }
    EXPECT_TRUE(std::isfinite(opposite.nDotH));
}

TEST(Validation, RejectsNegativeCoefficientsAndExponents) {
    Material m;
    m.diffuse = Rgb(0.5, -0.1, 0.5);
    auto bad = check(m);
    ASSERT_TRUE(bad);
    EXPECT_EQ(bad->field, "kd");
    m = Material{};
    m.shininess = Rgb(-1.0);
    bad = check(m);
    ASSERT_TRUE(bad);
    EXPECT_EQ(bad->field, "n");
    EXPECT_THROW(validate(m), Error);
    m = Material{};
    m.specular = Rgb(std::numeric_limits<double>::quiet_NaN());
    ASSERT_TRUE(check(m));
    EXPECT_EQ(check(m)->field, "ks");
    EXPECT_FALSE(check(Material{}));
}

TEST(Validation, RejectsBadLights) {
    Light light;
    light.intensity = Rgb(-1.0);
    EXPECT_EQ(check(light)->field, "intensity");
    light = Light{};
    light.quadratic = -0.5;
    EXPECT_EQ(check(light)->field, "kq");
    light = Light{};
    light.type = LightType::spot;
    light.cutoffDegrees = 0.0;
    EXPECT_EQ(check(light)->field, "cutoff");
    light = Light{};
    light.type = LightType::directional;
    light.direction = Vec3(0.0);
    EXPECT_EQ(check(light)->field, "direction");
}

TEST(Specular, SchlickWeightReplacesKsOnlyWhenAsked) {
    // N = +y, light along (0, 1, 1)/√2: N·L = cos 45°; viewer on the mirror direction
    // R = (0, 1, −1)/√2, so R·V = 1 and the highlight factor is 1.
    const SurfacePoint surface{{0, 0, 0}, {0, 1, 0}};
    const Light light = pointLight({0, 5, 5});
    const Vec3 v = glm::normalize(Vec3(0, 1, -1));
    Material m;
    m.specular = Rgb(0.2);
    m.shininess = Rgb(10.0);
    const double nl = std::sqrt(0.5);
    const LightTerms constant = lightTerms(surface, v, m, light, SpecularModel::phong);
    expectRgb(constant.specular, 0.2, 0.2, 0.2, 1e-12);
    m.specularWeight = SpecularWeight::schlick;
    const LightTerms weighted = lightTerms(surface, v, m, light, SpecularModel::phong);
    // W(θ) = ks + (1 − ks)(1 − cos θ)^5, cos θ = N·L.
    const double w = 0.2 + 0.8 * std::pow(1.0 - nl, 5.0);
    expectRgb(weighted.specular, w, w, w, 1e-12);
    expectRgb(weighted.diffuse, constant.diffuse.r, constant.diffuse.g, constant.diffuse.b);
}

TEST(Model, EmissionAddsToTheTotal) {
    Material m = gridMaterial();
    m.emission = Rgb(0.5, 0.25, 0.125);
    const LectureSetup s;
    const Breakdown plain = shade(s.surface, s.viewer, gridMaterial(), Rgb(1.0),
                                  std::vector<Light>{s.light}, ModelOptions{});
    const Breakdown lit =
        shade(s.surface, s.viewer, m, Rgb(1.0), std::vector<Light>{s.light}, ModelOptions{});
    expectRgb(lit.emission, 0.5, 0.25, 0.125);
    expectRgb(lit.total, plain.total.r + 0.5, plain.total.g + 0.25, plain.total.b + 0.125);
}

}  // namespace
}  // namespace illum
