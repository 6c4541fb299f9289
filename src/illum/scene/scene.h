#pragma once

// A built scene: validated, converted to render-ready arrays, with its acceleration structure
// committed. Immutable after construction, so threads and concurrent viewer requests can share
// it. Embree stays behind the pimpl.

#include <memory>

#include "illum/scene/scene_description.h"

namespace illum {

namespace detail {
struct SceneData;
}

class Scene {
  public:
    /// Builds `description`; throws Error (with the object's position) for what only building
    /// finds, such as a degenerate box.
    explicit Scene(SceneDescription description);
    ~Scene();
    Scene(Scene&&) noexcept;
    Scene& operator=(Scene&&) noexcept;
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    const SceneDescription& description() const;
    /// The internals, for the render module.
    const detail::SceneData& data() const { return *data_; }

  private:
    std::unique_ptr<detail::SceneData> data_;
};

}  // namespace illum
