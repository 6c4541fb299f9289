// SPDX-License-Identifier: Apache-2.0
#include "illum/serve/scene_json.h"

#include <fmt/format.h>

#include <algorithm>

#include <glm/geometric.hpp>

#include "illum/image/aov.h"
#include "illum/image/srgb.h"
#include "illum/scene/scene.h"

namespace illum::serve {

using nlohmann::json;

namespace {

json rgb(const Rgb& c) { return json::array({c.r, c.g, c.b}); }
json vec(const Vec3& v) { return json::array({v.x, v.y, v.z}); }

// The names each choice of the page offers, from the enums' tables (util/enum_names.h), in
// their order: the page spells none of them.
json options() {
    return {{"specular", namesOf<SpecularModel>()},
            {"shading", namesOf<ShadingMode>()},
            {"attenuation", namesOf<AttenuationMode>()},
            {"light_types", namesOf<LightType>()},
            {"aovs", namesOf<Aov>()},
            {"encoding", namesOf<Encoding>()},
            {"viewer", namesOf<ViewerKind>()},
            {"projection", namesOf<Projection>()}};
}

// The animation's settings and what it keys, for the page's timeline; null for a still scene.
json animationOf(const SceneDocument& doc) {
    if (!doc.animated()) return nullptr;
    return {{"duration", doc.duration()},
            {"fps", doc.fps()},
            {"loop", doc.loops()},
            {"frame_count", doc.frameCount()},
            {"paths", doc.animatedPaths()}};
}

json materialsOf(const SceneDescription& d) {
    json materials = json::array();
    for (std::size_t i = 0; i < d.materials.size(); ++i) {
        const Material& m = d.materials[i];
        const std::string& name = d.materialNames[i];
        materials.push_back({{"name", name},
                             {"path", "materials." + name},
                             // A dot in the name cannot be reached by a path.
                             {"editable", name.find('.') == std::string::npos && !name.empty()},
                             {"ka", rgb(m.ambient)},
                             {"kd", rgb(m.diffuse)},
                             {"ks", rgb(m.specular)},
                             {"n", rgb(m.shininess)},
                             {"color", rgb(m.diffuseColor)},
                             {"specular_color", rgb(m.specularColor)},
                             {"kr", rgb(m.reflection)},
                             {"kt", rgb(m.transmission)},
                             {"ior", m.ior},
                             {"opacity", m.opacity}});
    }
    return materials;
}

json lightsOf(const SceneDescription& d) {
    json lights = json::array();
    for (std::size_t i = 0; i < d.lights.size(); ++i) {
        const Light& l = d.lights[i];
        json light = {{"path", fmt::format("lights.{}", i)},
                      {"type", std::string(nameOf(l.type))},
                      {"intensity", rgb(l.intensity)},
                      {"attenuation", std::string(nameOf(l.attenuation))},
                      {"kc", l.constant},
                      {"kl", l.linear},
                      {"kq", l.quadratic}};
        if (l.type != LightType::directional) light["position"] = vec(l.position);
        if (l.type != LightType::point) light["direction"] = vec(l.direction);
        if (l.type == LightType::spot) {
            light["cutoff"] = l.cutoffDegrees;
            light["exponent"] = l.spotExponent;
        }
        lights.push_back(std::move(light));
    }
    return lights;
}

}  // namespace

json sceneJson(const SceneDocument& doc, const Scene& scene, double time) {
    const SceneDescription& d = scene.description();
    json terms = json::array();
    if (d.model.ambient) terms.push_back("ambient");
    if (d.model.diffuse) terms.push_back("diffuse");
    if (d.model.specular) terms.push_back("specular");
    const CameraDescription& c = d.camera;
    json depthCue = nullptr;
    if (d.depthCue)
        depthCue = {{"front", d.depthCue->front},      {"back", d.depthCue->back},
                    {"sf", d.depthCue->frontScale},    {"sb", d.depthCue->backScale},
                    {"color", rgb(d.depthCue->color)}, {"radial", d.depthCue->radial}};
    // Where the objects are, for the orbit's centre and the lights' slider ranges.
    const SceneBounds bounds = scene.bounds();
    Vec3 center = c.lookAt;
    double radius = 0.5 * glm::length(c.eye - c.lookAt);
    if (!bounds.empty()) {
        center = 0.5 * (bounds.lo + bounds.hi);
        radius = std::max(0.5 * glm::length(bounds.hi - bounds.lo), 1e-6);
    }
    json warnings = json::array();
    for (const Warning& w : d.warnings) warnings.push_back(toString(w));
    return {{"name", d.name},
            {"materials", materialsOf(d)},
            {"lights", lightsOf(d)},
            {"ambient", rgb(d.ambient)},
            {"background", rgb(d.background)},
            {"model",
             {{"specular", std::string(nameOf(d.model.specularModel))},
              {"viewer",
               std::string(nameOf(d.infiniteViewer ? ViewerKind::infinite : ViewerKind::local))},
              {"shading", std::string(nameOf(d.shading))},
              {"terms", std::move(terms)},
              {"shadows", d.shadows},
              {"max_depth", d.maxDepth}}},
            {"camera",
             {{"type", std::string(nameOf(c.orthographic ? Projection::orthographic
                                                         : Projection::perspective))},
              {"eye", vec(c.eye)},
              {"look_at", vec(c.lookAt)},
              {"up", vec(c.up)},
              {"fov_y", c.fovY},
              {"height", c.height}}},
            {"depth_cue", std::move(depthCue)},
            {"output",
             {{"width", d.output.width},
              {"height", d.output.height},
              {"samples", d.output.samples},
              {"encoding", std::string(nameOf(d.output.encoding))}}},
            {"bounds", {{"center", vec(center)}, {"radius", radius}}},
            {"meshes",
             std::any_of(d.objects.begin(), d.objects.end(),
                         [](const ObjectDescription& o) { return o.type == ObjectType::mesh; })},
            {"animation", animationOf(doc)},
            {"time", time},
            {"options", options()},
            {"srgb_to_linear", srgbDecodeTable()},
            {"warnings", std::move(warnings)}};
}

}  // namespace illum::serve
