// SPDX-License-Identifier: Apache-2.0
#pragma once

// The OBJ reader's later stages (an internal header of the io layer), run in this order on
// the statements readStatements read (obj_statements.h) by parseObj (obj_reader.cpp):
// count the elements → resolve the indices → build the material groups → triangulate →
// finish the mesh (normals, degenerate triangles) → report ignored keywords → read the
// material libraries.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "illum/io/obj_reader.h"
#include "illum/io/obj_statements.h"

namespace illum::obj {

/// The elements before each chunk, n + 1 entries each (the last: the file's totals), for
/// the flat arrays and for relative indices.
struct Counts {
    std::vector<std::size_t> v, vt, vn, faces;
};
Counts countElements(const std::vector<Chunk>& chunks);

/// What the faces' corners carry.
struct CornerUse {
    bool texcoords = false;  ///< some face has vt (the others get (0, 0))
    bool normals = false;    ///< every face has vn (else every normal is computed)
    bool direct = false;     ///< every corner's vt and vn index is its v index
};

/// Makes relative indices absolute and range-checks every index (throws the first bad one,
/// at its corner); warns when only some faces have vn or vt.
CornerUse resolveIndices(std::vector<Chunk>& chunks, const Counts& counts, const Positions& where,
                         std::vector<Warning>& warnings);

/// The usemtl names as the mesh's groups, in first-use order, with their lines; the group of
/// each face (in file order), or nothing when the file has no usemtl; the groups of the
/// points and segments into the mesh's pointGroup and segmentGroup.
std::vector<std::uint32_t> buildGroups(const std::vector<Chunk>& chunks, const Counts& counts,
                                       const Positions& where, TriangleMesh& mesh);

/// The faces as triangle fans (0, k − 1, k), with the vertices they use: the OBJ's own where
/// `use.direct` allows, else one per distinct (v, vt, vn); then the p statements' points and
/// the l statements' segments.
void triangulate(const std::vector<Chunk>& chunks, const Counts& counts, const CornerUse& use,
                 const std::vector<std::uint32_t>& faceGroups, TriangleMesh& mesh);

/// The file's normals made unit length (a zero one drops them all, with a warning), and the
/// degenerate triangles removed (a warning); throws when no face, point or line is left.
void finishMesh(TriangleMesh& mesh, const std::string& name, std::vector<Warning>& warnings);

/// A warning per keyword illum does not use, at its first line, with its count.
void reportIgnored(const std::vector<Chunk>& chunks, const Positions& where,
                   std::vector<Warning>& warnings);

/// The mtllib libraries, resolved against `folder`, into `model`'s materials; one that cannot
/// be opened is a warning.
void readMaterialLibraries(const std::vector<Chunk>& chunks, const Positions& where,
                           const std::string& folder, ObjModel& model);

}  // namespace illum::obj
