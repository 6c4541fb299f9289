// SPDX-License-Identifier: Apache-2.0
// The renderer shades four hits at once in float lanes (Float4), `eval` and `explain` one point
// in double: both are instantiations of the same templates (terms_core.h, depth_cue.h,
// combine.h). Here every term of the Float4 instantiation is compared with the double one, term
// by term, on random inputs: each lane gets its own point, normal, viewer and visibility, and
// its result must match the double evaluation of that lane's inputs to float precision.

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "illum/math/lanes.h"
#include "illum/shading/combine.h"
#include "illum/shading/depth_cue.h"
#include "illum/shading/terms_core.h"

namespace illum {
namespace {

constexpr int kRounds = 400;

// The tolerance of one float result against its double counterpart: float's rounding grows
// with the exponent n (x^n amplifies a relative error of x by n).
double tolerance(double expected, double exponent = 1.0) {
    return 2e-6 + 4e-6 * (1.0 + exponent) * std::fabs(expected);
}

class Random {
  public:
    explicit Random(unsigned seed) : engine_(seed) {}
    double uniform(double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(engine_);
    }
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(engine_); }
    // A float-representable value, so that both instantiations see the same input.
    double f(double lo, double hi) { return static_cast<float>(uniform(lo, hi)); }
    Vec3 point(double r) { return {f(-r, r), f(-r, r), f(-r, r)}; }
    Vec3 unit() {
        for (;;) {
            const Vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
            const double l = glm::length(v);
            if (l > 0.1 && l <= 1.0) {
                const Vec3 u = v / l;
                return {static_cast<float>(u.x), static_cast<float>(u.y), static_cast<float>(u.z)};
            }
        }
    }

  private:
    std::mt19937 engine_;
};

Material randomMaterial(Random& r) {
    static const double kExponents[] = {0.0, 1.0, 2.0, 5.0, 27.0, 100.0, 3.5, 12.25};
    Material m;
    m.ambient = Rgb(r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1));
    m.diffuse = Rgb(r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1));
    m.specular = Rgb(r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1));
    const double n = kExponents[r.pick(8)];
    // Sometimes one exponent per channel.
    m.shininess = r.pick(3) == 0 ? Rgb(n, kExponents[r.pick(8)], kExponents[r.pick(8)]) : Rgb(n);
    m.diffuseColor = Rgb(r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1));
    m.specularColor = Rgb(r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1));
    m.emission = r.pick(4) == 0 ? Rgb(r.uniform(0, 0.2)) : Rgb(0.0);
    m.specularWeight = r.pick(2) == 0 ? SpecularWeight::constant : SpecularWeight::schlick;
    return m;
}

Light randomLight(Random& r) {
    Light l;
    l.type = static_cast<LightType>(r.pick(3));
    l.position = r.point(8.0);
    l.direction = r.unit();
    l.intensity = Rgb(r.uniform(0, 2), r.uniform(0, 2), r.uniform(0, 2));
    l.attenuation = static_cast<AttenuationMode>(r.pick(4));
    l.constant = r.uniform(0, 2);
    l.linear = r.uniform(0, 1);
    l.quadratic = r.uniform(0, 0.5);
    l.cutoffDegrees = r.pick(4) == 0 ? 180.0 : r.uniform(10, 90);
    l.spotExponent = static_cast<double>(r.pick(20));
    return l;
}

// Four lanes of inputs and their double copies.
struct LaneInputs {
    Vec3 p[kLanes4], n[kLanes4], v[kLanes4];
    Rgb visibility[kLanes4];
    V3<Float4> p4, n4, v4, visibility4;
};

V3<Float4> gather(const Vec3 (&values)[kLanes4]) {
    V3<Float4> out{};
    for (int k = 0; k < kLanes4; ++k) {
        out.x[k] = static_cast<float>(values[k].x);
        out.y[k] = static_cast<float>(values[k].y);
        out.z[k] = static_cast<float>(values[k].z);
    }
    return out;
}

V3<double> toV3(const Vec3& v) { return {v.x, v.y, v.z}; }
double at(Float4 v, int k) { return v[k]; }
Vec3 at(const V3<Float4>& v, int k) { return {v.x[k], v.y[k], v.z[k]}; }

