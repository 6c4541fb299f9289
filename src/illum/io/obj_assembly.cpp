// SPDX-License-Identifier: Apache-2.0
#include "illum/io/obj_assembly.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <unordered_map>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "illum/io/load_limits.h"
#include "illum/io/text_encoding.h"
#include "illum/util/file_text.h"
#include "illum/util/huge_pages.h"

namespace illum::obj {

namespace {

bool allSet(const std::vector<std::uint8_t>& flags) {
    return std::all_of(flags.begin(), flags.end(), [](std::uint8_t x) { return x != 0; });
}

bool anySet(const std::vector<std::uint8_t>& flags) {
    return std::any_of(flags.begin(), flags.end(), [](std::uint8_t x) { return x != 0; });
}

// The attributes of one kind (`member`: v, vt or vn) of every chunk as one flat array, with
// room for `spare` floats more (the positions' one, which lets Embree read them in place:
// scene.cpp, sharesPositions).
std::vector<float> gather(const std::vector<Chunk>& chunks, ArenaVector<float> Chunk::*member,
                          const std::vector<std::size_t>& before, std::size_t width,
                          std::size_t spare = 0) {
    std::vector<float> out;
    reserveForWriting(out, before.back() * width + spare);
    out.resize(before.back() * width);
    tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t i) {
        const ArenaVector<float>& src = chunks[i].*member;
        std::copy(src.begin(), src.end(),
                  out.begin() + static_cast<std::ptrdiff_t>(before[i] * width));
    });
    return out;
}

// v, vt and vn agree everywhere (the common export): the OBJ's vertices as they are.
void triangulateDirect(const std::vector<Chunk>& chunks, const Counts& counts, const CornerUse& use,
                       const std::vector<std::uint32_t>& faceGroups, TriangleMesh& mesh) {
    const std::size_t n = chunks.size();
    // Triangles per chunk (fans of the polygons), for the output offsets.
    std::vector<std::size_t> triBefore(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t t = 0;
        for (std::uint32_t s : chunks[i].faceSize) t += s - 2;
        triBefore[i + 1] = triBefore[i] + t;
    }
    reserveForWriting(mesh.indices, 3 * triBefore[n]);
    mesh.indices.resize(3 * triBefore[n]);
    const bool grouped = !faceGroups.empty();
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
        const Chunk& c = chunks[i];
        std::size_t corner = 0, out = 3 * triBefore[i];
        for (std::size_t f = 0; f < c.faceSize.size(); ++f) {
            const std::size_t first = corner;
            for (std::uint32_t k = 2; k < c.faceSize[f]; ++k) {
                if (grouped) mesh.faceGroup[out / 3] = faceGroups[counts.faces[i] + f];
                for (const std::size_t at : {first, first + k - 1, first + k})
                    mesh.indices[out++] = static_cast<std::uint32_t>(c.corners[3 * at]);
            }
            corner += c.faceSize[f];
        }
    });
    const std::size_t vertices = counts.v.back();
    mesh.positions = gather(chunks, &Chunk::v, counts.v, 3, 1);
    if (use.normals) {
        mesh.normals = gather(chunks, &Chunk::vn, counts.vn, 3);
        mesh.normals.resize(3 * vertices);
    }
    if (use.texcoords) {
        mesh.uvs = gather(chunks, &Chunk::vt, counts.vt, 2);
        mesh.uvs.resize(2 * vertices);
    }
}

