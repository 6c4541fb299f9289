// SPDX-License-Identifier: Apache-2.0
// The formats read through assimp (docs/formats.md), each from a small file written here:
// STL (ASCII, binary), PLY (ASCII with colours, a binary point cloud, lines), OFF, glTF (JSON
// with a data: buffer, binary .glb), Collada; FBX and 3DS written by assimp's own exporters
// from a scene built here. Materials are checked against the tables of docs/formats.md, the
// expected values worked out by hand from the rules there.

#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Exporter.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "illum/io/assimp_test_models.h"
#include "illum/io/load_limits.h"
#include "illum/io/model_reader.h"
#include "illum/io/obj_scene.h"
#include "illum/output/image_io.h"
#include "illum/testing/env_setting.h"

namespace illum {
namespace {

using namespace assimp_test;  // NOLINT(google-build-using-namespace): the tests' own helpers

TEST(AssimpReader, ExtensionsPickTheReader) {
    for (const char* p :
         {"a.gltf", "a.GLB", "b/c.ply", "x.stl", "x.dae", "x.fbx", "x.3ds", "x.off"}) {
        EXPECT_TRUE(isAssimpPath(p)) << p;
        EXPECT_TRUE(isModelPath(p)) << p;
    }
    EXPECT_FALSE(isAssimpPath("a.obj"));
    EXPECT_TRUE(isModelPath("a.OBJ"));
    EXPECT_FALSE(isModelPath("scene.yaml"));
    EXPECT_FALSE(isModelPath("model.blend"));  // assimp reads it, illum does not offer it
}

TEST(AssimpReader, TheChildsHugePagesFollowTheSetting) {
    // The import's child decides on its own (util/huge_pages.h): on, off and measured import
    // alike; a setting it does not know is the import's error.
    const std::string stl =
        "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 2 0 0\n"
        "   vertex 0 3 0\n  endloop\n endfacet\nendsolid t\n";
    for (const char* setting : {"on", "off", "auto"}) {
        const testing::EnvSetting guard("ILLUM_HUGE_PAGES", setting);
        EXPECT_EQ(read(stl, "stl").mesh.triangleCount(), 1u) << setting;
    }
    const testing::EnvSetting guard("ILLUM_HUGE_PAGES", "maybe");
    EXPECT_EQ(importErrorOf(stl, "stl"),
              "error: ILLUM_HUGE_PAGES=maybe: unknown setting (expected auto, on or off)");
}

TEST(AssimpReader, AsciiStlIsOneTriangleWithTheDefaultMaterial) {
    const ObjModel m = read(
        "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 2 0 0\n"
        "   vertex 0 3 0\n  endloop\n endfacet\nendsolid t\n",
        "stl");
    ASSERT_EQ(m.mesh.triangleCount(), 1u);
    ASSERT_EQ(m.mesh.groups.size(), 1u);
    EXPECT_EQ(m.mesh.groups[0], "");  // assimp's placeholder: the scene's default material
    EXPECT_TRUE(m.materials.empty());
    float hi[3] = {0, 0, 0};
    for (std::size_t i = 0; i < m.mesh.positions.size(); ++i)
        hi[i % 3] = std::max(hi[i % 3], m.mesh.positions[i]);
    EXPECT_EQ(hi[0], 2.0f);
    EXPECT_EQ(hi[1], 3.0f);
}

// Binary STL: an 80-byte header, the facet count, 50 bytes a facet.
std::string binaryStl(std::uint32_t declared, int written) {
    std::string s(80, ' ');
    put(s, declared);
    for (int f = 0; f < written; ++f) {
        for (float x : {0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put(s, x);
        put(s, std::uint16_t{0});
    }
    return s;
}

TEST(AssimpReader, BinaryStl) {
    const ObjModel m = read(binaryStl(2, 2), "stl");
    // Two copies of one triangle, their identical vertices joined.
    EXPECT_EQ(m.mesh.triangleCount(), 2u);
    EXPECT_EQ(m.mesh.vertexCount(), 3u);
}

TEST(AssimpReader, StlCornersAreJoinedIntoSharedVertices) {
    // Two facets sharing an edge: STL writes their 6 corners apart; joined, 4 vertices (so
    // that the shared edge is no crease).
    const ObjModel m = read(
        "solid q\n"
        "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\n"
        "endfacet\n"
        "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\n"
        "endfacet\nendsolid q\n",
        "stl");
    EXPECT_EQ(m.mesh.triangleCount(), 2u);
    EXPECT_EQ(m.mesh.vertexCount(), 4u);
}

TEST(AssimpReader, PlyVertexColoursAreOdWithTheVertexColourMaterial) {
    const ObjModel m = read(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 51\n3 0 1 2\n",
        "ply");
    ASSERT_EQ(m.mesh.triangleCount(), 1u);
    ASSERT_EQ(m.mesh.colors.size(), 9u);
    // Each vertex's colour, the byte over 255; which vertex is which by its position.
    for (std::size_t v = 0; v < 3; ++v) {
        const float x = m.mesh.positions[3 * v], y = m.mesh.positions[3 * v + 1];
        const float* c = &m.mesh.colors[3 * v];
        if (x == 1.0f) {
            EXPECT_EQ(c[1], 1.0f);
        } else if (y == 1.0f) {
            EXPECT_NEAR(c[2], 0.2, 1e-6);
        } else {
            EXPECT_EQ(c[0], 1.0f);
        }
    }
    ASSERT_EQ(m.mesh.groups.size(), 1u);
    EXPECT_EQ(m.mesh.groups[0], "vertex-colors");
    const ObjMaterial* vc = materialNamed(m, "vertex-colors");
    ASSERT_NE(vc, nullptr);
    // docs/formats.md, "Vertex colours": the generated default with white Od.
    expectModelRgb(vc->material.diffuseColor, Rgb(1.0), "Od");
    expectModelRgb(vc->material.ambient, Rgb(1.0), "ka");
    expectModelRgb(vc->material.diffuse, Rgb(0.72), "kd");
}

TEST(AssimpReader, BinaryPlyPointCloudIsPoints) {
    std::string s =
        "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
        "property float y\nproperty float z\nend_header\n";
    for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f}) put(s, x);
    const ObjModel m = read(s, "ply");
    EXPECT_EQ(m.mesh.triangleCount(), 0u);
    EXPECT_EQ(m.mesh.points.size(), 4u);
    EXPECT_TRUE(m.mesh.drawsAnything());
}

TEST(AssimpReader, PlyEdgesAreLineSegments) {
    const ObjModel m = read(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
        "end_header\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
        "ply");
    // A "face" of two indices is a line for assimp.
    EXPECT_EQ(m.mesh.triangleCount(), 0u);
    EXPECT_EQ(m.mesh.segmentCount(), 1u);
}

TEST(AssimpReader, OffQuadIsTwoTriangles) {
    const ObjModel m = read("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n", "off");
    EXPECT_EQ(m.mesh.triangleCount(), 2u);
    EXPECT_EQ(m.mesh.vertexCount(), 4u);
}

// base colour b = (0.8, 0.4, 0.2), metallic m = 0.25, roughness r = 0.5.
const char* kMetal =
    R"({"name": "metal", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.4, 0.2, 1],
 "metallicFactor": 0.25, "roughnessFactor": 0.5}, "emissiveFactor": [0.1, 0, 0]})";