LaneInputs randomInputs(Random& r) {
    LaneInputs in;
    for (int k = 0; k < kLanes4; ++k) {
        in.p[k] = r.point(3.0);
        in.n[k] = r.unit();
        in.v[k] = r.unit();
        const bool shadowed = r.pick(4) == 0;
        in.visibility[k] = shadowed ? Rgb(r.f(0, 1), r.f(0, 1), r.f(0, 1)) : Rgb(1.0);
    }
    in.p4 = gather(in.p);
    in.n4 = gather(in.n);
    in.v4 = gather(in.v);
    in.visibility4 = gather(in.visibility);
    return in;
}

void expectNear(double actual, double expected, double tol, const std::string& what) {
    if (std::isinf(expected)) {
        EXPECT_EQ(actual, expected) << what;
        return;
    }
    EXPECT_NEAR(actual, expected, tol) << what;
}

void expectNear3(const Vec3& actual, const V3<double>& expected, double exponent,
                 const std::string& what) {
    expectNear(actual.x, expected.x, tolerance(expected.x, exponent), what + ".x");
    expectNear(actual.y, expected.y, tolerance(expected.y, exponent), what + ".y");
    expectNear(actual.z, expected.z, tolerance(expected.z, exponent), what + ".z");
}

// Whether a lane sits on an edge where the float and double instantiations may fall on either
// side (N·L at 0, the spot cone's rim, a light within rounding of the point): skipped.
bool nearEdge(const LightTermsT<double>& t, const Light& light) {
    if (std::fabs(t.nDotL) < 1e-4) return true;
    if (std::fabs(t.rDotV) < 1e-4 || std::fabs(t.nDotH) < 1e-4) return true;
    if (light.type == LightType::spot && light.cutoffDegrees < 180.0) {
        const Vec3 s = safeNormalize(light.direction);
        const double cosAngle = -dot(t.toLight, toV3(s));
        if (std::fabs(cosAngle - std::cos(light.cutoffDegrees * (M_PI / 180.0))) < 1e-4)
            return true;
    }
    return t.distance < 1e-3;
}

// anyOf and allOf of Float4's masks (one instruction each) against their definition: any
// bit of any lane, every bit of every lane.
TEST(LanesParity, MaskReductions) {
    const int values[] = {0, -1, 1, 0x40000000, static_cast<int>(0x80000000u), -2, 7};
    for (const int a : values)
        for (const int b : values)
            for (const int c : values)
                for (const int d : values) {
                    const Mask4 m = {a, b, c, d};
                    EXPECT_EQ(anyOf(m), (a | b | c | d) != 0)
                        << a << ' ' << b << ' ' << c << ' ' << d;
                    EXPECT_EQ(allOf(m), (a & b & c & d) == -1)
                        << a << ' ' << b << ' ' << c << ' ' << d;
                }
    const Float4 x = {1.0f, 2.0f, 3.0f, 4.0f};
    EXPECT_TRUE(anyOf(x > 3.5f));
    EXPECT_FALSE(allOf(x > 3.5f));
    EXPECT_TRUE(allOf(x > 0.5f));
    EXPECT_FALSE(anyOf(x > 4.5f));
}

TEST(LanesParity, PowerOf) {
    Random r(1);
    for (int round = 0; round < kRounds; ++round) {
        const double n = r.pick(2) ? static_cast<double>(r.pick(300)) : r.uniform(0, 50);
        Float4 x4{};
        for (int k = 0; k < kLanes4; ++k) x4[k] = static_cast<float>(r.uniform(0, 1));
        const Float4 y4 = powerOf(x4, n);
        for (int k = 0; k < kLanes4; ++k) {
            const double expected = powerOf(static_cast<double>(x4[k]), n);
            expectNear(y4[k], expected, tolerance(expected, n), "x^" + std::to_string(n));
        }
    }
}

TEST(LanesParity, DistanceAttenuationAndSpotFactor) {
    Random r(2);
    for (int round = 0; round < kRounds; ++round) {
        const Light light = randomLight(r);
        Float4 d4{};
        Vec3 l[kLanes4];
        for (int k = 0; k < kLanes4; ++k) {
            d4[k] = static_cast<float>(r.uniform(0.05, 20));
            l[k] = r.unit();
        }
        const Float4 f4 = distanceAttenuationT(light, d4);
        const Float4 s4 = spotFactorT(light, gather(l));
        for (int k = 0; k < kLanes4; ++k) {
            const double f = distanceAttenuationT(light, static_cast<double>(d4[k]));
            expectNear(f4[k], f, tolerance(f), "f_att");
            const double cosAngle = -glm::dot(l[k], safeNormalize(light.direction));
            if (std::fabs(cosAngle - std::cos(light.cutoffDegrees * (M_PI / 180.0))) < 1e-4)
                continue;
            const double s = spotFactorT(light, toV3(l[k]));
            expectNear(s4[k], s, tolerance(s, light.spotExponent), "spot");
        }
    }
}

