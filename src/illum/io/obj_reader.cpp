// SPDX-License-Identifier: Apache-2.0
// The OBJ reader's entry points (obj_reader.h) and its stages in order. The pieces:
// obj_tokenizer.h (cursor, numbers, positions), obj_statements.h (the text in parallel
// chunks), obj_assembly.h (indices, groups, triangles, normals, libraries), file_bytes.h
// (the file read into memory), mtl_reader.cpp (MTL), texture_cache.cpp (textures), file_cache.h
// (loads shared while held).

#include "illum/io/obj_reader.h"

#include <filesystem>

#include "illum/io/file_bytes.h"
#include "illum/io/file_cache.h"
#include "illum/io/load_limits.h"
#include "illum/io/obj_assembly.h"
#include "illum/io/obj_statements.h"
#include "illum/io/text_encoding.h"

namespace illum {

namespace {

ObjModel parseObj(const char* data, std::size_t size, const std::string& name,
                  const std::string& folder) {
    using namespace obj;
    const LoadLimits& limits = loadLimits();
    std::vector<Chunk> chunks = readStatements(data, size, name, limits);
    const Positions where = positionsOf(name, chunks);
    const Counts counts = countElements(chunks);
    ObjModel model;
    const CornerUse use = resolveIndices(chunks, counts, where, model.warnings);
    checkCancelled(limits, name);
    const std::vector<std::uint32_t> faceGroups = buildGroups(chunks, counts, where, model.mesh);
    triangulate(chunks, counts, use, faceGroups, model.mesh);
    checkCancelled(limits, name);
    finishMesh(model.mesh, name, model.warnings);
    checkCancelled(limits, name);
    reportIgnored(chunks, where, model.warnings);
    readMaterialLibraries(chunks, where, folder, model);
    return model;
}

}  // namespace

ObjModel readObjString(const std::string& text, const std::string& name,
                       const std::string& folder) {
    return parseObj(text.data(), text.size(), name, folder);
}

std::shared_ptr<const ObjModel> loadObjCached(const std::string& path) {
    return cachedLoad<ObjModel>(
        path, [&] { return std::make_shared<const ObjModel>(readObjFile(path)); });
}

std::uint64_t objMemoryEstimate(std::uint64_t fileBytes) {
    // The text, its parsed statements, the assembled mesh and its normals peak below 2.5 bytes
    // per byte of text: 2.1 for S2's OBJ (bench/README.md's scene S2), whose read peaks at
    // 162 MB resident for its 77 MB, the process's 7 MB included.
    return fileBytes * 5 / 2;
}

ObjModel readObjFile(const std::string& path) {
    const FileBytes file(path);
    // Before a byte is read: the memory the file's size implies, against the limit.
    checkLoadMemory(loadLimits(), path, file.size(), objMemoryEstimate(file.size()));
    WriteOnceArena arena;  // the text, parsed in place and freed with the model's statements
    const char* data = file.read(arena);
    const std::string folder = std::filesystem::path(path).parent_path().string();
    const TextEncoding encoding = detectEncoding(data, file.size(), path);
    const std::size_t mark = byteOrderMarkSize(encoding);
    if (encoding == TextEncoding::utf16Le || encoding == TextEncoding::utf16Be) {
        const std::string text =
            utf16ToUtf8(data + mark, file.size() - mark, encoding == TextEncoding::utf16Be, path);
        return parseObj(text.data(), text.size(), path, folder);
    }
    return parseObj(data + mark, file.size() - mark, path, folder);
}

}  // namespace illum
