// SPDX-License-Identifier: Apache-2.0
#pragma once

// Scene internals shared by the scene and render modules: Embree handles and flat arrays
// indexed by Embree's geometry and primitive ids. Not part of the public API.

#include <embree3/rtcore.h>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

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

/// One mesh object as one Embree triangle geometry, in world space.
struct MeshSet {
    const float* positions = nullptr;  ///< x, y, z per vertex: Embree's vertex buffer
    const float* normals = nullptr;    ///< unit, per vertex, outward
    const float* uvs = nullptr;        ///< u, v per vertex, or null
    const std::uint32_t* indices = nullptr;
    std::size_t vertexCount = 0;
    std::size_t triangleCount = 0;
    std::vector<float> ownedNormals;  ///< the transformed normals, where transformed
    std::shared_ptr<const TriangleMesh> source;
    std::vector<int> groupMaterials;  ///< scene material per group of `source`
    std::vector<int> vertexMaterial;  ///< Gouraud: the material each vertex is lit with
    ShadingMode mode = ShadingMode::phong;
    bool mirrored = false;  ///< the transform flips orientation: face normals are negated
    bool textured = false;  ///< some of its materials have maps
    int object = 0;

    int materialOf(std::size_t triangle) const {
        return groupMaterials.size() == 1 ? groupMaterials[0]
                                          : groupMaterials[source->groupOf(triangle)];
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

enum class GeometryKind { spheres, planes, triangles, mesh };

/// What the objects alone decide: Embree's device and scene, and the arrays its callbacks and
/// the shading code read. Immutable once built; scenes whose objects are the same share it, so
/// that editing a material, a light, the camera or the output rebuilds no BVH.
struct Geometry {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    SphereSet spheres;
    PlaneSet planes;
    TriangleSet triangles;
    std::vector<MeshSet> meshes;
    std::vector<GeometryKind> kindOfGeometry;  ///< indexed by Embree geomID
    std::vector<int> meshOfGeometry;           ///< indexed by Embree geomID: into meshes, or −1
    /// A bounding sphere (centre, radius) per finite object, for screen-space culling.
    std::vector<std::pair<Vec3, double>> bounds;
    bool unbounded = false;   ///< an infinite plane: every pixel may hit something
    Vec3 lo{0.0}, hi{0.0};    ///< the finite objects' box (lo > hi: none)
    double builtScale = 1.0;  ///< the scale the planes' extent was built for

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
