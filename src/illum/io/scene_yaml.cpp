// SPDX-License-Identifier: Apache-2.0
// The scene reader's top level (scene_yaml.h): the scene mapping's keys in order, the
// materials with their textures, and the entry points for files, text and generated
// defaults under an overlay. Objects are read in scene_yaml_objects.cpp, the camera, model and
// output in scene_yaml_settings.cpp, overrides and export in scene_yaml_overrides.cpp.

#include "illum/io/scene_yaml.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <optional>

#include "illum/io/animated_scene.h"
#include "illum/io/model_yaml.h"
#include "illum/io/obj_reader.h"
#include "illum/io/scene_yaml_parts.h"
#include "illum/util/file_text.h"

namespace illum {

namespace scene_yaml {

using namespace illum::yaml;

void require(bool ok, const YAML::Node& node, const Source& file, const std::string& message) {
    if (!ok) fail(node, file, message);
}

std::string resolvePath(const Source& file, const std::string& path) {
    // The scene file's folder, for relative mesh and texture paths.
    return resolveFilePath(std::filesystem::path(file.file).parent_path().string(), path);
}

}  // namespace scene_yaml

namespace {

using namespace illum::yaml;
using namespace illum::scene_yaml;

// materials: {name: {...}, ...}, each with the textures its map_ keys name.
void readMaterials(const YAML::Node& materials, SceneDescription& scene, const Source& file) {
    require(materials.IsMap(), materials, file, "materials must be a mapping of name: {...}");
    for (const auto& entry : materials) {
        std::array<std::optional<YAML::Node>, 5> mapNodes;
        const Material m = readMaterial(entry.second, file, &mapNodes);
        MaterialMaps maps;
        TextureMap* targets[5] = {&maps.ambient, &maps.diffuse, &maps.specular, &maps.opacity,
                                  &maps.emission};
        for (int i = 0; i < 5; ++i) {
            if (!mapNodes[i]) continue;
            const YAML::Node& at = *mapNodes[i];
            const std::string path = resolvePath(file, readString(at, file));
            try {
                targets[i]->texture = loadTexture(path);
            } catch (const Error& e) {
                fail(at, file, e.message() + " ('" + path + "')");
            }
        }
        scene.addMaterial(readString(entry.first, file), m, std::move(maps));
    }
}

}  // namespace

namespace scene_yaml {

void readTopLevelValue(const std::string& key, const YAML::Node& node, SceneDescription& scene,
                       const Source& file) {
    if (key == "ambient") {
        scene.ambient = readRgb(node, file);
        require(scene.ambient.r >= 0 && scene.ambient.g >= 0 && scene.ambient.b >= 0, node, file,
                "ambient (Ia) must be >= 0");
    } else if (key == "background") {
        scene.background = readRgb(node, file);
        require(scene.background.r >= 0 && scene.background.g >= 0 && scene.background.b >= 0, node,
                file, "background must be >= 0");
    } else if (key == "ior") {
        scene.ior = readNumber(node, file);
        require(scene.ior > 0.0, node, file, "ior must be > 0");
    }
}

SceneDescription readSceneTree(const YAML::Node& root, const Source& file) {
    if (root.IsNull()) fail(root, file, "the scene is empty");
    const MapReader map(root, file, "scene",
                        {"camera", "ambient", "background", "ior", "lights", "materials", "objects",
                         "model", "depth_cue", "output", "animation"});
    SceneDescription scene;
    if (map.has("camera")) scene.camera = readCamera(map.get("camera"), file);
    for (const char* key : {"ambient", "background", "ior"})
        if (map.has(key)) readTopLevelValue(key, map.get(key), scene, file);
    if (map.has("lights")) {
        const YAML::Node lights = map.get("lights");
        require(lights.IsSequence(), lights, file, "lights must be a list");
        for (const YAML::Node& l : lights) scene.lights.push_back(readLight(l, file));
    }
    if (map.has("materials")) readMaterials(map.get("materials"), scene, file);
    if (map.has("objects")) {
        const YAML::Node objects = map.get("objects");
        require(objects.IsSequence(), objects, file, "objects must be a list");
        for (const YAML::Node& o : objects) scene.objects.push_back(readObject(o, scene, file));
    }
    if (map.has("model")) readModel(map.get("model"), scene, file);
    if (map.has("depth_cue") && !map.get("depth_cue").IsNull()) {
        scene.depthCue = readDepthCue(map.get("depth_cue"), file);
    }
    if (map.has("output")) scene.output = readOutput(map.get("output"), file);
    return scene;
}

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

Source textSource(const std::string& text, const std::string& name,
                  const std::vector<std::string>& overrides) {
    Source source(name);
    source.lineCount = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
    source.overrides = overrides;
    return source;
}

std::pair<YAML::Node, Source> withDefaults(const std::string& defaults,
                                           const std::string& defaultsName,
                                           const std::string& overlayPath,
                                           const std::vector<std::string>& overrides) {
    const std::string text =
        overlayPath.empty() ? std::string() : readFileText(overlayPath, "the scene file");
    Source source = textSource(text, overlayPath.empty() ? defaultsName : overlayPath, overrides);
    source.defaultsLine = source.lineCount + static_cast<int>(overrides.size());
    source.defaultsName = defaultsName;
    YAML::Node root =
        overlayPath.empty() ? YAML::Node(YAML::NodeType::Map) : loadString(text, overlayPath);
    if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) fail(root, source, "the scene must be a mapping");
    const YAML::Node generated = loadString(
        std::string(static_cast<std::size_t>(source.defaultsLine), '\n') + defaults, defaultsName);
    mergeDefaults(root, generated, true);
    return {root, source};
}

}  // namespace scene_yaml

SceneDescription loadSceneString(const std::string& text, const std::string& name,
                                 const std::vector<std::string>& overrides) {
    return AnimatedScene::fromString(text, name, overrides).at(0.0);
}

SceneDescription loadSceneFile(const std::string& path, const std::vector<std::string>& overrides) {
    return AnimatedScene::fromFile(path, overrides).at(0.0);
}

std::string exportSceneString(const std::string& text, const std::string& name,
                              const std::vector<std::string>& overrides) {
    const YAML::Node root = loadString(text, name);
    if (root.IsNull()) fail(root, name, "the scene is empty");
    const Source source = textSource(text, name, overrides);
    applyOverrides(root, source);
    return exportTree(root, source);
}

std::string exportSceneFile(const std::string& path, const std::vector<std::string>& overrides) {
    return exportSceneString(readFileText(path, "the scene file"), path, overrides);
}

SceneDescription loadSceneWithDefaults(const std::string& defaults, const std::string& defaultsName,
                                       const std::string& overlayPath,
                                       const std::vector<std::string>& overrides) {
    return AnimatedScene::withDefaults(defaults, defaultsName, overlayPath, overrides).at(0.0);
}

std::string exportSceneWithDefaults(const std::string& defaults, const std::string& defaultsName,
                                    const std::string& overlayPath,
                                    const std::vector<std::string>& overrides) {
    const auto [root, source] = withDefaults(defaults, defaultsName, overlayPath, overrides);
    applyOverrides(root, source);
    return exportTree(root, source);
}

bool isOverrideError(const Error& error) { return error.location().file.rfind("--set ", 0) == 0; }

}  // namespace illum
