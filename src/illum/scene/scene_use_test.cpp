// SPDX-License-Identifier: Apache-2.0
// What a scene's geometry is built for (SceneUse): a big mesh built for one frame or for many
// renders the same image; a scene sharing another's geometry keeps what that one was built
// for (and Embree's build differs: MEDIUM's BVH is the smaller); documents, which are rendered
// again at each edit, build for many frames.

#include <string>

#include <gtest/gtest.h>

#include "illum/illum.h"
#include "illum/io/scene_yaml.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"

namespace illum {
namespace {

// 327,680 triangles: over the 200,000 from which the use picks Embree's build quality.
const char* kBigMesh = R"(
camera: {eye: [0, 0.4, 3], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 40}
ambient: 0.2
lights:
  - {type: point, position: [2, 3, 4], intensity: 1}
materials:
  ball: {ka: 0.2, kd: 0.6, ks: 0.4, n: 30, color: [0.9, 0.5, 0.2]}
objects:
  - {type: icosphere, subdivisions: 7, radius: 1, material: ball, shading: flat}
output: {width: 96, height: 64, encoding: linear}
)";

TEST(SceneUse, ABigMeshBuiltForManyFramesRendersWhatOneFrameRenders) {
    const SceneDescription d = loadSceneString(kBigMesh, "big.yaml");
    const Scene one(d);
    const Scene many(d, SceneUse::manyFrames);
    EXPECT_EQ(one.builtFor(), SceneUse::oneFrame);
    EXPECT_EQ(many.builtFor(), SceneUse::manyFrames);
    const Image a = render(one);
    const Image b = render(many);
    EXPECT_TRUE(a.pixels == b.pixels);  // the same floats (no NaN here)
    // Embree's MEDIUM build (binned SAH) gives a smaller BVH than its Morton builder (LOW).
    EXPECT_GT(many.acceleratorBytes(), 0);
    EXPECT_LT(many.acceleratorBytes(), one.acceleratorBytes());

    // An edit that keeps the objects shares the geometry and what it was built for.
    SceneDescription edited = d;
    edited.materials[0].diffuse = Rgb(0.3);
    const Scene shared(edited, &many);
    EXPECT_TRUE(shared.sharesGeometryWith(many));
    EXPECT_EQ(shared.builtFor(), SceneUse::manyFrames);
    EXPECT_EQ(shared.acceleratorBytes(), many.acceleratorBytes());
}

TEST(SceneUse, LongAnimationsAreManyFrames) {
    EXPECT_EQ(sceneUseFor(1), SceneUse::oneFrame);
    EXPECT_EQ(sceneUseFor(31), SceneUse::oneFrame);
    EXPECT_EQ(sceneUseFor(32), SceneUse::manyFrames);
    EXPECT_EQ(sceneUseFor(250), SceneUse::manyFrames);
}

TEST(SceneUse, DocumentsAndTheirFramesAreBuiltForManyFrames) {
    const SceneDocument doc = SceneDocument::lecture();
    EXPECT_EQ(detail::sceneOf(doc).builtFor(), SceneUse::manyFrames);
    const SceneDocument moved = doc.withOverrides({"objects.0.radius=0.5"});
    EXPECT_EQ(detail::sceneOf(moved).builtFor(), SceneUse::manyFrames);
}

}  // namespace
}  // namespace illum
