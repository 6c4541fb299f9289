// SPDX-License-Identifier: Apache-2.0
// The two-level build (geometry_build.h): a top level of instances of children that the
// frames of an animation share.
#include "illum/scene/geometry_build.h"

#include <algorithm>
#include <array>
#include <vector>

#include "illum/scene/embree_device.h"
#include "illum/scene/geometry_attach.h"
#include "illum/scene/scene_reuse.h"
#include "illum/scene/shape_arrays.h"

namespace illum::detail {

namespace {

// The static child of a two-level build: the objects `inStaticChild` selects, in world space,
// as buildOneLevel builds them.
std::shared_ptr<const GeometryPart> buildStaticPart(RTCDevice device,
                                                    const SceneDescription& description) {
    auto built = std::make_shared<GeometryPart>();
    GeometryPart& p = *built;
    rtcRetainDevice(device);
    p.device = device;
    p.scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(p.scene, RTC_BUILD_QUALITY_HIGH);
    BoxBounds box;
    bool unbounded = false;
    ShapeSets sets{p.spheres, nullptr, p.triangles, p.points, p.lines, p.bounds, box, &unbounded};
    addWorldObjects(description, inStaticChild, sets, p.meshes);
    attachShapes(device, p.scene, sets, p.slots);
    // Shared by the frames of an animation: the better BVH pays over many renders.
    attachWorldMeshes(device, p.scene, description, p.meshes, p.slots, p.bounds, box,
                      RTC_BUILD_QUALITY_MEDIUM);
    p.lo = box.lo;
    p.hi = box.hi;
    rtcCommitScene(p.scene);
    checkEmbree(device, "build the static objects");
    return built;
}

// A dynamic mesh's child: its triangles in object space (its own positions, or Embree's copy
// of them).
std::shared_ptr<const GeometryPart> buildMeshPart(RTCDevice device,
                                                  const std::shared_ptr<const TriangleMesh>& mesh) {
    auto built = std::make_shared<GeometryPart>();
    GeometryPart& p = *built;
    rtcRetainDevice(device);
    p.device = device;
    p.mesh = mesh;
    p.scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(p.scene, mesh->triangleCount() > kBigMesh ? RTC_BUILD_QUALITY_MEDIUM
                                                                      : RTC_BUILD_QUALITY_HIGH);
    float* vertices = nullptr;
    RTCGeometry g = newMeshGeometry(device, *mesh, sharesPositions(*mesh), vertices);
    if (vertices) std::copy(mesh->positions.begin(), mesh->positions.end(), vertices);
    rtcCommitGeometry(g);
    rtcAttachGeometry(p.scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(p.scene);
    checkEmbree(device, "build a mesh");
    return built;
}

// A top-level instance of `child` placed by `transform` (object to world).
void attachInstance(Geometry& d, RTCScene child, const glm::dmat4& transform,
                    const std::vector<GeometrySlot>& childSlots) {
    RTCGeometry g = rtcNewGeometry(d.device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(g, child);
    // Column-major 3×4: glm's columns, their first three rows.
    std::array<float, 12> xfm{};
    std::size_t at = 0;
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 3; ++row) xfm[at++] = static_cast<float>(transform[column][row]);
    rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm.data());
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(d.scene, g);
    rtcReleaseGeometry(g);
    if (d.firstSlot.size() <= id) d.firstSlot.resize(id + 1, 0);
    d.firstSlot[id] = static_cast<unsigned>(d.slots.size());
    d.slots.insert(d.slots.end(), childSlots.begin(), childSlots.end());
}

// The child a dynamic mesh object `o` (number `object`) instances: one built earlier in this
// frame or in `previous` for the same triangles, else a new one.
std::shared_ptr<const GeometryPart> meshPartFor(const Geometry& d, const ObjectDescription& o,
                                                int object, const Geometry* previous) {
    for (const auto& part : d.meshParts)
        if (part && part->mesh == o.mesh) return part;
    if (previous) {
        for (std::size_t i = 0; i < previous->meshParts.size(); ++i) {
            const auto& part = previous->meshParts[i];
            if (part && previous->meshes[i].object == object && sameMesh(part->mesh, o.mesh))
                return part;
        }
        for (const auto& part : previous->meshParts)
            if (part && part->mesh == o.mesh) return part;
    }
    return buildMeshPart(d.device, o.mesh);
}

// The objects outside the static child into `d`: the shapes and points and lines into `sets`
// (this frame's own child), each dynamic mesh in world space (for shading) into d.meshes, and
// the object-space child it instances (for Embree) into d.meshParts.
void addFrameObjects(const SceneDescription& description, Geometry& d, ShapeSets& sets,
                     const Geometry* before) {
    for (std::size_t index = 0; index < description.objects.size(); ++index) {
        const ObjectDescription& o = description.objects[index];
        if (inStaticChild(o)) continue;
        const auto object = static_cast<int>(index);
        if (o.type != ObjectType::mesh) {
            addShape(o, object, sets);
            continue;
        }
        addPointsAndLines(o, object, sets);
        if (!hasTriangles(o)) continue;
        MeshSet m = meshSetOf(description, o, object);
        m.instanced = true;
        auto arrays = std::make_shared<MeshArrays>();
        if (o.transform != glm::dmat4(1.0)) arrays->positions.resize(3 * m.vertexCount);
        // (The identity: the source's floats, as a static mesh's copy of them would be.)
        worldSpace(o, arrays->positions.empty() ? nullptr : arrays->positions.data(), *arrays, m);
        m.owned = std::move(arrays);
        addMeshBounds(m, d.bounds, sets.box);
        d.meshParts.push_back(meshPartFor(d, o, object, before));
        d.meshes.push_back(std::move(m));
    }
}

// The top level: instances of the static child, of this frame's own child (where it has
// anything) and of each dynamic mesh's child at its transform.
void attachInstances(const SceneDescription& description, Geometry& d, ShapeSets& sets) {
    std::vector<GeometrySlot> frameSlots;
    if (!d.spheres.radius.empty() || !d.planes.point.empty() || !d.triangles.indices.empty() ||
        !d.points.material.empty() || !d.lines.material.empty()) {
        d.frameChild = rtcNewScene(d.device);
        rtcSetSceneBuildQuality(d.frameChild, RTC_BUILD_QUALITY_HIGH);
        attachShapes(d.device, d.frameChild, sets, frameSlots);
        rtcCommitScene(d.frameChild);
        checkEmbree(d.device, "build the dynamic objects");
    }
    d.scene = rtcNewScene(d.device);
    const glm::dmat4 identity(1.0);
    if (d.staticPart) attachInstance(d, d.staticPart->scene, identity, d.staticPart->slots);
    if (d.frameChild) attachInstance(d, d.frameChild, identity, frameSlots);
    for (std::size_t i = 0; i < d.meshes.size(); ++i) {
        if (!d.meshParts[i]) continue;
        const ObjectDescription& o =
            description.objects[static_cast<std::size_t>(d.meshes[i].object)];
        attachInstance(d, d.meshParts[i]->scene, o.transform, {meshSlot(static_cast<int>(i))});
    }
}

}  // namespace

std::shared_ptr<const Geometry> buildTwoLevel(const SceneDescription& description,
                                              const SceneData* previous) {
    auto built = std::make_shared<Geometry>();
    Geometry& d = *built;
    d.builtFor = SceneUse::manyFrames;  // the children shared from frame to frame
    // The children of one frame are instanced by the next: one device for all of them.
    const Geometry* before = previous ? previous->geometry.get() : nullptr;
    if (before) {
        rtcRetainDevice(before->device);
        d.device = before->device;
    } else {
        d.device = newDevice();
    }
    const bool anyStatic =
        std::any_of(description.objects.begin(), description.objects.end(), inStaticChild);
    if (before && before->staticPart && sameStaticObjects(previous->description, description))
        d.staticPart = before->staticPart;
    else if (anyStatic)
        d.staticPart = buildStaticPart(d.device, description);

    BoxBounds box;
    if (d.staticPart) {
        d.meshes = d.staticPart->meshes;  // the static child's slots hold these indices
        d.bounds = d.staticPart->bounds;
        box.lo = d.staticPart->lo;
        box.hi = d.staticPart->hi;
    }
    d.meshParts.assign(d.meshes.size(), nullptr);
    ShapeSets sets{d.spheres, &d.planes, d.triangles, d.points,
                   d.lines,   d.bounds,  box,         &d.unbounded};
    addFrameObjects(description, d, sets, before);
    d.lo = box.lo;
    d.hi = box.hi;
    d.builtScale = sceneScale(d.lo, d.hi, description.camera.eye);
    d.planes.extent = static_cast<float>(1e4 * d.builtScale);
    attachInstances(description, d, sets);
    rtcCommitScene(d.scene);
    checkEmbree(d.device, "build the scene");
    return built;
}

const GeometryPart* meshPartOf(const Geometry& g, int object) {
    for (std::size_t i = 0; i < g.meshParts.size(); ++i)
        if (g.meshes[i].object == object) return g.meshParts[i].get();
    return nullptr;
}

}  // namespace illum::detail
