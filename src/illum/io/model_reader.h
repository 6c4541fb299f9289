// SPDX-License-Identifier: Apache-2.0
#pragma once

// Every model format illum reads (docs/formats.md): Wavefront OBJ through the project's own
// reader (obj_reader.h), and glTF 2.0 (.gltf, .glb), PLY, STL, Collada (.dae), FBX, 3DS and
// OFF through assimp, whose scenes are mapped here onto the same ObjModel: one TriangleMesh
// (groups named by the materials), its points and line segments, and the materials in the
// lecture's terms.

#include <cstddef>
#include <memory>
#include <string>

#include "illum/io/obj_reader.h"

namespace illum {

/// True for a path whose extension (any case) names a model format: .obj or an assimp one.
bool isModelPath(const std::string& path);
/// True for the formats read through assimp (every model format but OBJ).
bool isAssimpPath(const std::string& path);
/// The extensions read through assimp, without the dot, for messages and docs.
const char* assimpExtensions();

/// Reads a model file through assimp; throws Error naming the file (and the line where
/// assimp gives one) when it cannot be imported or validated, or draws nothing.
ObjModel readAssimpFile(const std::string& path);
/// The same from `size` bytes in memory; `extension` (without the dot) picks the format and
/// `name` stands for the file in diagnostics; external files (textures, glTF buffers) are
/// resolved against `folder`.
ObjModel readAssimpMemory(const void* data, std::size_t size, const std::string& extension,
                          const std::string& name, const std::string& folder = ".");

/// A model file of any format (isModelPath), shared while anyone holds it (loadObjCached).
std::shared_ptr<const ObjModel> loadModelCached(const std::string& path);

}  // namespace illum
