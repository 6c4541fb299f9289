// SPDX-License-Identifier: Apache-2.0
#include "illum/scene/geometry_build.h"

#include "illum/scene/embree_device.h"
#include "illum/scene/geometry_attach.h"
#include "illum/scene/shape_arrays.h"

namespace illum::detail {

namespace {

bool everyObject(const ObjectDescription& /*o*/) { return true; }

}  // namespace

std::shared_ptr<const Geometry> buildOneLevel(const SceneDescription& description, SceneUse use) {
    auto built = std::make_shared<Geometry>();
    Geometry& d = *built;
    d.device = newDevice();
    countBytes(d.device, d.embreeBytes);
    d.scene = rtcNewScene(d.device);
    rtcSetSceneBuildQuality(d.scene, RTC_BUILD_QUALITY_HIGH);

    // The finite part's size sets the ray offset scale and the planes' extent.
    BoxBounds box;
    ShapeSets sets{d.spheres, &d.planes, d.triangles, d.points,
                   d.lines,   d.bounds,  box,         &d.unbounded};
    addWorldObjects(description, everyObject, sets, d.meshes);
    attachShapes(d.device, d.scene, sets, d.slots);
    // Built for one frame: LOW (Embree's Morton builder), far faster to build; for many,
    // MEDIUM, whose BVH traces faster and is smaller (measured in bench/).
    d.builtFor = use;
    attachWorldMeshes(
        d.device, d.scene, description, d.meshes, d.slots, d.bounds, box,
        use == SceneUse::manyFrames ? RTC_BUILD_QUALITY_MEDIUM : RTC_BUILD_QUALITY_LOW);
    d.lo = box.lo;
    d.hi = box.hi;
    d.builtScale = sceneScale(d.lo, d.hi, description.camera.eye);
    d.planes.extent = static_cast<float>(1e4 * d.builtScale);
    rtcCommitScene(d.scene);
    checkEmbree(d.device, "build the scene");
    return built;
}

}  // namespace illum::detail
