// SPDX-License-Identifier: Apache-2.0
// Images a model holds itself or names beside it, read through assimp (docs/formats.md,
// "Textures"): glTF's data: and .glb images, FBX's embedded ones, files beside the model.

#include <cstdint>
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

// A 2×1 PNG: red, then blue.
const std::vector<std::uint8_t> kImageRgb = {255, 0, 0, 0, 0, 255};

std::string redBluePng() { return png8Bytes(kImageRgb, 2, 1, true); }

// One triangle with UVs, whose material "painted" takes its base colour from image 0;
// `image`: that image's glTF JSON, `bin`: the buffer's bytes (positions, UVs, then any image
// bytes), `uri`: the buffer's ("" for a .glb's own).
std::string texturedGltfJson(const std::string& image, std::size_t binBytes,
                             const std::string& uri) {
    return fmt::format(
        R"({{"asset": {{"version": "2.0"}}, "scene": 0, "scenes": [{{"nodes": [0]}}],
"nodes": [{{"mesh": 0}}],
"meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0, "TEXCOORD_0": 1}}, "material": 0}}]}}],
"materials": [{{"name": "painted", "pbrMetallicRoughness": {{"baseColorTexture": {{"index": 0}},
  "metallicFactor": 0}}}}],
"textures": [{{"source": 0}}],
"images": [{}],
"buffers": [{{"byteLength": {}{}}}],
"bufferViews": [{{"buffer": 0, "byteLength": 36}}, {{"buffer": 0, "byteOffset": 36, "byteLength": 24}},
  {{"buffer": 0, "byteOffset": 60, "byteLength": {}}}],
"accessors": [{{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
  "min": [0, 0, 0], "max": [1, 1, 0]}},
  {{"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}}]}})",
        image, binBytes, uri.empty() ? "" : fmt::format(R"(, "uri": "{}")", uri),
        binBytes > 60 ? binBytes - 60 : 1);
}

std::string texturedBuffer() {
    std::string b = triangleBuffer();
    for (float x : {0.f, 0.f, 1.f, 0.f, 0.f, 1.f}) put(b, x);
    return b;
}

void expectRedBlue(const ObjModel& m, const std::string& name) {
    const ObjMaterial* painted = materialNamed(m, "painted");
    ASSERT_NE(painted, nullptr);
    const std::shared_ptr<const Texture>& t = painted->maps.diffuse.texture;
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->width, 2);
    EXPECT_EQ(t->height, 1);
    EXPECT_FALSE(t->hasAlpha);
    EXPECT_EQ(t->texels, (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 0, 255, 255}));
    EXPECT_EQ(painted->mapPaths[1], name + "#0");
    EXPECT_EQ(t->path, name + "#0");
    ASSERT_EQ(m.embeddedTextures.size(), 1u);
    EXPECT_EQ(m.embeddedTextures[0], t);
}

TEST(AssimpReader, GltfDataImageIsTheBaseColourTexture) {
    const std::string image =
        fmt::format(R"({{"uri": "data:image/png;base64,{}"}})", base64(redBluePng()));
    const std::string bin = texturedBuffer();
    const ObjModel m = read(
        texturedGltfJson(image, bin.size(), "data:application/octet-stream;base64," + base64(bin)),
        "gltf");
    EXPECT_TRUE(m.warnings.empty());
    expectRedBlue(m, "m.gltf");
}

std::string texturedGlb() {
    std::string bin = texturedBuffer() + redBluePng();
    while (bin.size() % 4 != 0) bin += '\0';
    return glbOf(texturedGltfJson(R"({"bufferView": 2, "mimeType": "image/png"})", bin.size(), ""),
                 bin);
}

TEST(AssimpReader, GlbImageIsTheBaseColourTexture) {
    const ObjModel m = read(texturedGlb(), "glb");
    EXPECT_TRUE(m.warnings.empty());
    expectRedBlue(m, "m.glb");
}

TEST(AssimpReader, ImageThatCannotBeDecodedIsAWarning) {
    const std::string image =
        fmt::format(R"({{"uri": "data:image/png;base64,{}"}})", base64("\x89PNG not really"));
    const std::string bin = texturedBuffer();
    const ObjModel m = read(
        texturedGltfJson(image, bin.size(), "data:application/octet-stream;base64," + base64(bin)),
        "gltf");
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_EQ(m.warnings[0].message.rfind("image 0 of the file cannot be read (", 0), 0u)
        << m.warnings[0].message;
    const ObjMaterial* painted = materialNamed(m, "painted");
    ASSERT_NE(painted, nullptr);
    EXPECT_EQ(painted->maps.diffuse.texture, nullptr);
}

TEST(AssimpReader, ImageLargerThanTheMemoryLimitIsAWarningBeforeDecoding) {
    // A 4096×4096 PNG: 8 bytes a texel while decoding = 128 MiB, over a 64 MiB limit.
    const std::string big =
        png8Bytes(std::vector<std::uint8_t>(4096 * 4096 * 3, 0), 4096, 4096, true);
    const std::string image = fmt::format(R"({{"uri": "data:image/png;base64,{}"}})", base64(big));
    const std::string bin = texturedBuffer();
    const ScopedLoadLimits limits({64u << 20, "of --max-memory", nullptr});
    const ObjModel m = read(
        texturedGltfJson(image, bin.size(), "data:application/octet-stream;base64," + base64(bin)),
        "gltf");
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_NE(m.warnings[0].message.find(
                  "reading it needs about 128.0 MiB, more than the 64.0 MiB of --max-memory"),
              std::string::npos)
        << m.warnings[0].message;
    EXPECT_EQ(m.embeddedTextures.at(0), nullptr);
}

struct EmbeddedFiles : ::testing::Test {
    void SetUp() override {
        folder = std::filesystem::path(::testing::TempDir()) /
                 fmt::format("illum-embedded-{}",
                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(folder);
        std::filesystem::create_directories(folder);
    }
    void TearDown() override { std::filesystem::remove_all(folder); }
    std::string write(const std::string& name, const std::string& bytes) const {
        const std::string path = (folder / name).string();
        std::ofstream(path, std::ios::binary) << bytes;
        return path;
    }
    std::filesystem::path folder;
};

TEST(AssimpReader, FbxEmbeddedImageIsTheDiffuseTexture) {
    const ObjModel m = read(exportedByAssimp("fbxa", redBluePng()), "fbx");
    const ObjMaterial* brick = materialNamed(m, "brick");
    ASSERT_NE(brick, nullptr);
    ASSERT_NE(brick->maps.diffuse.texture, nullptr);
    EXPECT_EQ(brick->maps.diffuse.texture->texels,
              (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 0, 255, 255}));
}

TEST_F(EmbeddedFiles, GltfImageFileBesideTheModel) {
    write("red-blue.png", redBluePng());
    const std::string bin = texturedBuffer();
    const std::string path =
        write("m.gltf", texturedGltfJson(R"({"uri": "red-blue.png"})", bin.size(),
                                         "data:application/octet-stream;base64," + base64(bin)));
    const ObjModel m = readAssimpFile(path);
    const ObjMaterial* painted = materialNamed(m, "painted");
    ASSERT_NE(painted, nullptr);
    ASSERT_NE(painted->maps.diffuse.texture, nullptr);
    EXPECT_EQ(painted->maps.diffuse.texture->texels,
              (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 0, 255, 255}));
    EXPECT_EQ(painted->mapPaths[1], (folder / "red-blue.png").string());
}

TEST_F(EmbeddedFiles, ModelHashIndexNamesItsImage) {
    const std::string path = write("m.glb", texturedGlb());
    const std::shared_ptr<const ObjModel> held = loadModelCached(path);
    const std::shared_ptr<const Texture> t = loadTexture(path + "#0");
    EXPECT_EQ(t, held->embeddedTextures[0]);
    try {
        loadTexture(path + "#1");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  path +
                      "#1: error: the model has no image 1 that a material's colour map uses "
                      "(1 images in all)");
    }
}

TEST_F(EmbeddedFiles, TheGeneratedSceneUsesTheImage) {
    // `illum render m.glb`: the generated scene names the image as m.glb#0.
    const std::string path = write("m.glb", texturedGlb());
    const SceneDescription d = loadObjScene(path, "", {});
    bool found = false;
    for (std::size_t i = 0; i < d.materialNames.size(); ++i) {
        if (d.materialNames[i] != "painted") continue;
        found = true;
        const TextureMap& map = d.materialMaps[i].diffuse;
        ASSERT_TRUE(map);
        EXPECT_EQ(map.texture->texels, (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 0, 255, 255}));
    }
    EXPECT_TRUE(found);
}

}  // namespace
}  // namespace illum
