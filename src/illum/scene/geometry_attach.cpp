// SPDX-License-Identifier: Apache-2.0
#include "illum/scene/geometry_attach.h"

#include <cstdint>
#include <memory>

#include "illum/scene/analytic_shapes.h"
#include "illum/scene/embree_device.h"

namespace illum::detail {

namespace {

// Each kind of shape: its Embree geometry (not committed), or null where the set is empty,
// and its slot.

RTCGeometry newGeometry(RTCDevice device, PointSet& points) {
    if (points.material.empty()) return nullptr;
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, points.xyzr.data(),
                               0, 4 * sizeof(float), points.material.size());
    checkEmbree(device, "make the points");
    return g;
}

RTCGeometry newGeometry(RTCDevice device, LineSet& lines) {
    if (lines.material.empty()) return nullptr;
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, lines.xyzr.data(),
                               0, 4 * sizeof(float), lines.xyzr.size() / 4);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, lines.first.data(), 0,
                               sizeof(unsigned), lines.first.size());
    checkEmbree(device, "make the lines");
    return g;
}

RTCGeometry newGeometry(RTCDevice device, SphereSet& spheres) {
    return spheres.radius.empty() ? nullptr : newSphereGeometry(device, spheres);
}

RTCGeometry newGeometry(RTCDevice device, PlaneSet& planes) {
    return planes.point.empty() ? nullptr : newPlaneGeometry(device, planes);
}

RTCGeometry newGeometry(RTCDevice device, TriangleSet& triangles) {
    if (triangles.indices.empty()) return nullptr;
    const std::size_t vertexCount = triangles.vertices.size() / 3;
    triangles.vertices.push_back(0.0f);  // Embree reads 16 bytes at the last vertex
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                               triangles.vertices.data(), 0, 3 * sizeof(float), vertexCount);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                               triangles.indices.data(), 0, 3 * sizeof(unsigned),
                               triangles.indices.size() / 3);
    return g;
}

GeometrySlot slotOf(const PointSet& points) {
    return {.kind = GeometryKind::points, .points = &points};
}
GeometrySlot slotOf(const LineSet& lines) { return {.kind = GeometryKind::lines, .lines = &lines}; }
GeometrySlot slotOf(const SphereSet& spheres) {
    return {.kind = GeometryKind::spheres, .spheres = &spheres};
}
GeometrySlot slotOf(const PlaneSet& planes) {
    return {.kind = GeometryKind::planes, .planes = &planes};
}
GeometrySlot slotOf(const TriangleSet& triangles) {
    return {.kind = GeometryKind::triangles, .triangles = &triangles};
}

// One kind's geometry, attached and recorded where it has any shape.
template <class Set>
void attachSet(RTCDevice device, RTCScene scene, Set& set, std::vector<GeometrySlot>& slots) {
    if (RTCGeometry g = newGeometry(device, set)) attach(scene, g, slotOf(set), slots);
}

}  // namespace

void attach(RTCScene scene, RTCGeometry g, const GeometrySlot& what,
            std::vector<GeometrySlot>& slots) {
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    if (slots.size() <= id) slots.resize(id + 1);
    slots[id] = what;
}

GeometrySlot meshSlot(int mesh) { return {.kind = GeometryKind::mesh, .mesh = mesh}; }

void attachShapes(RTCDevice device, RTCScene scene, ShapeSets& sets,
                  std::vector<GeometrySlot>& slots) {
    // In this order: the slots are the geomIDs.
    attachSet(device, scene, sets.points, slots);
    attachSet(device, scene, sets.lines, slots);
    attachSet(device, scene, sets.spheres, slots);
    if (sets.planes) attachSet(device, scene, *sets.planes, slots);
    attachSet(device, scene, sets.triangles, slots);
}

bool sharesPositions(const TriangleMesh& mesh) {
    return mesh.positions.capacity() > mesh.positions.size();
}

RTCGeometry newMeshGeometry(RTCDevice device, const TriangleMesh& mesh, bool share,
                            float*& vertices) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    if (share) {
        vertices = nullptr;
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                   mesh.positions.data(), 0, 3 * sizeof(float), mesh.vertexCount());
    } else {
        vertices = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               mesh.vertexCount()));
    }
    checkEmbree(device, "allocate a mesh");
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, mesh.indices.data(),
                               0, 3 * sizeof(std::uint32_t), mesh.triangleCount());
    return g;
}

void attachWorldMeshes(RTCDevice device, RTCScene scene, const SceneDescription& description,
                       std::vector<MeshSet>& meshes, std::vector<GeometrySlot>& slots,
                       std::vector<std::pair<Vec3, double>>& bounds, BoxBounds& box,
                       RTCBuildQuality bigMeshQuality) {
    // Embree builds a mesh's own BVH at its geometry's quality (MEDIUM unless set): the
    // scene's alone changes little.
    std::size_t meshTriangles = 0;
    for (const MeshSet& m : meshes) meshTriangles += m.triangleCount;
    const bool big = meshTriangles > kBigMesh;
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        MeshSet& m = meshes[i];
        const ObjectDescription& o = description.objects[static_cast<std::size_t>(m.object)];
        float* vertices = nullptr;
        const bool share = o.transform == glm::dmat4(1.0) && sharesPositions(*o.mesh);
        RTCGeometry g = newMeshGeometry(device, *o.mesh, share, vertices);
        if (big) rtcSetGeometryBuildQuality(g, bigMeshQuality);
        auto arrays = std::make_shared<MeshArrays>();
        worldSpace(o, vertices, *arrays, m);
        m.owned = std::move(arrays);
        addMeshBounds(m, bounds, box);
        attach(scene, g, meshSlot(static_cast<int>(i)), slots);
    }
    // Big meshes: a faster build than HIGH, whose spatial splits are slow to build for that
    // many triangles and gain little for primary rays (measured in bench/).
    if (big) rtcSetSceneBuildQuality(scene, bigMeshQuality);
}

}  // namespace illum::detail
