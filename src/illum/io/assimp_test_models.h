// SPDX-License-Identifier: Apache-2.0
#pragma once

// Small models written in memory for the tests of the formats read through assimp
// (assimp_reader_test.cpp, assimp_textures_test.cpp): STL, glTF and .glb bytes, and FBX or 3DS
// written by assimp's own exporters from a scene built here.

#include <assimp/material.h>
#include <assimp/scene.h>

#include <assimp/Exporter.hpp>
#include <cstdint>
#include <cstring>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "illum/io/model_reader.h"
#include "illum/io/obj_scene.h"

namespace illum::assimp_test {

inline constexpr double kModelTol = 1e-6;

inline void expectModelRgb(const Rgb& got, const Rgb& want, const char* what) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], kModelTol) << what << " channel " << c;
}

inline ObjModel read(const std::string& bytes, const std::string& extension) {
    return readAssimpMemory(bytes.data(), bytes.size(), extension, "m." + extension);
}

inline std::string importErrorOf(const std::string& bytes, const std::string& extension) {
    try {
        read(bytes, extension);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

template <typename T>
inline void put(std::string& out, T value) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    out.append(raw, sizeof(T));
}

inline const ObjMaterial* materialNamed(const ObjModel& m, const std::string& name) {
    for (const ObjMaterial& om : m.materials)
        if (om.name == name) return &om;
    return nullptr;
}

inline std::string base64(const std::string& in) {
    static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < in.size(); i += 3) {
        const auto byte = [&](std::size_t k) {
            return k < in.size() ? static_cast<std::uint32_t>(static_cast<unsigned char>(in[k]))
                                 : 0u;
        };
        const std::uint32_t n = (byte(i) << 16) | (byte(i + 1) << 8) | byte(i + 2);
        out += kDigits[(n >> 18) & 63];
        out += kDigits[(n >> 12) & 63];
        out += i + 1 < in.size() ? kDigits[(n >> 6) & 63] : '=';
        out += i + 2 < in.size() ? kDigits[n & 63] : '=';
    }
    return out;
}

// One triangle's three float positions.
inline std::string triangleBuffer() {
    std::string b;
    for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put(b, x);
    return b;
}

// glTF's JSON for one triangle with material `material` ("" for none); `uri` names the
// buffer ("" for a .glb's own).
inline std::string gltfJson(const std::string& uri, const std::string& material) {
    const std::string buffer = uri.empty()
                                   ? R"({"byteLength": 36})"
                                   : fmt::format(R"({{"byteLength": 36, "uri": "{}"}})", uri);
    return fmt::format(
        R"({{"asset": {{"version": "2.0"}}, "scene": 0, "scenes": [{{"nodes": [0]}}],
"nodes": [{{"mesh": 0}}],
"meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0}}{}}}]}}],
"materials": [{}],
"buffers": [{}],
"bufferViews": [{{"buffer": 0, "byteLength": 36}}],
"accessors": [{{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
  "min": [0, 0, 0], "max": [1, 1, 0]}}]}})",
        material.empty() ? "" : R"(, "material": 0)", material, buffer);
}

// A binary glTF: the 12-byte header, the JSON chunk (padded with spaces to 4 bytes) and the
// BIN chunk (`bin`, its length a multiple of 4).
inline std::string glbOf(std::string json, const std::string& bin) {
    while (json.size() % 4 != 0) json += ' ';
    std::string glb;
    put(glb, std::uint32_t{0x46546C67});  // "glTF"
    put(glb, std::uint32_t{2});
    put(glb, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
    put(glb, static_cast<std::uint32_t>(json.size()));
    put(glb, std::uint32_t{0x4E4F534A});  // "JSON"
    glb += json;
    put(glb, static_cast<std::uint32_t>(bin.size()));
    put(glb, std::uint32_t{0x004E4942});  // "BIN"
    glb += bin;
    return glb;
}

// A one-triangle scene with one material (diffuse (0.5, 0.25, 0.125), ambient (0.25, 0.125,
// 0.0625), specular 0.5, shininess 8), exported by assimp as `format`; with `image` (a PNG's
// bytes), the material's diffuse texture is that image, embedded.
inline std::string exportedByAssimp(const char* format, const std::string& image = {}) {
    aiScene scene;
    scene.mRootNode = new aiNode();
    scene.mRootNode->mNumMeshes = 1;
    scene.mRootNode->mMeshes = new unsigned[1]{0};
    scene.mNumMeshes = 1;
    scene.mMeshes = new aiMesh*[1];
    auto* mesh = new aiMesh();
    scene.mMeshes[0] = mesh;
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    mesh->mNumVertices = 3;
    mesh->mVertices = new aiVector3D[3]{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh->mNormals = new aiVector3D[3]{{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    mesh->mNumFaces = 1;
    mesh->mFaces = new aiFace[1];
    mesh->mFaces[0].mNumIndices = 3;
    mesh->mFaces[0].mIndices = new unsigned[3]{0, 1, 2};
    mesh->mMaterialIndex = 0;
    scene.mNumMaterials = 1;
    scene.mMaterials = new aiMaterial*[1];
    auto* material = new aiMaterial();
    scene.mMaterials[0] = material;
    const aiString name("brick");
    material->AddProperty(&name, AI_MATKEY_NAME);
    const aiColor3D kd(0.5f, 0.25f, 0.125f), ks(0.5f, 0.5f, 0.5f), ka(0.25f, 0.125f, 0.0625f);
    material->AddProperty(&kd, 1, AI_MATKEY_COLOR_DIFFUSE);
    material->AddProperty(&ka, 1, AI_MATKEY_COLOR_AMBIENT);
    material->AddProperty(&ks, 1, AI_MATKEY_COLOR_SPECULAR);
    const float n = 8.0f;
    material->AddProperty(&n, 1, AI_MATKEY_SHININESS);
    if (!image.empty()) {
        mesh->mTextureCoords[0] = new aiVector3D[3]{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
        mesh->mNumUVComponents[0] = 2;
        scene.mNumTextures = 1;
        scene.mTextures = new aiTexture*[1];
        auto* texture = new aiTexture();
        scene.mTextures[0] = texture;
        texture->mWidth = static_cast<unsigned>(image.size());
        texture->mHeight = 0;
        std::strcpy(texture->achFormatHint, "png");
        texture->mFilename = aiString("red-blue.png");
        texture->pcData = new aiTexel[(image.size() + sizeof(aiTexel) - 1) / sizeof(aiTexel)];
        std::memcpy(texture->pcData, image.data(), image.size());
        const aiString path("*0");
        material->AddProperty(&path, AI_MATKEY_TEXTURE_DIFFUSE(0));
    }
    Assimp::Exporter exporter;
    const aiExportDataBlob* blob = exporter.ExportToBlob(&scene, format);
    EXPECT_NE(blob, nullptr) << exporter.GetErrorString();
    if (!blob) return {};
    return std::string(static_cast<const char*>(blob->data), blob->size);
}

}  // namespace illum::assimp_test
