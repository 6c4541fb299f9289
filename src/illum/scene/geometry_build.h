// SPDX-License-Identifier: Apache-2.0
#pragma once

// Building a scene's Geometry (scene_data.h): one level where no object is dynamic, two
// (instances of shared children) where some are. Internal to scene.

#include <memory>

#include "illum/scene/scene.h"
#include "illum/scene/scene_data.h"

namespace illum::detail {

/// One level: every object in world space in one Embree scene (no dynamic object); the big
/// meshes' BVH built for `use`.
std::shared_ptr<const Geometry> buildOneLevel(const SceneDescription& description, SceneUse use);
/// Two levels (some object is dynamic): the static child, shared with `previous` (the scene
/// of the frame before, or null) where its objects are the same; each dynamic mesh's
/// object-space child, shared where its triangles are; this frame's own child; the top level
/// of their instances.
std::shared_ptr<const Geometry> buildTwoLevel(const SceneDescription& description,
                                              const SceneData* previous);
/// The child that object `object` (a dynamic mesh) instances, or null.
const GeometryPart* meshPartOf(const Geometry& g, int object);

}  // namespace illum::detail
