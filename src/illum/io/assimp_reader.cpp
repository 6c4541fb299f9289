// SPDX-License-Identifier: Apache-2.0
// Models through assimp (model_reader.h): which files are assimp's, and their import, checked
// first (assimp_header_checks.cpp), in a child process (assimp_sandbox.cpp) that makes the
// model (assimp_model.cpp) with its materials (assimp_materials.cpp).

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>

#include <assimp/Importer.hpp>

#include "illum/io/assimp_parts.h"
#include "illum/io/file_cache.h"
#include "illum/io/load_limits.h"
#include "illum/io/model_reader.h"

namespace illum {

namespace {

using assimp_io::checkDeclaredCounts;
using assimp_io::importAll;
using assimp_io::importInChild;

constexpr std::array<const char*, 8> kAssimpExtensions = {"gltf", "glb", "ply", "stl",
                                                          "dae",  "fbx", "3ds", "off"};

std::string modelExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    if (!ext.empty()) ext.erase(0, 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

}  // namespace

const char* assimpExtensions() { return ".gltf, .glb, .ply, .stl, .dae, .fbx, .3ds, .off"; }

bool isAssimpPath(const std::string& path) {
    const std::string ext = modelExtension(path);
    return std::find_if(kAssimpExtensions.begin(), kAssimpExtensions.end(),
                        [&](const char* e) { return ext == e; }) != kAssimpExtensions.end();
}

bool isModelPath(const std::string& path) {
    return modelExtension(path) == "obj" || isAssimpPath(path);
}

ObjModel readAssimpFile(const std::string& path) {
    if (!std::filesystem::is_regular_file(path))
        throw Error(SourceLocation{path, 0, 0}, "cannot open the model file");
    const std::string ext = modelExtension(path);
    if (ext == "ply" || ext == "off") {
        std::ifstream in(path, std::ios::binary);
        std::string head(1 << 16, '\0');
        in.read(head.data(), static_cast<std::streamsize>(head.size()));
        head.resize(static_cast<std::size_t>(in.gcount()));
        checkDeclaredCounts(head, std::filesystem::file_size(path), ext, path);
    }
    // Before reading: the memory its size implies (a rough 4 bytes a byte: assimp's scene and
    // illum's mesh side by side; a .gltf's buffers are files of their own, not counted).
    const std::uint64_t bytes = std::filesystem::file_size(path);
    checkLoadMemory(loadLimits(), path, bytes, bytes * 4);
    const std::string folder = std::filesystem::path(path).parent_path().string();
    return importInChild(
        [&] {
            return importAll([&](Assimp::Importer& i) { return i.ReadFile(path, 0); }, path, folder,
                             ext);
        },
        path, bytes);
}

ObjModel readAssimpMemory(const void* data, std::size_t size, const std::string& extension,
                          const std::string& name, const std::string& folder) {
    if (extension == "ply" || extension == "off")
        checkDeclaredCounts(
            std::string_view(static_cast<const char*>(data), std::min<std::size_t>(size, 1 << 16)),
            size, extension, name);
    return importInChild(
        [&] {
            return importAll(
                [&](Assimp::Importer& i) {
                    return i.ReadFileFromMemory(data, size, 0, extension.c_str());
                },
                name, folder, extension);
        },
        name, size);
}

std::shared_ptr<const ObjModel> loadModelCached(const std::string& path) {
    checkFileAccess(loadLimits(), path);
    if (!isAssimpPath(path)) return loadObjCached(path);
    return cachedLoad<ObjModel>(
        path, [&] { return std::make_shared<const ObjModel>(readAssimpFile(path)); });
}

}  // namespace illum
