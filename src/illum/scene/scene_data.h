// SPDX-License-Identifier: Apache-2.0
#pragma once

// Scene internals shared by the scene and render modules: Embree handles and flat arrays
// indexed by Embree's geometry and primitive ids. Not part of the public API.

#include <embree3/rtcore.h>

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "illum/scene/scene.h"
#include "illum/scene/scene_description.h"

namespace illum::detail {

/// Spheres as Embree user geometry: float copies for the intersection callback, doubles for
/// shading.
struct SphereSet {
    std::vector<float> centerX, centerY, centerZ, radius;
    std::vector<Vec3> center;
    std::vector<double> radiusD;
    std::vector<int> material;
    std::vector<int> object;  ///< index into SceneDescription::objects
};

/// Infinite planes as user geometry with large finite bounds.
struct PlaneSet {
    std::vector<Vec3> point;
    std::vector<Vec3> normal;
    std::vector<int> material;
    std::vector<int> object;
    float extent = 1e6f;  ///< half-size of the bounding cube Embree sees
};

/// Flat-shaded triangles (boxes): one Embree triangle mesh.
struct TriangleSet {
    std::vector<float> vertices;  ///< x, y, z per vertex
    std::vector<unsigned> indices;
    std::vector<Vec3> faceNormal;  ///< unit, per triangle
    std::vector<int> material;     ///< per triangle
    std::vector<int> object;       ///< per triangle
};

/// Mesh objects' points (OBJ `p`, point clouds) as Embree sphere points, in world space.
struct PointSet {
    std::vector<float> xyzr;    ///< x, y, z, radius per point (Embree's FLOAT4 vertices)
    std::vector<float> colors;  ///< r, g, b per point (vertex colours, × Od), or empty
    std::vector<int> material;  ///< per point
    std::vector<int> object;    ///< per point
};

/// Mesh objects' line segments (OBJ `l`, line sets) as Embree round linear curves, in world
/// space: two vertices of their own per segment, segment s from vertex 2s to 2s + 1.
struct LineSet {
    std::vector<float> xyzr;      ///< x, y, z, radius per vertex (FLOAT4)
    std::vector<unsigned> first;  ///< per segment: its first vertex, 2s (Embree's index)
    std::vector<float> colors;    ///< r, g, b per vertex, or empty
    std::vector<int> material;    ///< per segment
    std::vector<int> object;      ///< per segment
};

/// What a MeshSet's pointers point into where that is neither its source mesh nor Embree's
/// vertex buffer; shared by the MeshSet's copies (frames that share a static child).
struct MeshArrays {
    std::vector<float> positions;     ///< world space, where Embree's buffer is not (instanced)
    std::vector<float> normals;       ///< the transformed normals, where transformed
    std::vector<int> vertexMaterial;  ///< Gouraud: the material each vertex is lit with
};

/// One mesh object, in world space: one Embree triangle geometry holding it in world space,
/// or (a dynamic mesh in a two-level build) an instance of a child holding it in object space.
struct MeshSet {
    const float* positions = nullptr;  ///< x, y, z per vertex, world space
    const float* normals = nullptr;    ///< unit, per vertex, outward, world space
    const float* uvs = nullptr;        ///< u, v per vertex, or null
    const std::uint32_t* indices = nullptr;
    std::size_t vertexCount = 0;
    std::size_t triangleCount = 0;
    std::shared_ptr<const MeshArrays> owned;  ///< where `positions` or `normals` may point
    std::shared_ptr<const TriangleMesh> source;
    std::vector<int> groupMaterials;  ///< scene material per group of `source`
    ShadingMode mode = ShadingMode::phong;
    bool mirrored = false;   ///< the transform flips orientation: face normals are negated
    bool textured = false;   ///< some of its materials have maps
    bool instanced = false;  ///< Embree holds it in object space: its hits' Ng are too
    int object = 0;

