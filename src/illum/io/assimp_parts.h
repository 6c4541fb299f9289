// SPDX-License-Identifier: Apache-2.0
#pragma once

// The pieces of the assimp reader (an internal header of the io layer), shared by its files:
// assimp_materials.cpp (materials and the file's own images), assimp_model.cpp (the import's
// steps and the mesh), assimp_header_checks.cpp (PLY and OFF counts before the import),
// assimp_sandbox.cpp (the import in a child process) and assimp_reader.cpp (model_reader.h's
// functions).

#include <assimp/material.h>
#include <assimp/scene.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "illum/io/obj_reader.h"
#include "illum/util/error.h"

namespace Assimp {
class Importer;
}  // namespace Assimp

namespace illum::assimp_io {

// assimp_materials.cpp

/// The model's images that some material's colour comes from, decoded, by the file's index
/// (null for the others: ObjModel::embeddedTextures). An image that cannot be decoded, or
/// would take more memory than the limit, is a warning: its materials go without it.
std::vector<std::shared_ptr<const Texture>> colourImages(const aiScene& scene,
                                                         const std::string& file,
                                                         std::vector<Warning>& warnings);

/// The material's name, or "material-<index>" where it has none.
std::string nameOfMaterial(const aiMaterial& m, unsigned index);

/// The material `a` of `scene` in the lecture's terms (docs/formats.md, "Materials"), named
/// `name`; `images`: the model's own, decoded (colourImages); texture files are found from
/// `folder`, and one that cannot be read is a warning.
ObjMaterial assimpMaterial(const aiMaterial& a, const aiScene& scene,
                           const std::vector<std::shared_ptr<const Texture>>& images,
                           const std::string& name, const std::string& folder,
                           std::vector<Warning>& warnings);

/// The generated scene's default material with Od = 1, for a model whose only colours are
/// its vertices' (docs/formats.md, "Vertex colours").
ObjMaterial vertexColorMaterial(const std::string& file);

// assimp_model.cpp

/// One import, all of it (in the child): the reader (`readScene`), the post-processing and the
/// model; `name` stands for the file in diagnostics, `folder` is where its textures are, `ext`
/// its format.
ObjModel importAll(const std::function<const aiScene*(Assimp::Importer&)>& readScene,
                   const std::string& name, const std::string& folder, const std::string& ext);

// assimp_header_checks.cpp

/// PLY and OFF headers declare their element counts, which assimp's readers loop over (and
/// allocate for) before they find the file shorter: a count beyond what the rest of the file
/// could hold (one byte an element at the least) is an error at its line, before assimp runs.
/// `head` is the file's start (its header), `size` the whole file's size.
void checkDeclaredCounts(std::string_view head, std::uint64_t size, const std::string& ext,
                         const std::string& name);

// assimp_sandbox.cpp

/// The model `read` makes, made in a child process (assimp_sandbox.cpp says why); `name`
/// stands for the file in diagnostics, `bytes` is its size (the time the child is given).
ObjModel importInChild(const std::function<ObjModel()>& read, const std::string& name,
                       std::uint64_t bytes);

}  // namespace illum::assimp_io