void expectMetal(const ObjModel& m) {
    ASSERT_EQ(m.mesh.triangleCount(), 1u);
    const ObjMaterial* metal = materialNamed(m, "metal");
    ASSERT_NE(metal, nullptr);
    ASSERT_EQ(m.mesh.groups.size(), 1u);
    EXPECT_EQ(m.mesh.groups[0], "metal");
    const Material& x = metal->material;
    // kd·Od = b·(1 − m) = 0.75·(0.8, 0.4, 0.2) = (0.6, 0.3, 0.15), kd = 1.
    expectModelRgb(x.diffuse, Rgb(1.0), "kd");
    expectModelRgb(x.diffuseColor, Rgb(0.6, 0.3, 0.15), "Od");
    // ks·Os = F0 = 0.04·0.75 + b·0.25 = 0.03 + (0.2, 0.1, 0.05) = (0.23, 0.13, 0.08).
    expectModelRgb(x.specular, Rgb(1.0), "ks");
    expectModelRgb(x.specularColor, Rgb(0.23, 0.13, 0.08), "Os");
    expectModelRgb(x.ambient, Rgb(1.0), "ka");
    // α = r² = 0.25, n = 2/α² − 2 = 2/0.0625 − 2 = 30.
    expectModelRgb(x.shininess, Rgb(30.0), "n");
    expectModelRgb(x.emission, Rgb(0.1, 0.0, 0.0), "Ke");
}

TEST(AssimpReader, GltfMetallicRoughnessFollowsTheTable) {
    expectMetal(
        read(gltfJson("data:application/octet-stream;base64," + base64(triangleBuffer()), kMetal),
             "gltf"));
}

TEST(AssimpReader, GlbMetallicRoughnessFollowsTheTable) {
    expectMetal(read(glbOf(gltfJson("", kMetal), triangleBuffer()), "glb"));
}

