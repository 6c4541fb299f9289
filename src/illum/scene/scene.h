// SPDX-License-Identifier: Apache-2.0
#pragma once

// A built scene: validated, converted to render-ready arrays, with its acceleration structure
// committed. Immutable after construction, so threads and concurrent viewer requests can share
// it. Embree stays behind the pimpl.

#include <memory>
#include <utility>

#include "illum/scene/scene_description.h"

namespace illum {

namespace detail {
struct SceneData;
}

class Scene {
  public:
    /// Builds `description`; throws Error (with the object's position) for what only building
    /// finds, such as a degenerate box.
    explicit Scene(SceneDescription description) : Scene(std::move(description), nullptr) {}
    /// The same, sharing `reuse`'s acceleration structure where `description`'s objects are
    /// the same as its (edits of materials, lights, camera, model or output): the result is
    /// the same scene as a fresh build, without building Embree's BVH again. With dynamic
    /// objects (an animation's next frame) it shares the parts that are the same: the static
    /// objects' BVH, and each dynamic mesh's object-space BVH, instanced at its new transform.
    Scene(SceneDescription description, const Scene* reuse);
    ~Scene();
    Scene(Scene&&) noexcept;
    Scene& operator=(Scene&&) noexcept;
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    const SceneDescription& description() const;
    /// True when this scene and `other` share one built geometry (for tests and benchmarks).
    bool sharesGeometryWith(const Scene& other) const;
    /// True when both are two-level builds (some object is dynamic) sharing one static child:
    /// the BVH of the objects that are neither dynamic nor planes (for tests and benchmarks).
    bool sharesStaticBvhWith(const Scene& other) const;
    /// True when object `object` (an index into the objects) is a dynamic mesh in both and
    /// both instance one object-space BVH of it (for tests and benchmarks).
    bool sharesMeshBvhWith(const Scene& other, int object) const;
    /// The internals, for the render module.
    const detail::SceneData& data() const { return *data_; }

  private:
    std::unique_ptr<detail::SceneData> data_;
};

}  // namespace illum