TEST(LanesParity, SpecularWeight) {
    Random r(3);
    for (int round = 0; round < kRounds; ++round) {
        Material m = randomMaterial(r);
        m.specularWeight = SpecularWeight::schlick;
        Float4 c4{};
        for (int k = 0; k < kLanes4; ++k) c4[k] = static_cast<float>(r.uniform(-0.2, 1));
        const V3<Float4> w4 = specularWeightT(m, c4);
        for (int k = 0; k < kLanes4; ++k)
            expectNear3(at(w4, k), specularWeightT(m, static_cast<double>(c4[k])), 1.0, "W");
    }
}

TEST(LanesParity, EveryLightTermTermByTerm) {
    Random r(4);
    int compared = 0;
    for (int round = 0; round < kRounds; ++round) {
        const Material m = randomMaterial(r);
        const Light light = randomLight(r);
        const LaneInputs in = randomInputs(r);
        const double n = std::max({m.shininess.r, m.shininess.g, m.shininess.b});
        for (SpecularModel model : {SpecularModel::phong, SpecularModel::blinn}) {
            const LightTermsT<Float4> t4 =
                lightTermsT(in.p4, in.n4, in.v4, m, light, model, in.visibility4, Detail::full);
            for (int k = 0; k < kLanes4; ++k) {
                const LightTermsT<double> t =
                    lightTermsT(toV3(in.p[k]), toV3(in.n[k]), toV3(in.v[k]), m, light, model,
                                toV3(in.visibility[k]), Detail::full);
                if (nearEdge(t, light)) continue;
                ++compared;
                const std::string where = "round " + std::to_string(round) + " lane " +
                                          std::to_string(k) + " " +
                                          std::string(nameOf(light.type)) + " ";
                expectNear3(at(t4.toLight, k), t.toLight, 1.0, where + "L");
                expectNear3(at(t4.reflected, k), t.reflected, 1.0, where + "R");
                expectNear3(at(t4.halfway, k), t.halfway, 1.0, where + "H");
                expectNear(at(t4.distance, k), t.distance, tolerance(t.distance), where + "d");
                expectNear(at(t4.attenuation, k), t.attenuation,
                           tolerance(t.attenuation, light.spotExponent), where + "f_att");
                expectNear(at(t4.spot, k), t.spot, tolerance(t.spot, light.spotExponent),
                           where + "spot");
                expectNear(at(t4.nDotL, k), t.nDotL, tolerance(t.nDotL), where + "N.L");
                expectNear(at(t4.rDotV, k), t.rDotV, tolerance(t.rDotV), where + "R.V");
                expectNear(at(t4.nDotH, k), t.nDotH, tolerance(t.nDotH), where + "N.H");
                expectNear3(at(t4.diffuse, k), t.diffuse, 1.0 + light.spotExponent,
                            where + "diffuse");
                expectNear3(at(t4.specular, k), t.specular, 1.0 + n + light.spotExponent,
                            where + "specular");
            }
        }
    }
    EXPECT_GT(compared, kRounds * 4);  // most lanes are off every edge
}

