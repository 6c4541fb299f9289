// SPDX-License-Identifier: Apache-2.0
// A model handed from the import's child to illum (model_transfer.h): the same model back,
// the child's error back as that error, and bytes that are not a consistent model refused
// with an error naming the file, never used.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include "illum/io/model_transfer.h"

namespace illum {
namespace {

ObjModel transferModel() {
    ObjModel m;
    m.mesh.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5};
    m.mesh.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    m.mesh.uvs = {0, 0, 1, 0, 0, 1, 1, 1};
    m.mesh.indices = {0, 1, 2};
    m.mesh.points = {3};
    m.mesh.groups = {"", "paint"};
    m.mesh.groupLines = {0, 0};
    m.mesh.faceGroup = {1};
    m.mesh.pointGroup = {0};
    auto image = std::make_shared<Texture>();
    image->width = 2;
    image->height = 1;
    image->path = "m.glb#0";
    image->texels = {255, 0, 0, 255, 0, 0, 255, 255};
    m.embeddedTextures = {nullptr, image};
    ObjMaterial paint;
    paint.name = "paint";
    paint.material.diffuseColor = Rgb(0.5, 0.25, 1.0);
    paint.material.shininess = Rgb(30.0);
    paint.maps.diffuse.texture = image;
    paint.maps.diffuse.scale[0] = 2.0f;
    paint.maps.diffuse.clamp = true;
    paint.mapPaths[1] = "m.glb#0";
    paint.where = {"m.glb", 0, 0};
    m.materials.push_back(paint);
    Warning approximated;
    approximated.where = SourceLocation{"m.glb", 3, 4};
    approximated.message = "something approximated";
    m.warnings.push_back(std::move(approximated));
    return m;
}

TEST(ModelTransfer, AModelComesBackAsItWas) {
    const ObjModel m = unpackModel(packModel(transferModel()), "m.glb");
    const ObjModel want = transferModel();
    EXPECT_EQ(m.mesh.positions, want.mesh.positions);
    EXPECT_EQ(m.mesh.normals, want.mesh.normals);
    EXPECT_EQ(m.mesh.uvs, want.mesh.uvs);
    EXPECT_EQ(m.mesh.indices, want.mesh.indices);
    EXPECT_EQ(m.mesh.points, want.mesh.points);
    EXPECT_EQ(m.mesh.groups, want.mesh.groups);
    EXPECT_EQ(m.mesh.faceGroup, want.mesh.faceGroup);
    EXPECT_EQ(m.mesh.pointGroup, want.mesh.pointGroup);
    ASSERT_EQ(m.embeddedTextures.size(), 2u);
    EXPECT_EQ(m.embeddedTextures[0], nullptr);
    ASSERT_NE(m.embeddedTextures[1], nullptr);
    EXPECT_EQ(m.embeddedTextures[1]->texels, want.embeddedTextures[1]->texels);
    ASSERT_EQ(m.materials.size(), 1u);
    const ObjMaterial& paint = m.materials[0];
    EXPECT_EQ(paint.name, "paint");
    EXPECT_EQ(paint.material.diffuseColor, Rgb(0.5, 0.25, 1.0));
    EXPECT_EQ(paint.material.shininess, Rgb(30.0));
    // The map and the file's image are one texture, as they were.
    EXPECT_EQ(paint.maps.diffuse.texture, m.embeddedTextures[1]);
    EXPECT_EQ(paint.maps.diffuse.scale[0], 2.0f);
    EXPECT_TRUE(paint.maps.diffuse.clamp);
    EXPECT_EQ(paint.mapPaths[1], "m.glb#0");
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_EQ(toString(m.warnings[0]), "m.glb:3:4: warning: something approximated");
}

TEST(ModelTransfer, TheChildsErrorIsThrownAsItWas) {
    try {
        unpackModel(packError(Error(SourceLocation{"m.dae", 12, 0}, "cannot import the model")),
                    "m.dae");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "m.dae:12: error: cannot import the model");
    }
}

std::string transferErrorOf(const std::string& bytes) {
    try {
        unpackModel(bytes, "m.ply");
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(ModelTransfer, InconsistentBytesAreRefused) {
    const std::string good = packModel(transferModel());
    const std::string prefix = "m.ply: error: cannot import the model: its reader sent ";
    EXPECT_EQ(transferErrorOf(""), prefix + "a truncated model");
    EXPECT_EQ(transferErrorOf(good.substr(0, good.size() / 2)), prefix + "a truncated model");
    EXPECT_EQ(transferErrorOf("garbage!"), prefix + "no model");
    EXPECT_EQ(transferErrorOf(good + "x"), prefix + "more than a model");
    // A triangle naming a vertex that is not there.
    ObjModel bad = transferModel();
    bad.mesh.indices[2] = 7;
    EXPECT_EQ(transferErrorOf(packModel(bad)), prefix + "vertex 7 of 4");
    bad = transferModel();
    bad.mesh.faceGroup[0] = 2;
    EXPECT_EQ(transferErrorOf(packModel(bad)), prefix + "group 2 of 2");
    bad = transferModel();
    bad.mesh.normals.pop_back();
    EXPECT_EQ(transferErrorOf(packModel(bad)), prefix + "a normal count");
    bad = transferModel();
    bad.mesh.positions[0] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(transferErrorOf(packModel(bad)), prefix + "a vertex beyond ±1e15");
    bad = transferModel();
    std::const_pointer_cast<Texture>(bad.embeddedTextures[1])->texels.pop_back();
    EXPECT_EQ(transferErrorOf(packModel(bad)), prefix + "a texture of the wrong size");
    bad = transferModel();
    bad.materials[0].material.diffuse = Rgb(-1.0);
    EXPECT_EQ(transferErrorOf(packModel(bad)).rfind(prefix + "a material whose kd", 0), 0u);
    bad = transferModel();
    bad.materials[0].material.ambient.g = std::numeric_limits<double>::infinity();
    EXPECT_EQ(transferErrorOf(packModel(bad)), prefix + "a material value that is not finite");
    bad = transferModel();
    bad.mesh.indices.clear();
    bad.mesh.faceGroup.clear();
    bad.mesh.points.clear();
    bad.mesh.pointGroup.clear();
    EXPECT_EQ(transferErrorOf(packModel(bad)), prefix + "a model with nothing to draw");
}

}  // namespace
}  // namespace illum