// One vertex per distinct (v, vt, vn), in the order first used.
void triangulateDistinct(const std::vector<Chunk>& chunks, const Counts& counts,
                         const CornerUse& use, const std::vector<std::uint32_t>& faceGroups,
                         TriangleMesh& mesh) {
    const std::vector<float> positions = gather(chunks, &Chunk::v, counts.v, 3);
    const std::vector<float> texcoords =
        use.texcoords ? gather(chunks, &Chunk::vt, counts.vt, 2) : std::vector<float>();
    const std::vector<float> normals =
        use.normals ? gather(chunks, &Chunk::vn, counts.vn, 3) : std::vector<float>();
    std::size_t triangles = 0;
    for (const Chunk& c : chunks)
        for (std::uint32_t s : c.faceSize) triangles += s - 2;
    reserveForWriting(mesh.indices, 3 * triangles);
    mesh.indices.resize(3 * triangles);
    const bool grouped = !faceGroups.empty();
    struct KeyHash {
        std::size_t operator()(const std::array<Index, 3>& k) const {
            const auto h = [](Index x) {
                return static_cast<std::size_t>(static_cast<std::uint32_t>(x));
            };
            return h(k[0]) * 73856093u ^ h(k[1]) * 19349663u ^ h(k[2]) * 83492791u;
        }
    };
    std::unordered_map<std::array<Index, 3>, std::uint32_t, KeyHash> vertexOf;
    vertexOf.reserve(counts.v.back());
    std::size_t out = 0;
    for (std::size_t i = 0; i < chunks.size(); ++i) {
        const Chunk& c = chunks[i];
        std::size_t corner = 0;
        for (std::size_t f = 0; f < c.faceSize.size(); ++f) {
            std::uint32_t ids[3] = {0, 0, 0};
            for (std::uint32_t k = 0; k < c.faceSize[f]; ++k) {
                const Index* idx = &c.corners[3 * (corner + k)];
                const std::array<Index, 3> key = {idx[0], use.texcoords ? idx[1] : kMissing,
                                                  use.normals ? idx[2] : kMissing};
                const auto [it, added] = vertexOf.try_emplace(
                    key, static_cast<std::uint32_t>(mesh.positions.size() / 3));
                if (added) {
                    const auto v = static_cast<std::size_t>(idx[0]);
                    mesh.positions.insert(mesh.positions.end(), &positions[3 * v],
                                          &positions[3 * v] + 3);
                    if (use.texcoords) {
                        const bool has = key[1] != kMissing;
                        const auto t = has ? static_cast<std::size_t>(key[1]) : 0;
                        mesh.uvs.push_back(has ? texcoords[2 * t] : 0.0f);
                        mesh.uvs.push_back(has ? texcoords[2 * t + 1] : 0.0f);
                    }
                    if (use.normals) {
                        const auto nn = static_cast<std::size_t>(key[2]);
                        mesh.normals.insert(mesh.normals.end(), &normals[3 * nn],
                                            &normals[3 * nn] + 3);
                    }
                }
                // Fan: (0, k − 1, k) for k ≥ 2.
                if (k == 0) ids[0] = it->second;
                if (k == 1) ids[1] = it->second;
                if (k >= 2) {
                    ids[2] = it->second;
                    if (grouped) mesh.faceGroup[out / 3] = faceGroups[counts.faces[i] + f];
                    mesh.indices[out++] = ids[0];
                    mesh.indices[out++] = ids[1];
                    mesh.indices[out++] = ids[2];
                    ids[1] = ids[2];
                }
            }
            corner += c.faceSize[f];
        }
    }
}

// The p and l statements' vertices as the mesh's points and segments (a polyline of k
// vertices: k − 1 segments): the OBJ's own vertices where `use.direct` kept them, else a
// vertex of their own per OBJ vertex used (normal (0, 0, 1), unused: points and tubes take
// theirs from their shape; uv (0, 0)).
void appendPointsAndLines(const std::vector<Chunk>& chunks, const Counts& counts,
                          const CornerUse& use, TriangleMesh& mesh) {
    const bool any = std::any_of(chunks.begin(), chunks.end(), [](const Chunk& c) {
        return !c.pointV.empty() || !c.lineV.empty();
    });
    if (!any) return;
    std::vector<float> positions;
    std::vector<std::uint32_t> vertexOf;
    if (!use.direct) {
        positions = gather(chunks, &Chunk::v, counts.v, 3);
        vertexOf.assign(counts.v.back(), std::numeric_limits<std::uint32_t>::max());
    }
    const auto vertex = [&](Index v) {
        const auto at = static_cast<std::size_t>(v);
        if (use.direct) return static_cast<std::uint32_t>(at);
        std::uint32_t& out = vertexOf[at];
        if (out == std::numeric_limits<std::uint32_t>::max()) {
            out = static_cast<std::uint32_t>(mesh.positions.size() / 3);
            mesh.positions.insert(mesh.positions.end(), &positions[3 * at], &positions[3 * at] + 3);
            if (!mesh.normals.empty()) mesh.normals.insert(mesh.normals.end(), {0.0f, 0.0f, 1.0f});
            if (!mesh.uvs.empty()) mesh.uvs.insert(mesh.uvs.end(), {0.0f, 0.0f});
        }
        return out;
    };
    for (const Chunk& c : chunks) {
        for (const Index v : c.pointV) mesh.points.push_back(vertex(v));
        std::size_t at = 0;
        for (const std::uint32_t size : c.lineSize) {
            for (std::uint32_t k = 1; k < size; ++k) {
                mesh.segments.push_back(vertex(c.lineV[at + k - 1]));
                mesh.segments.push_back(vertex(c.lineV[at + k]));
            }
            at += size;
        }
    }
}

}  // namespace

