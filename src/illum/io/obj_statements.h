// SPDX-License-Identifier: Apache-2.0
#pragma once

// The OBJ reader's first stage (an internal header of the io layer): the text in chunks of
// whole lines, each read in parallel into its statements — v, vt, vn, f, p, l, usemtl,
// mtllib, and the keywords illum ignores. Indices stay as written (relative ones are noted for
// resolveIndices, obj_assembly.h).

#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "illum/io/load_limits.h"
#include "illum/io/obj_tokenizer.h"
#include "illum/util/huge_pages.h"

namespace illum::obj {

/// Corner indices, 0-based; absent vt or vn are kMissing. 32 bits: the corner arrays are the
/// parser's biggest (3 per corner).
using Index = std::int32_t;
constexpr Index kMissing = std::numeric_limits<Index>::min();
constexpr std::int64_t kMaxIndex = std::numeric_limits<Index>::max();

/// The statements of one chunk of whole lines, in the order written.
struct alignas(64) Chunk {  // a cache line of its own: chunks are parsed in parallel
    Chunk() = default;
    /// The big arrays (v, vt, vn, corners, faceSize, faceAt) drawn from `arena`.
    explicit Chunk(const std::shared_ptr<WriteOnceArena>& arena)
        : v(ArenaAllocator<float>(arena)),
          vt(ArenaAllocator<float>(arena)),
          vn(ArenaAllocator<float>(arena)),
          corners(ArenaAllocator<Index>(arena)),
          faceSize(ArenaAllocator<std::uint32_t>(arena)),
          faceAt(ArenaAllocator<std::uint32_t>(arena)) {}

    const char* begin = nullptr;
    const char* end = nullptr;
    ArenaVector<float> v, vt, vn;
    ArenaVector<Index> corners;  ///< v, vt, vn per corner
    /// Negative (relative) indices: (position in `corners`, position among the chunk's own
    /// elements), made absolute once the counts of the chunks before are known.
    std::vector<std::pair<std::size_t, std::int64_t>> relative;
    ArenaVector<std::uint32_t> faceSize;
    ArenaVector<std::uint32_t> faceAt;  ///< offset of the face's line from `begin`
    /// p statements' vertices (0-based, as written; relative ones noted in `relativeElements`)
    /// and the offset of each from `begin`, for errors.
    std::vector<Index> pointV;
    std::vector<std::uint32_t> pointAt;
    /// l statements' vertices (a vt after a vertex is read and not used), their offsets, and
    /// the vertex count of each statement (a polyline of count − 1 segments).
    std::vector<Index> lineV;
    std::vector<std::uint32_t> lineVAt;
    std::vector<std::uint32_t> lineSize;
    /// Negative indices of p and l: (true for l, position in pointV or lineV, position among
    /// the chunk's own vertices).
    struct RelativeElement {
        bool line = false;
        std::size_t at = 0;
        std::int64_t local = 0;
    };
    std::vector<RelativeElement> relativeElements;
    std::size_t lines = 0;
    std::vector<std::pair<std::size_t, std::string>> usemtl;  ///< (local face, name)
    /// Per usemtl: the chunk's p vertices and l statements before it.
    std::vector<std::pair<std::size_t, std::size_t>> usemtlElements;
    std::vector<const char*> usemtlAt;  ///< each one's line
    std::vector<std::pair<const char*, std::string>> mtllib;
    /// keyword → (its first line, count)
    std::map<std::string, std::pair<const char*, std::size_t>> ignored;
    std::optional<ParseError> error;
};

/// Reads the `size` bytes at `data` in chunks of about 1 MiB, in parallel; throws the first
/// malformed statement's Error, at its position in `name`. The text must outlive the chunks
/// (they point into it). Each chunk first checks `limits`' cancel flag (LoadInterrupted).
std::vector<Chunk> readStatements(const char* data, std::size_t size, const std::string& name,
                                  const LoadLimits& limits);

/// Positions in `name` from pointers into the chunks' text.
Positions positionsOf(const std::string& name, const std::vector<Chunk>& chunks);

}  // namespace illum::obj