TEST(AssimpReader, GltfPrimitiveWithoutAMaterialTakesTheScenesDefault) {
    // assimp adds glTF's default material (white metal, roughness 1) for it: not a material
    // of the file, so the group is "" (the generated scene's default), as for a PLY.
    const ObjModel m = read(
        gltfJson("data:application/octet-stream;base64," + base64(triangleBuffer()), ""), "gltf");
    ASSERT_EQ(m.mesh.groups.size(), 1u);
    EXPECT_EQ(m.mesh.groups[0], "");
    EXPECT_TRUE(m.materials.empty());
    // A named material of the file is kept, and the default after it is unused.
    const ObjModel named =
        read(gltfJson("data:application/octet-stream;base64," + base64(triangleBuffer()), kMetal),
             "gltf");
    EXPECT_EQ(named.mesh.groups[0], "metal");
}

TEST(AssimpReader, NodeTransformsAndInstancesAreApplied) {
    // The triangle placed twice: once moved by (10, 0, 0), once as it is.
    std::string json =
        gltfJson("data:application/octet-stream;base64," + base64(triangleBuffer()), "");
    const std::string nodes = R"("nodes": [{"mesh": 0}],)";
    const std::size_t at = json.find(nodes);
    ASSERT_NE(at, std::string::npos);
    json.replace(at, nodes.size(),
                 R"("nodes": [{"children": [1, 2]}, {"mesh": 0, "translation": [10, 0, 0]},
                              {"mesh": 0}],)");
    const ObjModel m = read(json, "gltf");
    ASSERT_EQ(m.mesh.triangleCount(), 2u);
    float maxX = 0.0f;
    for (std::size_t i = 0; i < m.mesh.positions.size(); i += 3)
        maxX = std::max(maxX, m.mesh.positions[i]);
    EXPECT_FLOAT_EQ(maxX, 11.0f);
}

TEST(AssimpReader, GltfRoughnessZeroIsCapped) {
    const ObjModel m =
        read(gltfJson("data:application/octet-stream;base64," + base64(triangleBuffer()),
                      R"({"name": "mirror", "pbrMetallicRoughness": {"metallicFactor": 1,
                     "roughnessFactor": 0}})"),
             "gltf");
    const ObjMaterial* mirror = materialNamed(m, "mirror");
    ASSERT_NE(mirror, nullptr);
    // α = 0: 2/α² − 2 is infinite; the cap is 10,000. Base colour 1, metallic 1: F0 = 1, Od 0.
    expectModelRgb(mirror->material.shininess, Rgb(10000.0), "n");
    expectModelRgb(mirror->material.specularColor, Rgb(1.0), "Os");
    expectModelRgb(mirror->material.diffuseColor, Rgb(0.0), "Od");
}

TEST(AssimpReader, ColladaPhongFollowsTheTable) {
    const ObjModel m = read(R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
 <asset><unit meter="1"/><up_axis>Y_UP</up_axis></asset>
 <library_effects><effect id="fx"><profile_COMMON><technique sid="t"><phong>
  <emission><color>0 0 0.5 1</color></emission>
  <ambient><color>0.25 0.25 0.5 1</color></ambient>
  <diffuse><color>0.5 0.25 1 1</color></diffuse>
  <specular><color>0.4 0.4 0.4 1</color></specular>
  <shininess><float>20</float></shininess>
 </phong></technique></profile_COMMON></effect></library_effects>
 <library_materials><material id="paint" name="paint"><instance_effect url="#fx"/></material></library_materials>
 <library_geometries><geometry id="g"><mesh>
  <source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array>
   <technique_common><accessor source="#pa" count="3" stride="3">
    <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
   </accessor></technique_common></source>
  <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
  <triangles material="m" count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
 </mesh></geometry></library_geometries>
 <library_visual_scenes><visual_scene id="s"><node id="n">
  <instance_geometry url="#g"><bind_material><technique_common>
   <instance_material symbol="m" target="#paint"/></technique_common></bind_material></instance_geometry>
 </node></visual_scene></library_visual_scenes>
 <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)",
                            "dae");
    ASSERT_EQ(m.mesh.triangleCount(), 1u);
    const ObjMaterial* paint = materialNamed(m, "paint");
    ASSERT_NE(paint, nullptr);
    const Material& x = paint->material;
    // kd = 1, Od = Kd; ka = Ka/Kd per channel = (0.25/0.5, 0.25/0.25, 0.5/1) = (0.5, 1, 0.5).
    expectModelRgb(x.diffuse, Rgb(1.0), "kd");
    expectModelRgb(x.diffuseColor, Rgb(0.5, 0.25, 1.0), "Od");
    expectModelRgb(x.ambient, Rgb(0.5, 1.0, 0.5), "ka");
    expectModelRgb(x.specular, Rgb(1.0), "ks");
    expectModelRgb(x.specularColor, Rgb(0.4), "Os");
    expectModelRgb(x.shininess, Rgb(20.0), "n");
    expectModelRgb(x.emission, Rgb(0.0, 0.0, 0.5), "Ke");
}