Counts countElements(const std::vector<Chunk>& chunks) {
    const std::size_t n = chunks.size();
    Counts counts;
    counts.v.assign(n + 1, 0);
    counts.vt.assign(n + 1, 0);
    counts.vn.assign(n + 1, 0);
    counts.faces.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        counts.v[i + 1] = counts.v[i] + chunks[i].v.size() / 3;
        counts.vt[i + 1] = counts.vt[i] + chunks[i].vt.size() / 2;
        counts.vn[i + 1] = counts.vn[i] + chunks[i].vn.size() / 3;
        counts.faces[i + 1] = counts.faces[i] + chunks[i].faceSize.size();
    }
    return counts;
}

CornerUse resolveIndices(std::vector<Chunk>& chunks, const Counts& counts, const Positions& where,
                         std::vector<Warning>& warnings) {
    const std::size_t n = chunks.size();
    std::vector<std::optional<ParseError>> rangeError(n);
    std::vector<std::uint8_t> allHaveVt(n, 1), allHaveVn(n, 1), anyVt(n, 0), anyVn(n, 0),
        direct(n, 1);
    const std::size_t count[3] = {counts.v.back(), counts.vt.back(), counts.vn.back()};
    static constexpr const char* kWhat[3] = {"vertex", "texture coordinate", "normal"};
    static constexpr const char* kPlural[3] = {"vertices", "texture coordinates", "normals"};
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
        Chunk& c = chunks[i];
        const std::size_t before[3] = {counts.v[i], counts.vt[i], counts.vn[i]};
        // A face's corner from a position in `corners`, for the error's column.
        const auto cornerPosition = [&](std::size_t slotIndex) {
            const std::size_t corner = slotIndex / 3;
            std::size_t first = 0, f = 0;
            while (f < c.faceSize.size() && first + c.faceSize[f] <= corner)
                first += c.faceSize[f++];
            return cornerAt(c.begin + c.faceAt[f], c.end, corner - first);
        };
        bool relativeBad = false;
        for (const auto& [slotIndex, local] : c.relative) {
            const std::int64_t absolute = static_cast<std::int64_t>(before[slotIndex % 3]) + local;
            if (absolute < 0) {
                fail(rangeError[i], cornerPosition(slotIndex),
                     fmt::format("relative {} index points before the first {}",
                                 kWhat[slotIndex % 3], kWhat[slotIndex % 3]));
                relativeBad = true;
                continue;
            }
            c.corners[slotIndex] = static_cast<Index>(std::min<std::int64_t>(absolute, kMaxIndex));
        }
        if (relativeBad) return;
        // p and l: relative indices made absolute, then every one checked, at its token.
        for (const Chunk::RelativeElement& r : c.relativeElements) {
            const std::int64_t absolute = static_cast<std::int64_t>(before[0]) + r.local;
            const std::uint32_t offset = r.line ? c.lineVAt[r.at] : c.pointAt[r.at];
            if (absolute < 0) {
                fail(rangeError[i], c.begin + offset,
                     "relative vertex index points before the first vertex");
                return;
            }
            (r.line ? c.lineV : c.pointV)[r.at] =
                static_cast<Index>(std::min<std::int64_t>(absolute, kMaxIndex));
        }
        for (const bool line : {false, true}) {
            const std::vector<Index>& vs = line ? c.lineV : c.pointV;
            const std::vector<std::uint32_t>& offsets = line ? c.lineVAt : c.pointAt;
            for (std::size_t k = 0; k < vs.size() && !rangeError[i]; ++k)
                if (static_cast<std::size_t>(vs[k]) >= count[0])
                    fail(rangeError[i], c.begin + offsets[k],
                         fmt::format("vertex index {} out of range (the file has {} {})",
                                     static_cast<std::int64_t>(vs[k]) + 1, count[0],
                                     count[0] == 1 ? "vertex" : "vertices"));
        }
        // The flags are kept in registers and stored once: the chunks' bytes share cache lines,
        // and a store per corner would pass those lines from core to core all the while.
        bool allVt = true, allVn = true, someVt = false, someVn = false, same = true,
             inRange = true;
        for (std::size_t at = 0; at < c.corners.size(); at += 3) {
            const Index* idx = &c.corners[at];
            for (std::size_t a = 0; a < 3; ++a)
                inRange &= idx[a] == kMissing || static_cast<std::size_t>(idx[a]) < count[a];
            allVt &= idx[1] != kMissing;
            someVt |= idx[1] != kMissing;
            allVn &= idx[2] != kMissing;
            someVn |= idx[2] != kMissing;
            same &= (idx[1] == kMissing || idx[1] == idx[0]) &&
                    (idx[2] == kMissing || idx[2] == idx[0]);
        }
        for (std::size_t at = 0; !inRange && at < c.corners.size() && !rangeError[i]; at += 3) {
            const Index* idx = &c.corners[at];
            for (std::size_t a = 0; a < 3 && !rangeError[i]; ++a)
                if (idx[a] != kMissing && static_cast<std::size_t>(idx[a]) >= count[a])
                    fail(rangeError[i], cornerPosition(at + a),
                         fmt::format("{} index {} out of range (the file has {} {})", kWhat[a],
                                     static_cast<std::int64_t>(idx[a]) + 1, count[a],
                                     count[a] == 1 ? kWhat[a] : kPlural[a]));
        }
        allHaveVt[i] = allVt;
        allHaveVn[i] = allVn;
        anyVt[i] = someVt;
        anyVn[i] = someVn;
        direct[i] = same;
    });
    for (const auto& e : rangeError)
        if (e) throw Error(where.at(e->at), e->message);

    CornerUse use;
    use.normals = anySet(anyVn);
    use.texcoords = anySet(anyVt);
    if (use.normals && !allSet(allHaveVn)) {
        warnings.push_back({SourceLocation{where.name(), 0, 0},
                            "some faces have normals and some do not: all normals are "
                            "computed instead"});
        use.normals = false;
    }
    if (use.texcoords && !allSet(allHaveVt))
        warnings.push_back({SourceLocation{where.name(), 0, 0},
                            "some faces have texture coordinates and some do not: the "
                            "others get (0, 0)"});
    use.direct = allSet(direct) && (!use.texcoords || count[1] >= count[0]) &&
                 (!use.normals || count[2] >= count[0]);
    return use;
}