TEST(LanesParity, TheWholeModelSumsAndTotal) {
    Random r(5);
    for (int round = 0; round < kRounds; ++round) {
        const Material m = randomMaterial(r);
        std::vector<Light> lights(1 + static_cast<std::size_t>(r.pick(3)));
        for (Light& l : lights) l = randomLight(r);
        // Only non-spot lights: the sums have no per-lane edge test to skip a cone's rim.
        for (Light& l : lights)
            if (l.type == LightType::spot) l.type = LightType::point;
        const LaneInputs in = randomInputs(r);
        ModelOptions options;
        options.specularModel = r.pick(2) ? SpecularModel::phong : SpecularModel::blinn;
        options.ambient = r.pick(4) != 0;
        options.diffuse = r.pick(4) != 0;
        options.specular = r.pick(4) != 0;
        const Rgb ia(r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1));
        const double n = std::max({m.shininess.r, m.shininess.g, m.shininess.b});
        bool edge[kLanes4] = {};
        for (int k = 0; k < kLanes4; ++k)
            for (const Light& l : lights)
                edge[k] =
                    edge[k] ||
                    nearEdge(lightTermsT(toV3(in.p[k]), toV3(in.n[k]), toV3(in.v[k]), m, l,
                                         options.specularModel, V3<double>{1, 1, 1}, Detail::full),
                             l);
        const auto none = [](std::size_t, const auto&) {};
        const SumsT<Float4> s4 = shadeT<Float4>(
            in.p4, in.n4, in.v4, m, ia, lights, options,
            [&](std::size_t) { return in.visibility4; }, Detail::sums, none);
        for (int k = 0; k < kLanes4; ++k) {
            if (edge[k]) continue;
            const SumsT<double> s = shadeT<double>(
                toV3(in.p[k]), toV3(in.n[k]), toV3(in.v[k]), m, ia, lights, options,
                [&](std::size_t) { return toV3(in.visibility[k]); }, Detail::sums, none);
            const double e = 1.0 + n;
            expectNear3(at(s4.ambient, k), s.ambient, 1.0, "ambient");
            expectNear3(at(s4.diffuse, k), s.diffuse, 1.0, "diffuse");
            expectNear3(at(s4.specular, k), s.specular, e, "specular");
            expectNear3(at(s4.emission, k), s.emission, 1.0, "emission");
            expectNear3(at(s4.total, k), s.total, e, "total");
        }
    }
}

TEST(LanesParity, DepthCueDissolveAndTheCombiningStep) {
    Random r(6);
    for (int round = 0; round < kRounds; ++round) {
        DepthCue cue;
        cue.front = r.uniform(0, 5);
        cue.back = cue.front + r.uniform(0.5, 20);
        cue.frontScale = r.uniform(0, 1);
        cue.backScale = r.uniform(0, 1);
        cue.color = Rgb(r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1));
        Float4 depth4{}, opacity4{};
        Vec3 local[kLanes4], reflected[kLanes4], transmitted[kLanes4], behind[kLanes4];
        for (int k = 0; k < kLanes4; ++k) {
            depth4[k] = static_cast<float>(r.uniform(0, 30));
            opacity4[k] = static_cast<float>(r.uniform(0, 1));
            local[k] = r.point(1.0) + Vec3(1.0);
            reflected[k] = r.point(0.5) + Vec3(0.5);
            transmitted[k] = r.point(0.5) + Vec3(0.5);
            behind[k] = r.point(1.0) + Vec3(1.0);
        }
        const Float4 s04 = depthCueScaleT(cue, depth4);
        const bool dissolved = r.pick(2) != 0;
        const HitPartsT<Float4> parts4{gather(local), gather(reflected), gather(transmitted),
                                       dissolved,     opacity4,          gather(behind)};
        const CombinedT<Float4> c4 = combineT(parts4, &cue, s04);
        const V3<Float4> cued4 = applyDepthCueT(gather(local), s04, cue.color);
        const V3<Float4> blend4 = dissolveT(opacity4, gather(local), gather(behind));
        for (int k = 0; k < kLanes4; ++k) {
            const double depth = depth4[k];
            if (std::fabs(depth - cue.front) < 1e-4 || std::fabs(depth - cue.back) < 1e-4) continue;
            const double s0 = depthCueScaleT(cue, depth);
            expectNear(s04[k], s0, tolerance(s0), "s0");
            const double d = opacity4[k];
            expectNear3(at(cued4, k), applyDepthCueT(toV3(local[k]), s0, cue.color), 1.0,
                        "depth cue");
            expectNear3(at(blend4, k), dissolveT(d, toV3(local[k]), toV3(behind[k])), 1.0,
                        "dissolve");
            const CombinedT<double> c =
                combineT<double>({toV3(local[k]), toV3(reflected[k]), toV3(transmitted[k]),
                                  dissolved, d, toV3(behind[k])},
                                 &cue, s0);
            expectNear3(at(c4.beforeDepthCue, k), c.beforeDepthCue, 1.0, "composite");
            expectNear3(at(c4.color, k), c.color, 1.0, "combined");
        }
    }
}

}  // namespace
}  // namespace illum