// `name`: the material's name as the format wrote it back.
void expectBrick(const ObjModel& m, const char* name) {
    ASSERT_EQ(m.mesh.triangleCount(), 1u);
    const ObjMaterial* brick = materialNamed(m, name);
    ASSERT_NE(brick, nullptr);
    expectModelRgb(brick->material.diffuse, Rgb(1.0), "kd");
    expectModelRgb(brick->material.diffuseColor, Rgb(0.5, 0.25, 0.125), "Od");
    // ka = Ka/Kd per channel: (0.25/0.5, 0.125/0.25, 0.0625/0.125) = 0.5.
    expectModelRgb(brick->material.ambient, Rgb(0.5), "ka");
    expectModelRgb(brick->material.specular, Rgb(1.0), "ks");
}

// (ASCII FBX: assimp 5.2 cannot read back the binary FBX it writes.)
TEST(AssimpReader, FbxPhong) { expectBrick(read(exportedByAssimp("fbxa"), "fbx"), "brick"); }

// (assimp's 3DS exporter numbers the names it writes.)
TEST(AssimpReader, ThreeDsPhong) { expectBrick(read(exportedByAssimp("3ds"), "3ds"), "brick_0"); }

TEST(AssimpReader, ImportErrorsNameTheFile) {
    // Truncated: the header promises 5 facets, 1 follows.
    EXPECT_EQ(
        importErrorOf(binaryStl(5, 1), "stl").rfind("m.stl: error: cannot import the model: ", 0),
        0u)
        << importErrorOf(binaryStl(5, 1), "stl");
    EXPECT_EQ(importErrorOf("\x01\x02\xff garbage", "ply"),
              "m.ply: error: the PLY header has no end_header line (in its first 64 KiB)");
    EXPECT_EQ(importErrorOf("ply\n\x01\x02\xff garbage\nend_header\n", "ply")
                  .rfind("m.ply: error: cannot import the model: ", 0),
              0u);
    EXPECT_EQ(importErrorOf("OFF\n0 0 0\n", "off").rfind("m.off: error: ", 0), 0u);
}

TEST(AssimpReader, HugeDeclaredCountsAreErrorsBeforeTheImport) {
    // "0 0 0\n" is the 6 bytes after the header: 2,000,000,000 vertices cannot be there.
    EXPECT_EQ(importErrorOf("ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\n"
                            "property float y\nproperty float z\nend_header\n0 0 0\n",
                            "ply"),
              "m.ply:3: error: the header declares 2000000000 elements, at least 2000000000 "
              "bytes, but 6 follow it");
    EXPECT_EQ(importErrorOf("OFF\n# c\n1000000000 5 0\n0 0 0\n", "off"),
              "m.off:3: error: the header declares 1000000005 elements, at least 1000000005 "
              "bytes, but 6 follow it");
    // The counts on two lines (fuzz_model's out-of-memory input): 6 bytes follow.
    EXPECT_EQ(importErrorOf("OFF\n1000000000\n7 0\n0 0 0\n", "off"),
              "m.off:2: error: the header declares 1000000007 elements, at least 1000000007 "
              "bytes, but 6 follow it");
    // Binary: 4 vertices of 3 floats are 48 bytes; 12 follow.
    std::string cut =
        "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
        "property float y\nproperty float z\nend_header\n";
    cut += std::string(12, '\0');
    EXPECT_EQ(importErrorOf(cut, "ply"),
              "m.ply:3: error: the header declares 4 elements, at least 48 bytes, but 12 follow "
              "it");
}

TEST(AssimpReader, PlyWithoutEndHeaderIsAnErrorBeforeTheImport) {
    // fuzz_model's crash: assimp's reader ran past such a header.
    EXPECT_EQ(importErrorOf("ply\nformat binary_little_endian 1.0\nelement vertex 4\n"
                            "property float x\ne\x88nd_header\n" +
                                std::string(16, '\0'),
                            "ply"),
              "m.ply: error: the PLY header has no end_header line (in its first 64 KiB)");
}

TEST(AssimpReader, CoordinatesBeyondTheScenesBoundsAreErrors) {
    EXPECT_EQ(importErrorOf("OFF\n3 1 0\n0 0 0\n1e30 0 0\n0 1 0\n3 0 1 2\n", "off"),
              "m.off: error: vertex 2 is not finite or beyond ±1e15");
}

TEST(AssimpReader, MissingFileIsAnError) {
    try {
        readAssimpFile("/nonexistent/model.ply");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "/nonexistent/model.ply: error: cannot open the model file");
    }
}

}  // namespace
}  // namespace illum
