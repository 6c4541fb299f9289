// SPDX-License-Identifier: Apache-2.0
// Dynamic objects as Embree instances (scene/two_level_build.cpp): an animation frame that
// changes only a mesh's transform, built with the previous frame to reuse, renders the same
// bits as a fresh build of that frame while sharing the mesh's object-space BVH and the static
// objects' BVH; the two-level build renders what the one-level build renders, but for the float
// rounding of a hit (1e-4), explain's terms included, shadows included.

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "illum/io/scene_yaml.h"
#include "illum/render/explain.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"

namespace illum {
namespace {

// A floor, two spheres, a static box and a static icosphere (a mesh in the static child, in
// world space), and a torus (object 2) that the animation moves.
const char* kScene = R"(
camera: {eye: [0, 5, 9], look_at: [0, 0.5, 0], up: [0, 1, 0], fov_y: 40}
ambient: 1
background: [0.1, 0.2, 0.3]
lights:
  - {type: point, position: [-3, 9, 5], intensity: 1}
materials:
  floor: {ka: 0.2, kd: 0.6, color: [0.8, 0.8, 0.7]}
  ball: {ka: 0.1, kd: 0.6, ks: 0.4, n: 20, color: [0.3, 0.5, 1]}
  ring: {ka: 0.1, kd: 0.6, ks: 0.5, n: 30, color: [1, 0.6, 0.2]}
objects:
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: floor}
  - {type: sphere, center: [-2.6, 1, -0.5], radius: 1, material: ball}
  - {type: torus, major: 1, minor: 0.35, segments: 48, sides: 24, material: ring}
  - {type: box, min: [-0.5, 0, -0.5], max: [0.5, 1, 0.5], material: ball,
     transform: [{rotate: [0, 1, 0, 30]}, {translate: [1.2, 0, -2.5]}]}
  - {type: icosphere, subdivisions: 2, radius: 0.6, center: [-0.8, 0.6, 2], material: ring}
  - {type: sphere, center: [2.6, 1, -0.5], radius: 1, material: ball}
output: {width: 96, height: 64, encoding: linear}
)";

constexpr int kTorus = 2;

// The torus at frame `frame` (0 or 1): tilted and lifted, then moved and turned.
glm::dmat4 torusTransform(int frame) {
    glm::dmat4 m(1.0);
    if (frame == 0) {
        m = glm::translate(m, glm::dvec3(0.0, 1.2, 0.3));
        m = glm::rotate(m, glm::radians(70.0), glm::dvec3(1.0, 0.0, 0.0));
    } else {
        m = glm::translate(m, glm::dvec3(0.4, 1.4, 0.6));
        m = glm::rotate(m, glm::radians(35.0), glm::dvec3(0.0, 0.0, 1.0));
        m = glm::rotate(m, glm::radians(60.0), glm::dvec3(1.0, 0.0, 0.0));
        m = glm::scale(m, glm::dvec3(1.1, 0.9, 1.1));
    }
    return m;
}

// The scene at `frame`, with the torus dynamic or not.
SceneDescription frameOf(const SceneDescription& base, int frame, bool dynamic) {
    SceneDescription d = base;
    d.objects[kTorus].transform = torusTransform(frame);
    d.objects[kTorus].dynamic = dynamic;
    return d;
}

SceneDescription baseScene(bool shadows = false) {
    SceneDescription d = loadSceneString(kScene, "instancing.yaml");
    d.shadows = shadows;
    return d;
}

struct Rendered {
    Image color;
    std::vector<Image> aovs;  // normal, depth
};

Rendered renderWithAovs(const Scene& scene) {
    RenderOptions options;
    options.aovs = {Aov::normal, Aov::depth};
    Rendered r;
    renderInto(scene, r.color, options, nullptr, &r.aovs);
    return r;
}

bool sameBits(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}

void expectSameBits(const Rendered& a, const Rendered& b) {
    EXPECT_TRUE(sameBits(a.color, b.color));
    ASSERT_EQ(a.aovs.size(), b.aovs.size());
    for (std::size_t i = 0; i < a.aovs.size(); ++i) EXPECT_TRUE(sameBits(a.aovs[i], b.aovs[i]));
}

// The largest per-channel difference, and how many pixels differ by more than `tolerance`.
struct Difference {
    double largest = 0.0;
    int beyond = 0;
};
Difference differenceOf(const Image& a, const Image& b, double tolerance) {
    Difference d;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            double pixel = 0.0;
            for (int c = 0; c < 3; ++c)
                pixel = std::max(pixel, std::fabs(static_cast<double>(a.at(x, y)[c]) -
                                                  static_cast<double>(b.at(x, y)[c])));
            d.largest = std::max(d.largest, pixel);
            if (pixel > tolerance) ++d.beyond;
        }
    return d;
}

