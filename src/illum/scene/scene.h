// SPDX-License-Identifier: Apache-2.0
#pragma once

// A built scene: validated, converted to render-ready arrays, with its acceleration structure
// committed. Immutable after construction, so threads and concurrent viewer requests can share
// it. Embree stays behind the pimpl.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>

#include "illum/math/vec.h"
#include "illum/scene/scene_description.h"

namespace illum {

namespace detail {
struct SceneData;
}

/// How many renders a scene's acceleration structure is built for. It decides the quality of
/// Embree's build for big meshes (over 200,000 triangles in all), and nothing else: the image
/// is the same. One frame: Embree's Morton builder (LOW), much the faster build; many frames
/// (a viewer, a document edited and rendered again, a long animation whose frames share the
/// geometry): MEDIUM, whose BVH takes longer to build but traces faster and is smaller, so
/// that its build pays back over enough frames (measured in bench/).
enum class SceneUse { oneFrame, manyFrames };

/// The use of a scene whose geometry `renders` renders share (the frames of an animation whose
/// objects stay put): many frames from 32 on, where MEDIUM's longer build is paid back by
/// its faster frames (for S2 at 1920×1080, with a margin).
constexpr SceneUse sceneUseFor(std::size_t renders) {
    return renders >= 32 ? SceneUse::manyFrames : SceneUse::oneFrame;
}

/// The box around a scene's objects: spheres, boxes and meshes whole (points and lines with
/// their radius), a plane by its point.
struct SceneBounds {
    Vec3 lo;
    Vec3 hi;
    /// No object: lo > hi.
    bool empty() const { return !(lo.x <= hi.x); }
};

class Scene {
  public:
    /// Builds `description`; throws Error (with the object's position) for what only building
    /// finds, such as a degenerate box.
    explicit Scene(SceneDescription description, SceneUse use = SceneUse::oneFrame)
        : Scene(std::move(description), nullptr, use) {}
    /// The same, sharing `reuse`'s acceleration structure where `description`'s objects are
    /// the same as its (edits of materials, lights, camera, model or output): the result is
    /// the same scene as a fresh build, without building Embree's BVH again. With dynamic
    /// objects (an animation's next frame) it shares the parts that are the same: the static
    /// objects' BVH, and each dynamic mesh's object-space BVH, instanced at its new transform.
    /// `use` applies to what is built, not to what is shared.
    Scene(SceneDescription description, const Scene* reuse, SceneUse use = SceneUse::oneFrame);
    ~Scene();
    Scene(Scene&&) noexcept;
    Scene& operator=(Scene&&) noexcept;
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    const SceneDescription& description() const;
    /// Where the objects are.
    SceneBounds bounds() const;
    /// True when this scene and `other` share one built geometry (for tests and benchmarks).
    bool sharesGeometryWith(const Scene& other) const;
    /// True when both are two-level builds (some object is dynamic) sharing one static child:
    /// the BVH of the objects that are neither dynamic nor planes (for tests and benchmarks).
    bool sharesStaticBvhWith(const Scene& other) const;
    /// True when object `object` (an index into the objects) is a dynamic mesh in both and
    /// both instance one object-space BVH of it (for tests and benchmarks).
    bool sharesMeshBvhWith(const Scene& other, int object) const;
    /// What the geometry was built for: `use`, or the use of the scene it shares it with; many
    /// frames for a two-level build (some object dynamic), whose shared children are built
    /// for them (for tests and benchmarks).
    SceneUse builtFor() const;
    /// The bytes Embree holds for the one-level build's geometry (BVH and buffers), shared
    /// with the scenes that share it; 0 for two levels (for tests and benchmarks).
    std::int64_t acceleratorBytes() const;
    /// The internals, for the render module.
    const detail::SceneData& data() const { return *data_; }

  private:
    std::unique_ptr<detail::SceneData> data_;
};

}  // namespace illum
