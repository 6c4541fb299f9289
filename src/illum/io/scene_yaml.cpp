#include "illum/io/scene_yaml.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "illum/io/model_yaml.h"
#include "illum/io/yaml_reader.h"

namespace illum {

namespace {

using namespace illum::yaml;

constexpr int kMaxImageSide = 65536;
constexpr int kMaxSamples = 1024;

int countLines(const std::string& text) {
    return static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
}

// Grafts "a.b.0.c=value" onto the tree.
void applyOverride(const YAML::Node& root, const Source& source, int index) {
    const std::string& spec = source.overrides[index];
    const SourceLocation where{"--set " + spec, 0, 0};
    const std::size_t eq = spec.find('=');
    if (eq == std::string::npos || eq == 0)
        throw Error(where, "expected key.path=value, e.g. materials.shiny.n=200");
    const std::string path = spec.substr(0, eq);
    const std::string value = spec.substr(eq + 1);
    if (value.find('\n') != std::string::npos) throw Error(where, "the value must be one line");

    std::vector<std::string> keys;
    std::stringstream parts(path);
    for (std::string key; std::getline(parts, key, '.');) {
        if (key.empty()) throw Error(where, fmt::format("empty key in '{}'", path));
        keys.push_back(key);
    }
    YAML::Node node;
    node.reset(root);
    std::string walked;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const std::string& key = keys[i];
        const bool last = i + 1 == keys.size();
        if (node.IsSequence()) {
            std::size_t n = 0;
            const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), n);
            if (ec != std::errc() || end != key.data() + key.size() || n >= node.size())
                throw Error(where, fmt::format("'{}' has {} entries, numbered from 0; there is no "
                                               "'{}'",
                                               walked, node.size(), key));
            if (last) {
                node[n] = loadOverride(value, source, index);
                return;
            }
            YAML::Node next = node[n];
            node.reset(next);
        } else {
            if (!node.IsMap() && !node.IsNull())
                throw Error(where, fmt::format("'{}' is a value, not a mapping", walked));
            // A const lookup: yaml-cpp's non-const operator[] would add the key on its own.
            if (!static_cast<const YAML::Node&>(node)[key]) {
                // A new key: parsed from the override too, so that an error about the key
                // itself (unknown, say) points at the override.
                node.force_insert(
                    loadOverride(key, source, index),
                    last ? loadOverride(value, source, index) : YAML::Node(YAML::NodeType::Map));
                if (last) return;
            } else if (last) {
                node[key] = loadOverride(value, source, index);
                return;
            }
            YAML::Node next = node[key];
            node.reset(next);
        }
        walked += (walked.empty() ? "" : ".") + key;
    }
}

void require(bool ok, const YAML::Node& node, const Source& file, const std::string& message) {
    if (!ok) fail(node, file, message);
}

Vec3 readDirection(const YAML::Node& node, const Source& file) {
    const Vec3 v = readVec3(node, file);
    require(glm::length(v) > 0.0, node, file, "must not be the zero vector");
    return glm::normalize(v);
}