std::vector<std::uint32_t> buildGroups(const std::vector<Chunk>& chunks, const Counts& counts,
                                       const Positions& where, TriangleMesh& mesh) {
    std::vector<std::uint32_t> groupOfFace;
    const bool grouped =
        std::any_of(chunks.begin(), chunks.end(), [](const Chunk& c) { return !c.usemtl.empty(); });
    if (!grouped) return groupOfFace;
    mesh.groups.clear();
    mesh.groupLines.clear();
    std::map<std::string, std::uint32_t> groupIndex;
    const auto groupOf = [&](const std::string& g, const char* at) {
        const auto [it, added] =
            groupIndex.try_emplace(g, static_cast<std::uint32_t>(mesh.groups.size()));
        if (added) {
            mesh.groups.push_back(g);
            mesh.groupLines.push_back(at ? where.at(at, false).line : 0);
        }
        return it->second;
    };
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    std::uint32_t current = kNone;
    groupOfFace.resize(counts.faces.back());
    for (std::size_t i = 0; i < chunks.size(); ++i) {
        const Chunk& c = chunks[i];
        std::size_t next = 0;
        for (std::size_t f = 0; f < c.faceSize.size(); ++f) {
            while (next < c.usemtl.size() && c.usemtl[next].first <= f) {
                current = groupOf(c.usemtl[next].second, c.usemtlAt[next]);
                ++next;
            }
            if (current == kNone) current = groupOf("", nullptr);
            groupOfFace[counts.faces[i] + f] = current;
        }
    }
    // The points' and segments' groups: the usemtl in force at each, in file order.
    std::uint32_t carried = kNone;  // at the start of the chunk
    for (const Chunk& c : chunks) {
        std::uint32_t g = carried;
        std::size_t next = 0;
        for (std::size_t k = 0; k < c.pointV.size(); ++k) {
            for (; next < c.usemtl.size() && c.usemtlElements[next].first <= k; ++next)
                g = groupOf(c.usemtl[next].second, c.usemtlAt[next]);
            if (g == kNone) g = groupOf("", nullptr);
            mesh.pointGroup.push_back(g);
        }
        g = carried;
        next = 0;
        for (std::size_t l = 0; l < c.lineSize.size(); ++l) {
            for (; next < c.usemtl.size() && c.usemtlElements[next].second <= l; ++next)
                g = groupOf(c.usemtl[next].second, c.usemtlAt[next]);
            if (g == kNone) g = groupOf("", nullptr);
            mesh.segmentGroup.insert(mesh.segmentGroup.end(), c.lineSize[l] - 1, g);
        }
        if (!c.usemtl.empty()) carried = groupOf(c.usemtl.back().second, c.usemtlAt.back());
    }
    return groupOfFace;
}

