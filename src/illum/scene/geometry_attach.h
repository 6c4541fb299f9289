// SPDX-License-Identifier: Apache-2.0
#pragma once

// The arrays of shape_arrays.h as Embree geometries of a scene, each recorded in the slots a
// hit resolves through (GeometrySlot). Internal to scene.

#include <embree3/rtcore.h>

#include <cstddef>
#include <utility>
#include <vector>

#include "illum/scene/scene_data.h"
#include "illum/scene/shape_arrays.h"

namespace illum::detail {

/// Triangles: over this many in all, a faster build than HIGH (see attachWorldMeshes).
constexpr std::size_t kBigMesh = 200000;

/// Commits `g`, attaches it to `scene` and records `what` in `slots`, by its geomID.
void attach(RTCScene scene, RTCGeometry g, const GeometrySlot& what,
            std::vector<GeometrySlot>& slots);
/// The slot of entry `mesh` of Geometry::meshes.
GeometrySlot meshSlot(int mesh);
/// The shapes of `sets` as Embree geometries of `scene`, each kind that has any: the points,
/// the lines, the spheres, the planes (where `sets` has them) and the boxes' triangles.
void attachShapes(RTCDevice device, RTCScene scene, ShapeSets& sets,
                  std::vector<GeometrySlot>& slots);
/// Whether Embree may read `mesh`'s positions where they are: its 16-byte loads of a vertex
/// read one float past the last, which the positions' vector must hold (the OBJ reader
/// reserves it).
bool sharesPositions(const TriangleMesh& mesh);
/// A triangle geometry of `mesh`'s triangles. Its vertices: `mesh`'s own positions where
/// `share` (sharesPositions, and the geometry needs them as they are; `vertices` is then null),
/// else a buffer of Embree's own (it pads it), to be filled through `vertices`. Sharing leaves
/// out a copy of the positions and its fresh memory.
RTCGeometry newMeshGeometry(RTCDevice device, const TriangleMesh& mesh, bool share,
                            float*& vertices);
/// Mesh objects as world-space Embree geometries of `scene`: the positions in Embree's buffer,
/// the rest in `meshes` (whose indices the slots record), their bounds into `bounds` and `box`.
/// Over kBigMesh triangles in all, the scene and each mesh are built at `bigMeshQuality`.
void attachWorldMeshes(RTCDevice device, RTCScene scene, const SceneDescription& description,
                       std::vector<MeshSet>& meshes, std::vector<GeometrySlot>& slots,
                       std::vector<std::pair<Vec3, double>>& bounds, BoxBounds& box,
                       RTCBuildQuality bigMeshQuality);

}  // namespace illum::detail
