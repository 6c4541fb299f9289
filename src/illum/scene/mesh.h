// SPDX-License-Identifier: Apache-2.0
#pragma once

// Triangle meshes as plain data (the OBJ loader, inline scene meshes and the procedural
// shapes all produce one), and the computations on them that do not need Embree: vertex
// normals with a crease angle, and the procedural shapes.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "illum/util/enum_names.h"

namespace illum {

/// How a mesh is shaded (docs/model.md §8, "Shading modes for triangle meshes").
enum class ShadingMode { flat, gouraud, phong };

template <>
struct EnumNames<ShadingMode> {
    static constexpr std::array<EnumName<ShadingMode>, 3> kTable = {
        {{ShadingMode::flat, "flat"},
         {ShadingMode::gouraud, "gouraud"},
         {ShadingMode::phong, "phong"}}};
};

struct TriangleMesh {
    std::vector<float> positions;          ///< x, y, z per vertex
    std::vector<float> normals;            ///< x, y, z per vertex (unit), or empty
    std::vector<float> uvs;                ///< u, v per vertex, or empty
    std::vector<std::uint32_t> indices;    ///< three per triangle, counter-clockwise outside
    std::vector<std::uint32_t> faceGroup;  ///< per triangle: index into groups; empty: all 0
    /// The material name each group asks for (OBJ `usemtl`; "" where none was given).
    std::vector<std::string> groups{std::string()};
    std::vector<int> groupLines{0};     ///< the line of each group's first usemtl (0: none)
    std::size_t skippedDegenerate = 0;  ///< zero-area triangles left out when built
    /// r, g, b per vertex (linear, ≥ 0), multiplying Od (a model's vertex colours), or empty.
    std::vector<float> colors;
    /// Vertices drawn as spheres (OBJ `p`, point clouds), and pairs of vertices drawn as
    /// round tubes (OBJ `l`, line sets): docs/scene-format.md, "point_radius".
    std::vector<std::uint32_t> points;
    std::vector<std::uint32_t> segments;
    std::vector<std::uint32_t> pointGroup;    ///< per point: index into groups; empty: all 0
    std::vector<std::uint32_t> segmentGroup;  ///< per segment: index into groups; empty: all 0

    std::size_t vertexCount() const { return positions.size() / 3; }
    std::size_t triangleCount() const { return indices.size() / 3; }
    std::size_t segmentCount() const { return segments.size() / 2; }
    std::uint32_t groupOf(std::size_t triangle) const {
        return faceGroup.empty() ? 0u : faceGroup[triangle];
    }
    /// True when it draws something: a triangle, a point or a segment.
    bool drawsAnything() const { return !indices.empty() || !points.empty() || !segments.empty(); }
};

/// Gives `mesh` area-weighted vertex normals where it has none: each corner averages the
/// faces around its vertex that meet its own face at less than `creaseDegrees`, so a cube
/// stays faceted and a sphere smooth; vertices are split where their corners disagree.
void computeNormals(TriangleMesh& mesh, double creaseDegrees = 60.0);

/// Removes triangles with zero area or non-finite corners (counted in skippedDegenerate).
void removeDegenerate(TriangleMesh& mesh);

/// Whether removeDegenerate would remove any triangle, found by the threads together (oneTBB):
/// most meshes have none, and one thread would read all of a big one while the others wait. Not
/// for a forked child (the assimp import's), where oneTBB's threads are not to be used.
bool anyDegenerate(const TriangleMesh& mesh);

/// A unit sphere at the origin from an icosahedron subdivided `subdivisions` times (20·4^s
/// triangles), its normals the exact radial ones.
TriangleMesh makeIcosphere(int subdivisions);
/// A torus around the y axis: ring radius `major`, tube radius `minor`, `segments` around the
/// ring and `sides` around the tube; exact normals, uv over [0, 1]².
TriangleMesh makeTorus(double major, double minor, int segments, int sides);
/// The cube [−1, 1]³: 12 triangles with face normals (24 vertices) and per-face uv.
TriangleMesh makeCube();

}  // namespace illum
