// SPDX-License-Identifier: Apache-2.0
// Triangle meshes rendered flat, Gouraud and Phong (docs/model.md §8), against
// colours this test works out itself: its own ray–triangle intersection (Möller–Trumbore)
// over the mesh's triangles, its own Phong terms. The mesh's vertices come from the library
// (makeIcosphere); the shading under test does not.

#include <cmath>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "illum/io/scene_yaml.h"
#include "illum/render/renderer.h"
#include "illum/scene/mesh.h"

namespace illum {
namespace {

using D3 = glm::dvec3;

constexpr int kSize = 48;
const D3 kEye(0.4, 0.6, 5.0);
const D3 kLight(3.0, 4.0, 5.0);
constexpr double kKa = 0.1, kKd = 0.6, kKs = 0.5, kN = 20.0;

// The scene: a unit icosphere at the origin, one white point light, Phong highlights.
std::string sceneText(int subdivisions, const char* shading, const char* shape = "icosphere") {
    return fmt::format(
        "camera: {{eye: [{}, {}, {}], look_at: [0, 0, 0], fov_y: 30}}\n"
        "lights: [{{position: [{}, {}, {}]}}]\n"
        "materials: {{m: {{ka: {}, kd: {}, ks: {}, n: {}}}}}\n"
        "objects: [{{type: {}, {}material: m}}]\n"
        "model: {{specular: phong, shading: {}}}\n"
        "output: {{width: {}, height: {}, encoding: linear}}\n",
        kEye.x, kEye.y, kEye.z, kLight.x, kLight.y, kLight.z, kKa, kKd, kKs, kN, shape,
        std::string(shape) == "icosphere" ? fmt::format("subdivisions: {}, ", subdivisions)
                                          : std::string("center: [0, 0, 0], radius: 1, "),
        shading, kSize, kSize);
}

// SPEC §3: ka·Ia·Od + f_att·Ip·[kd·Od·max(N·L, 0) + ks·Os·max(R·V, 0)^n], white, Ia = Ip = 1.
double phong(const D3& p, const D3& n, const D3& v) {
    const D3 l = glm::normalize(kLight - p);
    const double nl = glm::dot(n, l);
    double i = kKa;
    if (nl > 0.0) {
        const D3 r = 2.0 * nl * n - l;
        i += kKd * nl + kKs * std::pow(std::max(glm::dot(r, v), 0.0), kN);
    }
    return i;
}

// The centre ray of pixel (x, y) (SPEC §9.2).
D3 rayDirection(int x, int y) {
    const D3 f = glm::normalize(-kEye);
    const D3 r = glm::normalize(glm::cross(f, D3(0, 1, 0)));
    const D3 u = glm::cross(r, f);
    const double h = std::tan(15.0 * M_PI / 180.0);
    return glm::normalize(f + ((2.0 * (x + 0.5) / kSize - 1.0) * h) * r +
                          ((1.0 - 2.0 * (y + 0.5) / kSize) * h) * u);
}

struct MeshHit {
    std::size_t triangle;
    double t, b1, b2;
};

// Möller–Trumbore against every triangle; the nearest hit.
std::optional<MeshHit> intersect(const TriangleMesh& m, const D3& o, const D3& d) {
    std::optional<MeshHit> best;
    for (std::size_t tri = 0; tri < m.triangleCount(); ++tri) {
        D3 p[3];
        for (int k = 0; k < 3; ++k) {
            const std::size_t at = 3 * static_cast<std::size_t>(m.indices[3 * tri + k]);
            p[k] = D3(m.positions[at], m.positions[at + 1], m.positions[at + 2]);
        }
        const D3 e1 = p[1] - p[0], e2 = p[2] - p[0];
        const D3 pv = glm::cross(d, e2);
        const double det = glm::dot(e1, pv);
        if (std::abs(det) < 1e-12) continue;
        const D3 tv = o - p[0];
        const double b1 = glm::dot(tv, pv) / det;
        const D3 qv = glm::cross(tv, e1);
        const double b2 = glm::dot(d, qv) / det;
        const double t = glm::dot(e2, qv) / det;
        if (b1 < 0 || b2 < 0 || b1 + b2 > 1 || t <= 0) continue;
        if (!best || t < best->t) best = MeshHit{tri, t, b1, b2};
    }
    return best;
}

D3 vertex(const TriangleMesh& m, std::uint32_t v, bool normal) {
    const std::vector<float>& a = normal ? m.normals : m.positions;
    const std::size_t at = 3 * static_cast<std::size_t>(v);
    return {a[at], a[at + 1], a[at + 2]};
}

Image renderMeshText(const std::string& text) {
    return render(Scene(loadSceneString(text, "mesh.yaml")));
}

// Compares every pixel whose ray hits a triangle away from its edges (where the test and
// Embree may pick different neighbours) with `expected`.
template <typename Expected>
int compareHits(const Image& image, const TriangleMesh& mesh, Expected&& expected, double tol) {
    int compared = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const D3 d = rayDirection(x, y);
            const auto hit = intersect(mesh, kEye, d);
            if (!hit) {
                EXPECT_EQ(image.rgb(x, y), Rgb(0.0)) << x << "," << y;
                continue;
            }
            if (std::min({hit->b1, hit->b2, 1.0 - hit->b1 - hit->b2}) < 2e-3) continue;
            const double want = expected(*hit, d);
            const Rgb got = image.rgb(x, y);
            EXPECT_NEAR(got.r, want, tol)
                << "pixel " << x << "," << y << " triangle " << hit->triangle;
            EXPECT_EQ(got.r, got.g);
            ++compared;
        }
    }
    return compared;
}