TEST(Instancing, NextFrameWithReuseIsTheFreshBuildAndSharesTheMeshBvh) {
    const SceneDescription base = baseScene();
    const Scene first(frameOf(base, 0, true));
    const Scene next(frameOf(base, 1, true), &first);
    const Scene fresh(frameOf(base, 1, true));
    // Not the same objects (the torus moved), so not the whole geometry; but the torus's
    // object-space BVH and the static objects' BVH are shared, and a fresh build shares none.
    EXPECT_FALSE(next.sharesGeometryWith(first));
    EXPECT_TRUE(next.sharesMeshBvhWith(first, kTorus));
    EXPECT_TRUE(next.sharesStaticBvhWith(first));
    EXPECT_FALSE(fresh.sharesMeshBvhWith(first, kTorus));
    EXPECT_FALSE(fresh.sharesStaticBvhWith(first));
    EXPECT_FALSE(next.sharesMeshBvhWith(first, 4));  // the icosphere is static
    const Rendered a = renderWithAovs(next);
    const Rendered b = renderWithAovs(fresh);
    expectSameBits(a, b);
    // The torus did move.
    EXPECT_FALSE(sameBits(a.color, renderWithAovs(first).color));
    // Back to the first transform, reusing the second frame: the first frame's bits.
    const Scene back(frameOf(base, 0, true), &next);
    EXPECT_TRUE(back.sharesMeshBvhWith(first, kTorus));
    expectSameBits(renderWithAovs(back), renderWithAovs(first));
}

TEST(Instancing, EqualMeshDataSharesTheBvhAndOtherChangesRebuildTheStaticChild) {
    // The torus generated again by a second load: another TriangleMesh, the same data.
    const SceneDescription base = baseScene();
    const Scene first(frameOf(base, 0, true));
    const Scene next(frameOf(baseScene(), 1, true), &first);
    EXPECT_TRUE(next.sharesMeshBvhWith(first, kTorus));
    EXPECT_TRUE(next.sharesStaticBvhWith(first));
    expectSameBits(renderWithAovs(next), renderWithAovs(Scene(frameOf(base, 1, true))));
    // A static sphere moved: the static child is built again, the torus's BVH still shared.
    SceneDescription moved = frameOf(base, 1, true);
    moved.objects[1].center.x += 0.25;
    const Scene third(moved, &next);
    EXPECT_FALSE(third.sharesStaticBvhWith(next));
    EXPECT_TRUE(third.sharesMeshBvhWith(next, kTorus));
    expectSameBits(renderWithAovs(third), renderWithAovs(Scene(moved)));
    // A material edit alone shares the whole geometry, as without dynamic objects.
    SceneDescription edited = moved;
    edited.materials[0].diffuse = Rgb(0.5);
    const Scene fourth(edited, &third);
    EXPECT_TRUE(fourth.sharesGeometryWith(third));
    // A dynamic flag that changes is another build: the one-level one here.
    const Scene still(frameOf(base, 1, false), &next);
    EXPECT_FALSE(still.sharesGeometryWith(next));
    EXPECT_FALSE(still.sharesMeshBvhWith(next, kTorus));
}

TEST(Instancing, TwoLevelsRenderWhatOneLevelRenders) {
    const SceneDescription base = baseScene();
    for (int frame = 0; frame < 2; ++frame) {
        const Rendered instanced = renderWithAovs(Scene(frameOf(base, frame, true)));
        const Rendered flat = renderWithAovs(Scene(frameOf(base, frame, false)));
        // Only the float rounding of the torus's hits differs (Embree meets it in object
        // space): 1e-4 per channel, colour and AOVs.
        EXPECT_LE(differenceOf(instanced.color, flat.color, 1e-4).largest, 1e-4) << frame;
        EXPECT_LE(differenceOf(instanced.aovs[0], flat.aovs[0], 1e-4).largest, 1e-4) << frame;
        EXPECT_LE(differenceOf(instanced.aovs[1], flat.aovs[1], 1e-4).largest, 1e-4) << frame;
    }
}

TEST(Instancing, NoDynamicObjectIsTheOneLevelBuild) {
    // Without a dynamic object, reuse still shares the whole geometry only for the same
    // objects, and a moved mesh builds everything again.
    const SceneDescription base = baseScene();
    const Scene first(frameOf(base, 0, false));
    const Scene next(frameOf(base, 1, false), &first);
    EXPECT_FALSE(next.sharesGeometryWith(first));
    EXPECT_FALSE(next.sharesStaticBvhWith(first));
    EXPECT_FALSE(next.sharesMeshBvhWith(first, kTorus));
    expectSameBits(renderWithAovs(next), renderWithAovs(Scene(frameOf(base, 1, false))));
}