CameraDescription readCamera(const YAML::Node& node, const Source& file) {
    const YAML::Node typeNode = node.IsMap() ? node["type"] : YAML::Node();
    const std::string type =
        typeNode ? readChoice(typeNode, file, {"perspective", "orthographic"}) : "perspective";
    CameraDescription camera;
    camera.orthographic = type == "orthographic";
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

glm::dmat4 readTransform(const YAML::Node& node, const Source& file) {
    require(node.IsSequence(), node, file,
            "transform must be a list of {rotate: [ax, ay, az, degrees]}, {translate: [x, y, z]} "
            "or {scale: s | [sx, sy, sz]}");
    glm::dmat4 m(1.0);
    for (const YAML::Node& step : node) {
        const MapReader map(step, file, "transform step", {"rotate", "translate", "scale"});
        require(step.size() == 1, step, file, "each transform step has exactly one key");
        glm::dmat4 t(1.0);
        if (map.has("rotate")) {
            const YAML::Node r = map.get("rotate");
            require(r.IsSequence() && r.size() == 4, r, file,
                    "rotate is [axis x, axis y, axis z, degrees]");
            const Vec3 axis(readNumber(r[0], file), readNumber(r[1], file), readNumber(r[2], file));
            require(glm::length(axis) > 0.0, r, file, "the rotation axis must not be zero");
            t = glm::rotate(glm::dmat4(1.0), glm::radians(readNumber(r[3], file)),
                            glm::normalize(axis));
        } else if (map.has("translate")) {
            t = glm::translate(glm::dmat4(1.0), readVec3(map.get("translate"), file));
        } else {
            const Vec3 s = readRgb(map.get("scale"), file);
            require(s.x != 0.0 && s.y != 0.0 && s.z != 0.0, map.get("scale"), file,
                    "scale factors must not be zero");
            t = glm::scale(glm::dmat4(1.0), s);
        }
        m = t * m;  // steps apply in the order listed
    }
    return m;
}

int readMaterialRef(const MapReader& map, const SceneDescription& scene, const Source& file) {
    if (!map.has("material")) return -1;
    const YAML::Node node = map.get("material");
    const std::string name = readString(node, file);
    const auto it = std::find(scene.materialNames.begin(), scene.materialNames.end(), name);
    if (it != scene.materialNames.end()) return static_cast<int>(it - scene.materialNames.begin());
    const std::string suggestion = closestMatch(name, scene.materialNames);
    if (!suggestion.empty())
        fail(node, file,
             fmt::format("undefined material '{}' (did you mean '{}'?)", name, suggestion));
    fail(node, file, fmt::format("undefined material '{}'", name));
}

ObjectDescription readObject(const YAML::Node& node, SceneDescription& scene, const Source& file) {
    require(node.IsMap(), node, file, "an object must be a mapping");
    const YAML::Node typeNode = node["type"];
    require(static_cast<bool>(typeNode), node, file, "an object needs 'type' (sphere, plane, box)");
    const std::string type = readChoice(typeNode, file, {"sphere", "plane", "box"});
    ObjectDescription object;
    object.where = locate(node, file);
    if (type == "sphere") {
        const MapReader map(node, file, "sphere", {"type", "center", "radius", "material"});
        object.type = ObjectType::sphere;
        object.center = readVec3(map.require("center"), file);
        object.radius = readNumber(map.require("radius"), file);
        require(object.radius > 0.0, map.get("radius"), file, "radius must be > 0");
        object.material = readMaterialRef(map, scene, file);
    } else if (type == "plane") {
        const MapReader map(node, file, "plane", {"type", "point", "normal", "material"});
        object.type = ObjectType::plane;
        object.point = readVec3(map.require("point"), file);
        object.normal = readDirection(map.require("normal"), file);
        object.material = readMaterialRef(map, scene, file);
    } else {
        const MapReader map(node, file, "box", {"type", "min", "max", "material", "transform"});
        object.type = ObjectType::box;
        object.min = readVec3(map.require("min"), file);
        object.max = readVec3(map.require("max"), file);
        require(object.min.x < object.max.x && object.min.y < object.max.y &&
                    object.min.z < object.max.z,
                map.get("max"), file, "max must be greater than min on every axis");
        if (map.has("transform")) object.transform = readTransform(map.get("transform"), file);
        object.material = readMaterialRef(map, scene, file);
    }
    if (object.material < 0) {
        // No material named: a plain white diffuse one, shared by all such objects.
        const auto it =
            std::find(scene.materialNames.begin(), scene.materialNames.end(), "(default)");
        if (it == scene.materialNames.end()) {
            scene.materialNames.emplace_back("(default)");
            scene.materials.emplace_back();
            object.material = static_cast<int>(scene.materials.size()) - 1;
        } else {
            object.material = static_cast<int>(it - scene.materialNames.begin());
        }
    }
    return object;
}

void readModel(const YAML::Node& node, SceneDescription& scene, const Source& file) {
    const MapReader map(node, file, "model",
                        {"specular", "viewer", "terms", "shadows", "max_depth"});
    readModelOptions(node, file, scene.model);
    if (map.has("viewer"))
        scene.infiniteViewer =
            readChoice(map.get("viewer"), file, {"local", "infinite"}) == "infinite";
    if (map.has("shadows")) scene.shadows = readBool(map.get("shadows"), file);
    if (map.has("max_depth")) {
        scene.maxDepth = readInt(map.get("max_depth"), file);
        require(scene.maxDepth >= 0 && scene.maxDepth <= 64, map.get("max_depth"), file,
                fmt::format("max_depth must be in [0, 64] (got {})", scene.maxDepth));
    }
}

OutputSettings readOutput(const YAML::Node& node, const Source& file) {
    const MapReader map(node, file, "output", {"width", "height", "samples", "encoding"});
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
    if (map.has("encoding"))
        out.encoding = readChoice(map.get("encoding"), file, {"srgb", "linear"}) == "linear"
                           ? Encoding::linear
                           : Encoding::srgb;
    return out;
}

SceneDescription readScene(const YAML::Node& root, const Source& file) {
    if (root.IsNull()) fail(root, file, "the scene is empty");
    for (int i = 0; i < static_cast<int>(file.overrides.size()); ++i) applyOverride(root, file, i);
    const MapReader map(root, file, "scene",
                        {"camera", "ambient", "background", "ior", "lights", "materials", "objects",
                         "model", "depth_cue", "output"});
    SceneDescription scene;
    if (map.has("camera")) scene.camera = readCamera(map.get("camera"), file);
    if (map.has("ambient")) {
        scene.ambient = readRgb(map.get("ambient"), file);
        require(scene.ambient.r >= 0 && scene.ambient.g >= 0 && scene.ambient.b >= 0,
                map.get("ambient"), file, "ambient (Ia) must be >= 0");
    }
    if (map.has("background")) {
        scene.background = readRgb(map.get("background"), file);
        require(scene.background.r >= 0 && scene.background.g >= 0 && scene.background.b >= 0,
                map.get("background"), file, "background must be >= 0");
    }
    if (map.has("ior")) {
        scene.ior = readNumber(map.get("ior"), file);
        require(scene.ior > 0.0, map.get("ior"), file, "ior must be > 0");
    }
    if (map.has("lights")) {
        const YAML::Node lights = map.get("lights");
        require(lights.IsSequence(), lights, file, "lights must be a list");
        for (const YAML::Node& l : lights) scene.lights.push_back(readLight(l, file));
    }
    if (map.has("materials")) {
        const YAML::Node materials = map.get("materials");
        require(materials.IsMap(), materials, file, "materials must be a mapping of name: {...}");
        for (const auto& entry : materials) {
            scene.materialNames.push_back(readString(entry.first, file));
            scene.materials.push_back(readMaterial(entry.second, file));
        }
    }
    if (map.has("objects")) {
        const YAML::Node objects = map.get("objects");
        require(objects.IsSequence(), objects, file, "objects must be a list");
        for (const YAML::Node& o : objects) scene.objects.push_back(readObject(o, scene, file));
    }
    if (map.has("model")) readModel(map.get("model"), scene, file);
    if (map.has("depth_cue")) {
        scene.depthCue = readDepthCue(map.get("depth_cue"), file);
    }
    if (map.has("output")) scene.output = readOutput(map.get("output"), file);
    return scene;
}

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace

SceneDescription loadSceneString(const std::string& text, const std::string& name,
                                 const std::vector<std::string>& overrides) {
    Source source(name);
    source.lineCount = countLines(text);
    source.overrides = overrides;
    SceneDescription scene = readScene(loadString(text, name), source);
    scene.name = stem(name);
    return scene;
}

SceneDescription loadSceneFile(const std::string& path, const std::vector<std::string>& overrides) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(SourceLocation{path, 0, 0}, "cannot open the scene file");
    std::ostringstream text;
    text << in.rdbuf();
    return loadSceneString(text.str(), path, overrides);
}

bool isOverrideError(const Error& error) { return error.location().file.rfind("--set ", 0) == 0; }

}  // namespace illum
