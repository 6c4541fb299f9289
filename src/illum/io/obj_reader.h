// SPDX-License-Identifier: Apache-2.0
#pragma once

// Wavefront OBJ meshes and their MTL materials (docs/obj-mtl.md). The OBJ reader is the
// project's own: a parallel parser over the file read into memory, because the
// 1,000,000-triangle benchmark mesh must load in well under a second (tinyobjloader alone
// takes longer); MTL files are read by tinyobjloader and mapped onto the lecture's
// model here. Malformed files throw Error with file:line:col; what is only approximated or
// ignored becomes a Warning with its line.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "illum/scene/mesh.h"
#include "illum/scene/texture.h"
#include "illum/shading/terms.h"
#include "illum/util/error.h"

namespace illum {

/// A material from an MTL file, already in the lecture's terms.
struct ObjMaterial {
    std::string name;
    Material material;
    MaterialMaps maps;
    /// The texture files the maps came from (absolute or relative to the working directory),
    /// for writing the material back out as a scene file.
    std::string mapPaths[5];  // ambient, diffuse, specular, opacity, emission
    SourceLocation where;     ///< its newmtl line
};

struct ObjModel {
    TriangleMesh mesh;                   ///< groups name the materials below, by usemtl
    std::vector<ObjMaterial> materials;  ///< every material of the MTL libraries, in order
    std::vector<Warning> warnings;
    /// The images a model file holds itself (glTF, .glb, FBX), by the file's own index; null
    /// for those no material's colour map uses (they are not decoded). A material's map
    /// names one as "<model file>#<index>" (loadTexture).
    std::vector<std::shared_ptr<const Texture>> embeddedTextures;
};

/// Reads an OBJ file and the MTL libraries it names (resolved against its folder). The file
/// may be UTF-8 (with or without a byte-order mark) or UTF-16 with its mark. Under the
/// thread's LoadLimits (load_limits.h): the memory its size implies is checked before it is
/// read, and a raised cancel flag stops the read with LoadInterrupted.
ObjModel readObjFile(const std::string& path);
/// The memory reading an OBJ file of `fileBytes` needs at most, about.
std::uint64_t objMemoryEstimate(std::uint64_t fileBytes);
/// The same, shared: while anyone holds the result, loading the same unchanged file again
/// returns it (a command that read the file to frame the camera does not read it twice).
std::shared_ptr<const ObjModel> loadObjCached(const std::string& path);
/// The same from text; `name` stands for the file in diagnostics and `folder` resolves
/// mtllib and texture paths.
ObjModel readObjString(const std::string& text, const std::string& name,
                       const std::string& folder = ".");

/// An MTL library from text, appended to `materials`; warnings for what illum does not
/// support or only approximates, with their lines.
void readMtlString(const std::string& text, const std::string& name, const std::string& folder,
                   std::vector<ObjMaterial>& materials, std::vector<Warning>& warnings);

/// Loads an image file (PNG, JPEG, TGA, BMP, ... through stb_image) as a texture; throws
/// Error when it cannot. "<model>#<index>", where no file has that name and <model> is a
/// model file (glTF, .glb, FBX), is the model's own image <index> (ObjModel::
/// embeddedTextures).
std::shared_ptr<const Texture> loadTexture(const std::string& path);
/// An image file's bytes (PNG, JPEG, ...) decoded as a texture named `name`. The memory its
/// pixels take is checked against the thread's LoadLimits (load_limits.h) before decoding;
/// throws Error when it is too large or cannot be decoded.
std::shared_ptr<const Texture> decodeTexture(const void* bytes, std::size_t size,
                                             const std::string& name);

}  // namespace illum
