// SPDX-License-Identifier: Apache-2.0
#pragma once

// What a scene may share with an earlier one: its whole geometry where its objects are the
// same, or (a two-level build) the static objects' child and the dynamic meshes' children.
// Internal to scene.

#include <memory>

#include "illum/scene/scene_data.h"

namespace illum::detail {

/// The same triangles: one mesh (an OBJ read once), or equal data (a procedural shape or an
/// inline mesh generated again; comparing costs far less than building its BVH).
bool sameMesh(const std::shared_ptr<const TriangleMesh>& a,
              const std::shared_ptr<const TriangleMesh>& b);
/// True when `b`'s objects build the same geometry as `a`'s: for each, the same shape,
/// material, mesh, shading mode, textured flag and dynamic flag.
bool sameObjects(const SceneDescription& a, const SceneDescription& b);
/// In a two-level build, the static child holds the objects that are neither dynamic nor
/// planes (a plane's extent follows the whole frame's scale, which moving objects change).
bool inStaticChild(const ObjectDescription& o);
bool anyDynamic(const SceneDescription& s);
/// True when `a` and `b` have the same static child: its objects at the same indices (the
/// child records them), each the same.
bool sameStaticObjects(const SceneDescription& a, const SceneDescription& b);
/// `previous`'s geometry where `description` builds the same (its objects the same, and its
/// planes, if any, cut for the same scale), else null.
std::shared_ptr<const Geometry> sharedGeometry(const SceneData& previous,
                                               const SceneDescription& description);

}  // namespace illum::detail
