// SPDX-License-Identifier: Apache-2.0
#pragma once

// A scene's objects as the flat arrays the Embree geometries and the shading code read: the
// spheres, planes and boxes, meshes' points and lines, and each mesh's MeshSet in world space;
// with their bounds for culling and the scene's size. Internal to scene.

#include <limits>
#include <utility>
#include <vector>

#include "illum/scene/scene_data.h"

namespace illum::detail {

// The finite objects' box, grown point by point.
struct BoxBounds {
    Vec3 lo{std::numeric_limits<double>::infinity()};
    Vec3 hi{-std::numeric_limits<double>::infinity()};
    void grow(const Vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
};

// Where sphere, plane and box objects and meshes' points and lines go: the arrays of one
// Embree scene.
struct ShapeSets {
    SphereSet& spheres;
    PlaneSet* planes;  ///< null where planes go elsewhere (a static child)
    TriangleSet& triangles;
    PointSet& points;
    LineSet& lines;
    std::vector<std::pair<Vec3, double>>& bounds;
    BoxBounds& box;
    bool* unbounded;
};

/// The size of the finite objects and of their coordinates, the eye included: what ray
/// offsets scale with.
double sceneScale(const Vec3& objectsLo, const Vec3& objectsHi, const Vec3& eye);

/// Adds a sphere, plane or box object to `sets`: its arrays, culling bounds and box.
void addShape(const ObjectDescription& o, int object, ShapeSets& sets);
/// A mesh object's points and line segments, in world space, into `sets`: radii from
/// point_radius or its default (kDefaultPointRadius of the world-space bounding box of the
/// vertices they use), the material of each one's group.
void addPointsAndLines(const ObjectDescription& o, int object, ShapeSets& sets);
/// True when mesh object `o` has triangles (a MeshSet of its own); its points and lines go
/// with the shapes.
bool hasTriangles(const ObjectDescription& o);
/// A mesh object's MeshSet, without its positions and normals.
MeshSet meshSetOf(const SceneDescription& description, const ObjectDescription& o, int object);
/// The objects of `description` that `select` selects, in world space: the shapes and
/// meshes' points and lines into `sets`, a MeshSet per mesh with triangles into `meshes`
/// (without positions and normals: attachWorldMeshes gives them).
void addWorldObjects(const SceneDescription& description, bool (*select)(const ObjectDescription&),
                     ShapeSets& sets, std::vector<MeshSet>& meshes);
/// The world-space arrays of mesh object `o`: positions into `positions` (3 floats per vertex;
/// null: the source's own, where the transform is the identity), the normals and Gouraud's
/// vertex materials into `arrays` where they are not the source's. One computation for every
/// build, so that a dynamic mesh's world positions are the floats a static one would have.
void worldSpace(const ObjectDescription& o, float* positions, MeshArrays& arrays, MeshSet& m);
/// A world-space mesh's bounds, for culling and the scene's size.
void addMeshBounds(const MeshSet& m, std::vector<std::pair<Vec3, double>>& bounds, BoxBounds& box);

}  // namespace illum::detail
