// SPDX-License-Identifier: Apache-2.0
#include "illum/scene/scene.h"

#include "illum/scene/geometry_build.h"
#include "illum/scene/scene_data.h"
#include "illum/scene/scene_reuse.h"
#include "illum/scene/shape_arrays.h"

namespace illum {

using detail::GeometryPart;
using detail::SceneData;

Scene::Scene(SceneDescription description, const Scene* reuse, SceneUse use)
    : data_(std::make_unique<SceneData>()) {
    SceneData& d = *data_;
    d.description = std::move(description);
    if (reuse) d.geometry = detail::sharedGeometry(reuse->data(), d.description);
    if (!d.geometry)
        d.geometry = detail::anyDynamic(d.description)
                         ? detail::buildTwoLevel(d.description, reuse ? &reuse->data() : nullptr)
                         : detail::buildOneLevel(d.description, use);
    d.scale = detail::sceneScale(d.geometry->lo, d.geometry->hi, d.description.camera.eye);
    for (const Material& m : d.description.materials)
        d.anyTransparent = d.anyTransparent || m.transmission != Rgb(0.0) || m.opacity < 1.0;
}

Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

const SceneDescription& Scene::description() const { return data_->description; }

SceneBounds Scene::bounds() const { return {data_->geometry->lo, data_->geometry->hi}; }

SceneUse Scene::builtFor() const { return data_->geometry->builtFor; }

std::int64_t Scene::acceleratorBytes() const {
    return data_->geometry->embreeBytes.load(std::memory_order_relaxed);
}

bool Scene::sharesGeometryWith(const Scene& other) const {
    return data_->geometry == other.data_->geometry;
}

bool Scene::sharesStaticBvhWith(const Scene& other) const {
    const GeometryPart* mine = data_->geometry->staticPart.get();
    return mine && mine == other.data_->geometry->staticPart.get();
}

bool Scene::sharesMeshBvhWith(const Scene& other, int object) const {
    const GeometryPart* mine = detail::meshPartOf(*data_->geometry, object);
    return mine && mine == detail::meshPartOf(*other.data_->geometry, object);
}

}  // namespace illum