    int materialOf(std::size_t triangle) const {
        return groupMaterials.size() == 1 ? groupMaterials[0]
                                          : groupMaterials[source->groupOf(triangle)];
    }
    /// Gouraud: the material `vertex` is lit with (a vertex shared by faces of two materials
    /// is lit with the first one's).
    int materialOfVertex(std::size_t vertex) const {
        if (!owned || owned->vertexMaterial.empty()) return groupMaterials[0];
        return owned->vertexMaterial[vertex] < 0 ? 0 : owned->vertexMaterial[vertex];
    }
    Vec3 position(std::uint32_t v) const {
        const float* p = positions + 3 * static_cast<std::size_t>(v);
        return {p[0], p[1], p[2]};
    }
    Vec3 normal(std::uint32_t v) const {
        const float* n = normals + 3 * static_cast<std::size_t>(v);
        return {n[0], n[1], n[2]};
    }
    /// The unit outward face normal of `triangle` (by its winding).
    Vec3 faceNormal(std::size_t triangle) const {
        const std::uint32_t* t = indices + 3 * triangle;
        const Vec3 n = glm::cross(position(t[1]) - position(t[0]), position(t[2]) - position(t[0]));
        const double length = glm::length(n);
        const Vec3 unit = length > 0.0 ? n / length : Vec3(0.0, 0.0, 1.0);
        return mirrored ? -unit : unit;
    }
};

enum class GeometryKind { spheres, planes, triangles, mesh, points, lines };

/// What one Embree geometry is, and where its arrays are: the table a hit's (instID, geomID)
/// resolves through (Geometry::slot).
struct GeometrySlot {
    GeometryKind kind = GeometryKind::spheres;
    const SphereSet* spheres = nullptr;
    const PlaneSet* planes = nullptr;
    const TriangleSet* triangles = nullptr;
    const PointSet* points = nullptr;
    const LineSet* lines = nullptr;
    int mesh = -1;  ///< index into Geometry::meshes, or −1
};

/// A child scene of a two-level build, shared (immutable, through shared_ptr) by the frames
/// whose objects in it are unchanged: the static child (the objects that are not dynamic,
/// planes excepted, in world space), or one dynamic mesh's triangles in object space.
struct GeometryPart {
    RTCDevice device = nullptr;  ///< retained: the device of every frame that shares it
    RTCScene scene = nullptr;
    SphereSet spheres;
    TriangleSet triangles;
    PointSet points;
    LineSet lines;
    std::vector<MeshSet> meshes;      ///< the static child's meshes (world space)
    std::vector<GeometrySlot> slots;  ///< per geomID of `scene`; mesh: index into `meshes`
    std::vector<std::pair<Vec3, double>> bounds;  ///< as Geometry::bounds, of these objects
    Vec3 lo{std::numeric_limits<double>::infinity()};
    Vec3 hi{-std::numeric_limits<double>::infinity()};
    std::shared_ptr<const TriangleMesh> mesh;  ///< a dynamic mesh's child: what it holds

    GeometryPart() = default;
    GeometryPart(const GeometryPart&) = delete;
    GeometryPart& operator=(const GeometryPart&) = delete;
    ~GeometryPart();
};

/// What the objects alone decide: Embree's device and scene, and the arrays its callbacks and
/// the shading code read. Immutable once built; scenes whose objects are the same share it, so
/// that editing a material, a light, the camera or the output rebuilds no BVH.
///
/// Without a dynamic object it is one level: `scene` holds every object in world space and a
/// hit's geomID is its slot. With one it is two: `scene` is a top level of instances of the
/// static child (`staticPart`, identity), of `frameChild` (planes and the dynamic spheres and
/// boxes, rebuilt every frame; identity) and of each dynamic mesh's object-space child
/// (`meshParts`, with the object's transform); a hit's slot is firstSlot[instID] + geomID.
struct Geometry {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;  ///< what rays are traced against
    SphereSet spheres;         ///< one level: all of them; two: `frameChild`'s
    PlaneSet planes;
    TriangleSet triangles;
    PointSet points;  ///< one level: all of them; two: `frameChild`'s (the dynamic ones)
    LineSet lines;
    std::vector<MeshSet> meshes;      ///< every mesh object, world space (the static ones first)
    std::vector<GeometrySlot> slots;  ///< what each Embree geometry is (see `slot`)
    std::vector<unsigned> firstSlot;  ///< two levels: per top-level instID, its first slot
    std::shared_ptr<const GeometryPart> staticPart;  ///< two levels: the static child, or null
    /// Two levels: per entry of `meshes`, the object-space child it instances, or null.
    std::vector<std::shared_ptr<const GeometryPart>> meshParts;
    RTCScene frameChild = nullptr;  ///< two levels: this frame's own child, or null
    /// A bounding sphere (centre, radius) per finite object, for screen-space culling.
    std::vector<std::pair<Vec3, double>> bounds;
    bool unbounded = false;   ///< an infinite plane: every pixel may hit something
    Vec3 lo{0.0}, hi{0.0};    ///< the finite objects' box (lo > hi: none)
    double builtScale = 1.0;  ///< the scale the planes' extent was built for
    /// What the big meshes' BVH was built for (two levels: many frames, which the shared
    /// static child and each dynamic mesh's child are built for).
    SceneUse builtFor = SceneUse::oneFrame;
    /// One level: the bytes Embree's device holds for it (its BVH and buffers), counted by
    /// its memory monitor; 0 for two levels.
    std::atomic<std::int64_t> embreeBytes{0};

    /// The slot of a hit: of geometry `geomID` in the child that top-level instance `instID`
    /// instances, or of `geomID` itself where instID is RTC_INVALID_GEOMETRY_ID (one level).
    const GeometrySlot& slot(unsigned instID, unsigned geomID) const {
        return slots[instID == RTC_INVALID_GEOMETRY_ID ? geomID : firstSlot[instID] + geomID];
    }

    Geometry() = default;
    Geometry(const Geometry&) = delete;
    Geometry& operator=(const Geometry&) = delete;
    ~Geometry();
};

struct SceneData {
    SceneDescription description;
    std::shared_ptr<const Geometry> geometry;
    bool anyTransparent =
        false;  ///< some material has kt or opacity < 1 (shadow rays look through)
    double scale =
        1.0;  ///< size of the finite part of the scene (and its coordinates), for offsets
};

}  // namespace illum::detail