TEST(MeshShading, FlatIsOneColourPerFaceEvaluatedAtTheCentroid) {
    const TriangleMesh mesh = makeIcosphere(2);
    const Image image = renderMeshText(sceneText(2, "flat"));
    const int compared = compareHits(
        image, mesh,
        [&](const MeshHit& h, const D3&) {
            D3 p[3];
            for (int k = 0; k < 3; ++k)
                p[k] = vertex(mesh, mesh.indices[3 * h.triangle + k], false);
            const D3 c = (p[0] + p[1] + p[2]) / 3.0;
            const D3 n = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
            return phong(c, n, glm::normalize(kEye - c));
        },
        2e-5);
    EXPECT_GT(compared, 500);
}

TEST(MeshShading, GouraudIsLinearBetweenTheVertexColours) {
    const TriangleMesh mesh = makeIcosphere(2);
    const Image image = renderMeshText(sceneText(2, "gouraud"));
    const int compared = compareHits(
        image, mesh,
        [&](const MeshHit& h, const D3&) {
            const double w[3] = {1.0 - h.b1 - h.b2, h.b1, h.b2};
            double sum = 0.0;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = mesh.indices[3 * h.triangle + k];
                const D3 p = vertex(mesh, v, false);
                sum += w[k] * phong(p, vertex(mesh, v, true), glm::normalize(kEye - p));
            }
            return sum;
        },
        2e-5);
    EXPECT_GT(compared, 500);
}

TEST(MeshShading, PhongInterpolatesNormalsPerPixel) {
    const TriangleMesh mesh = makeIcosphere(2);
    const Image image = renderMeshText(sceneText(2, "phong"));
    const int compared = compareHits(
        image, mesh,
        [&](const MeshHit& h, const D3& d) {
            const double w[3] = {1.0 - h.b1 - h.b2, h.b1, h.b2};
            D3 n(0.0);
            for (int k = 0; k < 3; ++k)
                n += w[k] * vertex(mesh, mesh.indices[3 * h.triangle + k], true);
            const D3 p = kEye + h.t * d;
            return phong(p, glm::normalize(n), glm::normalize(kEye - p));
        },
        1e-4);
    EXPECT_GT(compared, 500);
}

TEST(MeshShading, PhongApproachesTheAnalyticSphereAsSubdivisionGrows) {
    const Image sphere = renderMeshText(sceneText(0, "phong", "sphere"));
    double previous = 1e9;
    for (int s : {1, 2, 4}) {
        const Image mesh = renderMeshText(sceneText(s, "phong"));
        double sum = 0.0;
        int n = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                if (sphere.rgb(x, y) == Rgb(0.0) || mesh.rgb(x, y) == Rgb(0.0)) continue;
                sum += std::abs(sphere.rgb(x, y).r - mesh.rgb(x, y).r);
                ++n;
            }
        const double mean = sum / n;
        EXPECT_LT(mean, previous) << "subdivisions " << s;
        previous = mean;
    }
    EXPECT_LT(previous, 2e-3);
}

TEST(MeshShading, ObjectShadingOverridesTheModel) {
    const std::string flatModel = sceneText(2, "flat");
    std::string perObject = flatModel;
    perObject.replace(perObject.find("subdivisions: 2, "), 17, "subdivisions: 2, shading: phong, ");
    const Image a = renderMeshText(perObject);
    const Image b = renderMeshText(sceneText(2, "phong"));
    EXPECT_EQ(a.pixels, b.pixels);
}

}  // namespace
}  // namespace illum
