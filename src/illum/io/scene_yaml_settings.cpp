// SPDX-License-Identifier: Apache-2.0
// The scene file's camera, model and output mappings (docs/scene-format.md).

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "illum/io/model_yaml.h"
#include "illum/io/scene_yaml_parts.h"

namespace illum::scene_yaml {

using namespace illum::yaml;

namespace {

constexpr int kMaxImageSide = 65536;
constexpr int kMaxSamples = 1024;

}  // namespace

CameraDescription readCamera(const YAML::Node& node, const Source& file) {
    const YAML::Node typeNode = node.IsMap() ? node["type"] : YAML::Node();
    const Projection projection =
        typeNode ? readEnum<Projection>(typeNode, file) : Projection::perspective;
    const std::string type(nameOf(projection));
    CameraDescription camera;
    camera.orthographic = projection == Projection::orthographic;
    const MapReader map(node, file, fmt::format("{} camera", type),
                        camera.orthographic
                            ? std::vector<std::string>{"type", "eye", "look_at", "up", "height"}
                            : std::vector<std::string>{"type", "eye", "look_at", "up", "fov_y"});
    if (map.has("eye")) camera.eye = readVec3(map.get("eye"), file);
    if (map.has("look_at")) camera.lookAt = readVec3(map.get("look_at"), file);
    if (map.has("up")) camera.up = readVec3(map.get("up"), file);
    if (map.has("fov_y")) {
        camera.fovY = readNumber(map.get("fov_y"), file);
        require(camera.fovY > 0.0 && camera.fovY < 180.0, map.get("fov_y"), file,
                fmt::format("fov_y must be in (0, 180) degrees (got {})", camera.fovY));
    }
    if (map.has("height")) {
        camera.height = readNumber(map.get("height"), file);
        require(camera.height > 0.0, map.get("height"), file, "height must be > 0");
    }
    const Vec3 forward = camera.lookAt - camera.eye;
    require(glm::length(forward) > 0.0, map.has("look_at") ? map.get("look_at") : node, file,
            "look_at must differ from eye");
    const double sine = glm::length(glm::cross(glm::normalize(forward), camera.up));
    require(glm::length(camera.up) > 0.0 && sine > 1e-9, map.has("up") ? map.get("up") : node, file,
            "up must not be zero or parallel to the view direction");
    return camera;
}

void readModel(const YAML::Node& node, SceneDescription& scene, const Source& file) {
    const MapReader map(node, file, "model",
                        {"specular", "viewer", "terms", "shadows", "max_depth", "shading"});
    readModelOptions(node, file, scene.model);
    if (map.has("shading")) scene.shading = readEnum<ShadingMode>(map.get("shading"), file);
    if (map.has("viewer"))
        scene.infiniteViewer =
            readEnum<ViewerKind>(map.get("viewer"), file) == ViewerKind::infinite;
    if (map.has("shadows")) scene.shadows = readBool(map.get("shadows"), file);
    if (map.has("max_depth")) {
        scene.maxDepth = readInt(map.get("max_depth"), file);
        require(scene.maxDepth >= 0 && scene.maxDepth <= 64, map.get("max_depth"), file,
                fmt::format("max_depth must be in [0, 64] (got {})", scene.maxDepth));
    }
}

OutputSettings readOutput(const YAML::Node& node, const Source& file) {
    const MapReader map(
        node, file, "output",
        {"width", "height", "samples", "encoding", "adaptive", "adaptive_threshold"});
    OutputSettings out;
    for (const auto& [key, target] : {std::pair{"width", &out.width}, {"height", &out.height}}) {
        if (!map.has(key)) continue;
        *target = readInt(map.get(key), file);
        require(*target >= 1 && *target <= kMaxImageSide, map.get(key), file,
                fmt::format("{} must be in [1, {}] pixels (got {})", key, kMaxImageSide, *target));
    }
    if (map.has("samples")) {
        out.samples = readInt(map.get("samples"), file);
        const int k = static_cast<int>(std::lround(std::sqrt(std::max(out.samples, 0))));
        require(out.samples >= 1 && out.samples <= kMaxSamples && k * k == out.samples,
                map.get("samples"), file,
                fmt::format("samples must be a square k*k in [1, {}] (1, 4, 9, 16, ...), got {}",
                            kMaxSamples, out.samples));
    }
    if (map.has("encoding")) out.encoding = readEnum<Encoding>(map.get("encoding"), file);
    if (map.has("adaptive")) out.adaptive = readBool(map.get("adaptive"), file);
    if (map.has("adaptive_threshold")) {
        out.adaptiveThreshold = readInt(map.get("adaptive_threshold"), file);
        require(out.adaptiveThreshold >= 0 && out.adaptiveThreshold <= 255,
                map.get("adaptive_threshold"), file,
                fmt::format("adaptive_threshold must be in [0, 255] 8-bit codes (got {})",
                            out.adaptiveThreshold));
    }
    return out;
}

}  // namespace illum::scene_yaml
