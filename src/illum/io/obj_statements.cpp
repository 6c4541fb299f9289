// SPDX-License-Identifier: Apache-2.0
#include "illum/io/obj_statements.h"

#include <algorithm>
#include <cstring>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "illum/util/huge_pages.h"

namespace illum::obj {

namespace {

// parseIndex's other cases, out of the loop's way: no number (`read` false), 0, out of range,
// or negative (a relative index).
[[gnu::noinline, gnu::cold]] bool parseOtherIndex(const char* start, bool read, std::int64_t raw,
                                                  std::size_t localCount, std::size_t slot,
                                                  Index& out, Chunk& chunk) {
    if (!read) {
        static constexpr const char* kExpected[3] = {"expected a vertex index",
                                                     "expected a texture coordinate index",
                                                     "expected a normal index"};
        return fail(chunk.error, start, kExpected[slot]);
    }
    if (raw == 0) return fail(chunk.error, start, "OBJ indices start at 1; 0 is invalid");
    if (raw > kMaxIndex || raw < -kMaxIndex)
        return fail(chunk.error, start,
                    "index out of range (illum reads up to 2,147,483,647 of each)");
    // Resolved after all chunks are parsed; the corner that receives it is the next one stored.
    chunk.relative.emplace_back(chunk.corners.size() + slot,
                                static_cast<std::int64_t>(localCount) + raw);
    out = 0;
    return true;
}

// One index of a face corner: 1-based, or negative counting back from the newest.
// `slot` is 0, 1 or 2 for v, vt or vn; `localCount` the chunk's own elements of that kind.
inline bool parseIndex(const char*& p, const char* end, std::size_t localCount, std::size_t slot,
                       Index& out, Chunk& chunk) {
    const char* start = p;
    std::int64_t raw = 0;
    const bool read = readInteger(p, end, raw);
    if (read && raw > 0 && raw <= kMaxIndex) [[likely]] {
        out = static_cast<Index>(raw - 1);
        return true;
    }
    return parseOtherIndex(start, read, raw, localCount, slot, out, chunk);
}

// f v1 v2 v3 ...: each corner v, v/vt, v//vn or v/vt/vn.
bool parseFace(const char*& p, const char* end, const char* lineStart, Chunk& chunk) {
    std::uint32_t corners = 0;
    for (;;) {
        skipSpaces(p, end);
        if (atLineEnd(p, end)) break;
        Index v = kMissing, vt = kMissing, vn = kMissing;
        if (!parseIndex(p, end, chunk.v.size() / 3, 0, v, chunk)) return false;
        if (p < end && *p == '/') {
            ++p;
            if (p < end && *p != '/') {
                if (!parseIndex(p, end, chunk.vt.size() / 2, 1, vt, chunk)) return false;
            }
            if (p < end && *p == '/') {
                ++p;
                if (!parseIndex(p, end, chunk.vn.size() / 3, 2, vn, chunk)) return false;
            }
        }
        if (!atTokenEnd(p, end))
            return fail(chunk.error, p,
                        "malformed face corner (expected v, v/vt, v//vn or v/vt/vn)");
        chunk.corners.push_back(v);
        chunk.corners.push_back(vt);
        chunk.corners.push_back(vn);
        ++corners;
    }
    if (corners < 3)
        return fail(chunk.error, lineStart,
                    fmt::format("a face needs at least 3 corners (got {})", corners));
    chunk.faceSize.push_back(corners);
    chunk.faceAt.push_back(static_cast<std::uint32_t>(lineStart - chunk.begin));
    return true;
}

// p v1 v2 ... (points) and l v1 v2 ... (a polyline; each vertex v or v/vt, vt not used).
bool parseElements(const char*& p, const char* end, const char* lineStart, bool line,
                   Chunk& chunk) {
    std::uint32_t count = 0;
    std::vector<Index>& out = line ? chunk.lineV : chunk.pointV;
    std::vector<std::uint32_t>& at = line ? chunk.lineVAt : chunk.pointAt;
    for (;;) {
        skipSpaces(p, end);
        if (atLineEnd(p, end)) break;
        const char* start = p;
        std::int64_t raw = 0;
        if (!readInteger(p, end, raw)) return fail(chunk.error, start, "expected a vertex index");
        if (raw == 0) return fail(chunk.error, start, "OBJ indices start at 1; 0 is invalid");
        if (raw > kMaxIndex || raw < -kMaxIndex)
            return fail(chunk.error, start,
                        "index out of range (illum reads up to 2,147,483,647 of each)");
        if (line && p < end && *p == '/') {
            ++p;
            std::int64_t vt = 0;
            if (!readInteger(p, end, vt))
                return fail(chunk.error, p, "expected a texture coordinate index");
        }
        if (!atTokenEnd(p, end))
            return fail(chunk.error, p,
                        line ? "malformed line vertex (expected v or v/vt)"
                             : "malformed point (expected a vertex index)");
        if (raw > 0) {
            out.push_back(static_cast<Index>(raw - 1));
        } else {
            chunk.relativeElements.push_back(
                {line, out.size(), static_cast<std::int64_t>(chunk.v.size() / 3) + raw});
            out.push_back(0);
        }
        at.push_back(static_cast<std::uint32_t>(start - chunk.begin));
        ++count;
    }
    if (line && count < 2)
        return fail(chunk.error, lineStart,
                    fmt::format("a line needs at least 2 vertices (got {})", count));
    if (!line && count < 1) return fail(chunk.error, lineStart, "a point needs a vertex index");
    if (line) chunk.lineSize.push_back(count);
    return true;
}

// vt u [v [w]]: v defaults to 0, w is ignored.
void parseTexcoord(const char*& p, const char* end, Chunk& chunk) {
    float u = 0.0f, v = 0.0f;
    if (!readFloat(p, end, u, chunk.error)) return;
    skipSpaces(p, end);
    if (!atLineEnd(p, end) && !readFloat(p, end, v, chunk.error)) return;
    chunk.vt.push_back(u);
    chunk.vt.push_back(v);
    std::vector<float> w;
    readFloats(p, end, 0, 1, w, chunk.error);
}

// Room for the chunk's statements before they are read, from a count of its lines by their
// first two characters (a pass at memchr's speed), so that the arrays never grow by copying:
// growing them was a fifth of the read. A face is taken as a triangle (polygons grow).
void reserveFor(Chunk& chunk) {
    std::size_t v = 0, vt = 0, vn = 0, f = 0;
    const char* p = chunk.begin;
    const char* end = chunk.end;
    while (p + 1 < end) {
        if (p[0] == 'v') {
            v += p[1] == ' ';
            vt += p[1] == 't';
            vn += p[1] == 'n';
        } else if (p[0] == 'f') {
            f += p[1] == ' ';
        }
        const void* next = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
        if (!next) break;
        p = static_cast<const char*>(next) + 1;
    }
    reserveForWriting(chunk.v, 3 * v);
    reserveForWriting(chunk.vt, 2 * vt);
    reserveForWriting(chunk.vn, 3 * vn);
    reserveForWriting(chunk.corners, 9 * f);
    reserveForWriting(chunk.faceSize, f);
    reserveForWriting(chunk.faceAt, f);
}

void parseChunk(Chunk& chunk) {
    reserveFor(chunk);
    const char* p = chunk.begin;
    const char* end = chunk.end;
    while (p < end && !chunk.error) {
        const char* lineStart = p;
        skipSpaces(p, end);
        if (!atLineEnd(p, end)) {
            const std::string_view key = word(p, end);
            if (key == "v") {
                readFloats(p, end, 3, 4, chunk.v, chunk.error);  // w or r g b ignored
            } else if (key == "vn") {
                readFloats(p, end, 3, 0, chunk.vn, chunk.error);
            } else if (key == "vt") {
                parseTexcoord(p, end, chunk);
            } else if (key == "f") {
                parseFace(p, end, lineStart, chunk);
            } else if (key == "p" || key == "l") {
                parseElements(p, end, lineStart, key == "l", chunk);
            } else if (key == "usemtl") {
                chunk.usemtlAt.push_back(lineStart);
                chunk.usemtlElements.emplace_back(chunk.pointV.size(), chunk.lineSize.size());
                chunk.usemtl.emplace_back(chunk.faceSize.size(), restOfLine(p, end));
            } else if (key == "mtllib") {
                chunk.mtllib.emplace_back(lineStart, restOfLine(p, end));
            } else if (key == "o" || key == "g" || key == "s") {
                // Object and group names and smoothing groups: not needed (normals come from
                // the file or the crease angle).
            } else {
                auto [it, added] = chunk.ignored.try_emplace(std::string(key), lineStart, 0);
                ++it->second.second;
            }
        }
        while (p < end && *p != '\n') ++p;
        if (p < end) ++p;
        ++chunk.lines;
    }
}

}  // namespace

std::vector<Chunk> readStatements(const char* data, std::size_t size, const std::string& name,
                                  const LoadLimits& limits) {
    // Chunks of whole lines, about 1 MiB each.
    constexpr std::size_t kChunk = std::size_t{1} << 20;
    std::vector<Chunk> chunks;
    // The chunks' big arrays, freed with the last of them.
    const auto arena = std::make_shared<WriteOnceArena>();
    for (std::size_t at = 0; at < size;) {
        std::size_t stop = std::min(size, at + kChunk);
        while (stop < size && data[stop - 1] != '\n') ++stop;
        Chunk c(arena);
        c.begin = data + at;
        c.end = data + stop;
        chunks.push_back(std::move(c));
        at = stop;
    }
    tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t i) {
        checkCancelled(limits, name);  // a chunk of about 1 MiB takes milliseconds
        parseChunk(chunks[i]);
    });
    for (const Chunk& c : chunks) {
        if (c.error) throw Error(positionsOf(name, chunks).at(c.error->at), c.error->message);
    }
    return chunks;
}

Positions positionsOf(const std::string& name, const std::vector<Chunk>& chunks) {
    std::vector<Positions::Piece> pieces;
    pieces.reserve(chunks.size());
    for (const Chunk& c : chunks) pieces.push_back({c.begin, c.lines});
    return {name, pieces};
}

}  // namespace illum::obj
