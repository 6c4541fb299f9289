// SPDX-License-Identifier: Apache-2.0
#include "illum/scene/scene_reuse.h"

#include <algorithm>
#include <cstddef>
#include <vector>

#include "illum/scene/shape_arrays.h"

namespace illum::detail {

namespace {

bool texturedGroups(const SceneDescription& s, const std::vector<int>& groups, int material) {
    const auto textured = [&](int g) {
        return static_cast<std::size_t>(g) < s.materialMaps.size() && s.materialMaps[g].any();
    };
    if (groups.empty()) return textured(material);
    return std::any_of(groups.begin(), groups.end(), textured);
}

// True when `y` (of `b`) builds the same geometry as `x` (of `a`): the same shape, material,
// mesh, shading mode, textured flag and dynamic flag.
bool sameObject(const SceneDescription& a, const ObjectDescription& x, const SceneDescription& b,
                const ObjectDescription& y) {
    if (x.type != y.type || x.dynamic != y.dynamic || x.material != y.material ||
        x.center != y.center || x.radius != y.radius || x.point != y.point ||
        x.normal != y.normal || x.min != y.min || x.max != y.max || x.transform != y.transform ||
        x.pointRadius != y.pointRadius || !sameMesh(x.mesh, y.mesh) ||
        x.groupMaterials != y.groupMaterials)
        return false;
    return x.type != ObjectType::mesh ||
           (x.shading.value_or(a.shading) == y.shading.value_or(b.shading) &&
            texturedGroups(a, x.groupMaterials, x.material) ==
                texturedGroups(b, y.groupMaterials, y.material));
}

}  // namespace

bool sameMesh(const std::shared_ptr<const TriangleMesh>& a,
              const std::shared_ptr<const TriangleMesh>& b) {
    if (a == b) return true;
    if (!a || !b) return false;
    return a->positions == b->positions && a->normals == b->normals && a->uvs == b->uvs &&
           a->indices == b->indices && a->faceGroup == b->faceGroup && a->colors == b->colors &&
           a->points == b->points && a->segments == b->segments && a->pointGroup == b->pointGroup &&
           a->segmentGroup == b->segmentGroup;
}

bool sameObjects(const SceneDescription& a, const SceneDescription& b) {
    if (a.objects.size() != b.objects.size()) return false;
    for (std::size_t i = 0; i < a.objects.size(); ++i)
        if (!sameObject(a, a.objects[i], b, b.objects[i])) return false;
    return true;
}

bool inStaticChild(const ObjectDescription& o) { return !o.dynamic && o.type != ObjectType::plane; }

bool anyDynamic(const SceneDescription& s) {
    return std::any_of(s.objects.begin(), s.objects.end(),
                       [](const ObjectDescription& o) { return o.dynamic; });
}

bool sameStaticObjects(const SceneDescription& a, const SceneDescription& b) {
    std::size_t i = 0, j = 0;
    for (;; ++i, ++j) {
        while (i < a.objects.size() && !inStaticChild(a.objects[i])) ++i;
        while (j < b.objects.size() && !inStaticChild(b.objects[j])) ++j;
        if (i == a.objects.size() || j == b.objects.size())
            return i == a.objects.size() && j == b.objects.size();
        if (i != j || !sameObject(a, a.objects[i], b, b.objects[j])) return false;
    }
}

std::shared_ptr<const Geometry> sharedGeometry(const SceneData& previous,
                                               const SceneDescription& description) {
    if (!sameObjects(previous.description, description)) return nullptr;
    const std::shared_ptr<const Geometry>& shared = previous.geometry;
    // Planes were cut at the extent of the scale they were built for: an eye that changes the
    // scale changes them, so they are built again.
    if (shared->planes.point.empty() ||
        sceneScale(shared->lo, shared->hi, description.camera.eye) == shared->builtScale)
        return shared;
    return nullptr;
}

}  // namespace illum::detail