TEST(Instancing, ExplainOnTheInstancedMeshGivesTheOneLevelTerms) {
    const SceneDescription base = baseScene(true);
    const Scene instanced(frameOf(base, 1, true));
    const Scene flat(frameOf(base, 1, false));
    int explained = 0;
    for (int y = 2; y < 64; y += 3) {
        for (int x = 2; x < 96; x += 3) {
            const PixelExplanation a = explainPixel(instanced, x, y);
            const PixelExplanation b = explainPixel(flat, x, y);
            ASSERT_EQ(a.hit, b.hit) << x << "," << y;
            if (!a.hit || a.object != kTorus) continue;
            ASSERT_EQ(b.object, kTorus) << x << "," << y;
            ++explained;
            const auto near3 = [&](const auto& p, const auto& q, const char* what) {
                for (int c = 0; c < 3; ++c)
                    EXPECT_NEAR(p[c], q[c], 1e-5) << what << " at " << x << "," << y;
            };
            EXPECT_TRUE(a.isMesh);
            EXPECT_EQ(a.material, b.material);
            EXPECT_NEAR(a.distance, b.distance, 1e-5);
            near3(a.surface.position, b.surface.position, "P");
            near3(a.surface.normal, b.surface.normal, "N");
            near3(a.breakdown.ambient, b.breakdown.ambient, "ambient");
            near3(a.breakdown.diffuse, b.breakdown.diffuse, "diffuse");
            near3(a.breakdown.specular, b.breakdown.specular, "specular");
            near3(a.breakdown.total, b.breakdown.total, "total");
            near3(a.final, b.final, "final");
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.barycentric[k], b.barycentric[k], 1e-5);
            ASSERT_EQ(a.lights.size(), b.lights.size());
            for (std::size_t l = 0; l < a.lights.size(); ++l) {
                EXPECT_NEAR(a.lights[l].nDotL, b.lights[l].nDotL, 1e-5);
                near3(a.lights[l].diffuse, b.lights[l].diffuse, "light diffuse");
                near3(a.lights[l].specular, b.lights[l].specular, "light specular");
                near3(a.visibility[l], b.visibility[l], "visibility");
            }
        }
    }
    EXPECT_GT(explained, 20);
}

TEST(Instancing, TheDynamicMeshCastsItsShadowOnTheFloor) {
    const SceneDescription lit = baseScene(false);
    const SceneDescription shadowed = baseScene(true);
    const Scene first(frameOf(shadowed, 0, true));
    const Scene next(frameOf(shadowed, 1, true), &first);
    ASSERT_TRUE(next.sharesMeshBvhWith(first, kTorus));
    const Rendered withShadows = renderWithAovs(next);
    expectSameBits(withShadows, renderWithAovs(Scene(frameOf(shadowed, 1, true))));
    // The torus's shadow: floor pixels (the torus's own pixels excepted) darker with
    // shadows, and fewer of them once the torus is gone.
    const Image without = render(Scene(frameOf(lit, 1, true)));
    SceneDescription noTorus = frameOf(shadowed, 1, true);
    noTorus.objects[kTorus].transform = glm::translate(glm::dmat4(1.0), glm::dvec3(0, -50, 0));
    const Image noTorusShadows = render(Scene(noTorus));
    noTorus.shadows = false;
    const Image noTorusLit = render(Scene(noTorus));
    const auto darker = [](const Image& a, const Image& b) {
        int n = 0;
        for (int y = 0; y < a.height; ++y)
            for (int x = 0; x < a.width; ++x)
                if (a.at(x, y)[0] + 1e-3f < b.at(x, y)[0]) ++n;
        return n;
    };
    const int shadowPixels = darker(withShadows.color, without);
    EXPECT_GT(shadowPixels, darker(noTorusShadows, noTorusLit) + 50);
    // And the one-level build's shadow is the same, but for hits' rounding: a pixel or two on
    // the shadow's edge may differ.
    const Image flat = render(Scene(frameOf(shadowed, 1, false)));
    EXPECT_LE(differenceOf(withShadows.color, flat, 1e-4).beyond, 2);
    // The shadow follows the torus.
    EXPECT_FALSE(sameBits(withShadows.color, renderWithAovs(first).color));
}

}  // namespace
}  // namespace illum
