// SPDX-License-Identifier: Apache-2.0
// The OBJ reader's entry points (obj_reader.h) and its stages in order. The pieces:
// obj_tokenizer.h (cursor, numbers, positions), obj_statements.h (the text in parallel
// chunks), obj_assembly.h (indices, groups, triangles, normals, libraries), mapped_file.h
// (the file mapped), mtl_reader.cpp (MTL), texture_cache.cpp (textures), file_cache.h
// (loads shared while held).

#include "illum/io/obj_reader.h"

#include <filesystem>

#include "illum/io/file_cache.h"
#include "illum/io/mapped_file.h"
#include "illum/io/obj_assembly.h"
#include "illum/io/obj_statements.h"

namespace illum {

namespace {

// `release`: the text is a file mapping whose parsed pages may be dropped.
ObjModel parseObj(const char* data, std::size_t size, const std::string& name,
                  const std::string& folder, bool release) {
    using namespace obj;
    std::vector<Chunk> chunks = readStatements(data, size, name, release);
    const Positions where = positionsOf(name, chunks);
    const Counts counts = countElements(chunks);
    ObjModel model;
    const CornerUse use = resolveIndices(chunks, counts, where, model.warnings);
    const std::vector<std::uint32_t> faceGroups = buildGroups(chunks, counts, where, model.mesh);
    triangulate(chunks, counts, use, faceGroups, model.mesh);
    finishMesh(model.mesh, name, model.warnings);
    reportIgnored(chunks, where, model.warnings);
    readMaterialLibraries(chunks, where, folder, model);
    return model;
}

}  // namespace

ObjModel readObjString(const std::string& text, const std::string& name,
                       const std::string& folder) {
    return parseObj(text.data(), text.size(), name, folder, false);
}

std::shared_ptr<const ObjModel> loadObjCached(const std::string& path) {
    return cachedLoad<ObjModel>(
        path, [&] { return std::make_shared<const ObjModel>(readObjFile(path)); });
}

ObjModel readObjFile(const std::string& path) {
    const MappedFile file(path);
    return parseObj(file.data() ? file.data() : "", file.size(), path,
                    std::filesystem::path(path).parent_path().string(), true);
}

}  // namespace illum