void triangulate(const std::vector<Chunk>& chunks, const Counts& counts, const CornerUse& use,
                 const std::vector<std::uint32_t>& faceGroups, TriangleMesh& mesh) {
    if (!faceGroups.empty()) {
        std::size_t triangles = 0;
        for (const Chunk& c : chunks)
            for (std::uint32_t s : c.faceSize) triangles += s - 2;
        reserveForWriting(mesh.faceGroup, triangles);
        mesh.faceGroup.resize(triangles);
    }
    if (use.direct)
        triangulateDirect(chunks, counts, use, faceGroups, mesh);
    else
        triangulateDistinct(chunks, counts, use, faceGroups, mesh);
    appendPointsAndLines(chunks, counts, use, mesh);
    // Room for one float past the positions, so that Embree reads them in place
    // (scene.cpp, sharesPositions); the direct path's gather left it already.
    if (mesh.positions.capacity() == mesh.positions.size())
        mesh.positions.reserve(mesh.positions.size() + 1);
}

void finishMesh(TriangleMesh& mesh, const std::string& name, std::vector<Warning>& warnings) {
    // Normals from the file: unit length; a zero one means the file's normals cannot be used.
    if (!mesh.normals.empty()) {
        std::size_t zero = 0;
        for (std::size_t v = 0; v < mesh.normals.size(); v += 3) {
            float* nn = &mesh.normals[v];
            const float length = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
            if (!(length > 0.0f)) {
                ++zero;
                continue;
            }
            if (length != 1.0f)
                for (int k = 0; k < 3; ++k) nn[k] /= length;
        }
        if (zero > 0) {
            warnings.push_back(
                {SourceLocation{name, 0, 0},
                 fmt::format("{} zero-length normals: all normals are computed instead", zero)});
            mesh.normals.clear();
        }
    }
    if (anyDegenerate(mesh)) removeDegenerate(mesh);
    if (mesh.skippedDegenerate > 0)
        warnings.push_back(
            {SourceLocation{name, 0, 0},
             fmt::format("{} degenerate triangles (zero area) skipped", mesh.skippedDegenerate)});
    if (!mesh.drawsAnything())
        throw Error(SourceLocation{name, 0, 0}, "the OBJ has no faces, points or lines");
}

void reportIgnored(const std::vector<Chunk>& chunks, const Positions& where,
                   std::vector<Warning>& warnings) {
    std::map<std::string, std::pair<const char*, std::size_t>> ignored;
    for (const Chunk& c : chunks)
        for (const auto& [key, first] : c.ignored) {
            auto [it, added] = ignored.try_emplace(key, first);
            if (!added) it->second.second += first.second;
        }
    for (const auto& [key, first] : ignored)
        warnings.push_back({where.at(first.first, false),
                            fmt::format("'{}' is not supported by illum; {} such line{} ignored",
                                        key, first.second, first.second == 1 ? "" : "s")});
}

void readMaterialLibraries(const std::vector<Chunk>& chunks, const Positions& where,
                           const std::string& folder, ObjModel& model) {
    for (const Chunk& c : chunks) {
        for (const auto& [at, library] : c.mtllib) {
            const std::string path = resolveFilePath(folder, library);
            try {
                checkFileAccess(loadLimits(), path);
            } catch (const Error& e) {
                model.warnings.push_back(
                    {where.at(at, false),
                     fmt::format("the material library '{}' is not read ({}); its materials get "
                                 "the default material",
                                 path, e.message())});
                continue;
            }
            std::string mtl;
            try {
                mtl = readFileText(path);
            } catch (const Error&) {
                model.warnings.push_back(
                    {where.at(at, false),
                     fmt::format("cannot open the material library '{}'; its materials get the "
                                 "default material",
                                 path)});
                continue;
            }
            // An MTL written beside a UTF-16 OBJ is UTF-16 too.
            const TextEncoding encoding = detectEncoding(mtl.data(), mtl.size(), path);
            const std::size_t mark = byteOrderMarkSize(encoding);
            if (encoding == TextEncoding::utf16Le || encoding == TextEncoding::utf16Be) {
                mtl = utf16ToUtf8(mtl.data() + mark, mtl.size() - mark,
                                  encoding == TextEncoding::utf16Be, path);
            } else if (mark > 0) {
                mtl.erase(0, mark);
            }
            readMtlString(mtl, path, std::filesystem::path(path).parent_path().string(),
                          model.materials, model.warnings);
        }
    }
}

}  // namespace illum::obj
