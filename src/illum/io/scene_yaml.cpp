#include "illum/io/scene_yaml.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "illum/io/model_yaml.h"
#include "illum/io/obj_reader.h"
#include "illum/io/yaml_reader.h"
#include "illum/util/file_text.h"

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

// The index of the material called `name`, or −1.
int materialIndex(const SceneDescription& scene, const std::string& name) {
    const auto it = std::find(scene.materialNames.begin(), scene.materialNames.end(), name);
    return it == scene.materialNames.end() ? -1
                                           : static_cast<int>(it - scene.materialNames.begin());
}

// The material `key` names, or −1 without the key; an undefined name is an error.
int readMaterialRef(const MapReader& map, const SceneDescription& scene, const Source& file,
                    const char* key = "material") {
    if (!map.has(key)) return -1;
    const YAML::Node node = map.get(key);
    const std::string name = readString(node, file);
    if (const int index = materialIndex(scene, name); index >= 0) return index;
    const std::string suggestion = closestMatch(name, scene.materialNames);
    if (!suggestion.empty())
        fail(node, file,
             fmt::format("undefined material '{}' (did you mean '{}'?)", name, suggestion));
    fail(node, file, fmt::format("undefined material '{}'", name));
}

// The scene file's folder, for relative mesh and texture paths.
std::string folderOf(const Source& file) {
    return std::filesystem::path(file.file).parent_path().string();
}

std::string resolvePath(const Source& file, const std::string& path) {
    return resolveFilePath(folderOf(file), path);
}

// The shared default material: a plain white diffuse one.
int defaultMaterial(SceneDescription& scene) {
    const int index = materialIndex(scene, "(default)");
    return index >= 0 ? index : scene.addMaterial("(default)", Material{});
}

ShadingMode readShadingMode(const YAML::Node& node, const Source& file) {
    const std::string mode = readChoice(node, file, {"flat", "gouraud", "phong"});
    return mode == "flat" ? ShadingMode::flat
                          : (mode == "gouraud" ? ShadingMode::gouraud : ShadingMode::phong);
}

// A list of numbers, flat or as a list of lists each `width` long.
std::vector<double> readNumberList(const YAML::Node& node, const Source& file, std::size_t width,
                                   const char* what) {
    require(node.IsSequence(), node, file, fmt::format("{} must be a list", what));
    std::vector<double> out;
    for (const YAML::Node& item : node) {
        if (item.IsSequence()) {
            require(item.size() == width, item, file,
                    fmt::format("each entry of {} has {} numbers", what, width));
            for (const YAML::Node& x : item) out.push_back(readNumber(x, file));
        } else {
            out.push_back(readNumber(item, file));
        }
    }
    require(out.size() % width == 0, node, file,
            fmt::format("{} must hold a multiple of {} numbers (got {})", what, width, out.size()));
    return out;
}

TriangleMesh readInlineMesh(const MapReader& map, const Source& file) {
    TriangleMesh mesh;
    for (double x : readNumberList(map.require("vertices"), file, 3, "vertices"))
        mesh.positions.push_back(static_cast<float>(x));
    const std::size_t count = mesh.vertexCount();
    const YAML::Node indexNode = map.require("indices");
    for (double x : readNumberList(indexNode, file, 3, "indices")) {
        require(x >= 0 && x < static_cast<double>(count) && x == std::floor(x), indexNode, file,
                fmt::format("indices must be whole numbers in [0, {}] (got {})",
                            count == 0 ? 0 : count - 1, x));
        mesh.indices.push_back(static_cast<std::uint32_t>(x));
    }
    if (map.has("normals")) {
        for (double x : readNumberList(map.get("normals"), file, 3, "normals"))
            mesh.normals.push_back(static_cast<float>(x));
        require(mesh.normals.size() == mesh.positions.size(), map.get("normals"), file,
                "normals must have one entry per vertex");
        for (std::size_t v = 0; v < mesh.normals.size(); v += 3) {
            const Vec3 n(mesh.normals[v], mesh.normals[v + 1], mesh.normals[v + 2]);
            require(glm::length(n) > 0.0, map.get("normals"), file,
                    fmt::format("normal {} is the zero vector", v / 3));
            const Vec3 u = glm::normalize(n);
            for (int k = 0; k < 3; ++k) mesh.normals[v + k] = static_cast<float>(u[k]);
        }
    }
    if (map.has("uvs")) {
        for (double x : readNumberList(map.get("uvs"), file, 2, "uvs"))
            mesh.uvs.push_back(static_cast<float>(x));
        require(mesh.uvs.size() / 2 == count, map.get("uvs"), file,
                "uvs must have one entry per vertex");
    }
    return mesh;
}

ObjectDescription readObject(const YAML::Node& node, SceneDescription& scene, const Source& file) {
    require(node.IsMap(), node, file, "an object must be a mapping");
    const YAML::Node typeNode = node["type"];
    require(static_cast<bool>(typeNode), node, file,
            "an object needs 'type' (sphere, plane, box, mesh, icosphere, torus, cube)");
    const std::string type = readChoice(
        typeNode, file, {"sphere", "plane", "box", "mesh", "icosphere", "torus", "cube"});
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
    } else if (type == "box") {
        const MapReader map(node, file, "box", {"type", "min", "max", "material", "transform"});
        object.type = ObjectType::box;
        object.min = readVec3(map.require("min"), file);
        object.max = readVec3(map.require("max"), file);
        require(object.min.x < object.max.x && object.min.y < object.max.y &&
                    object.min.z < object.max.z,
                map.get("max"), file, "max must be greater than min on every axis");
        if (map.has("transform")) object.transform = readTransform(map.get("transform"), file);
        object.material = readMaterialRef(map, scene, file);
    } else {
        object.type = ObjectType::mesh;
        std::vector<std::string> keys = {"type", "material", "transform", "shading"};
        if (type == "mesh")
            keys.insert(keys.end(), {"file", "vertices", "indices", "normals", "uvs", "crease",
                                     "default_material"});
        if (type == "icosphere") keys.insert(keys.end(), {"subdivisions", "center", "radius"});
        if (type == "torus")
            keys.insert(keys.end(), {"major", "minor", "segments", "sides", "center"});
        if (type == "cube") keys.insert(keys.end(), {"center", "size"});
        const MapReader map(node, file, type, keys);
        // Shape parameters become a placement before the object's own transform.
        glm::dmat4 placement(1.0);
        std::shared_ptr<const ObjModel> obj;
        std::string objPath;
        TriangleMesh mesh;
        const auto readCount = [&](const char* key, int fallback, int lo, int hi) {
            if (!map.has(key)) return fallback;
            const int v = readInt(map.get(key), file);
            require(v >= lo && v <= hi, map.get(key), file,
                    fmt::format("{} must be in [{}, {}] (got {})", key, lo, hi, v));
            return v;
        };
        const auto readPositive = [&](const char* key, double fallback) {
            if (!map.has(key)) return fallback;
            const double v = readNumber(map.get(key), file);
            require(v > 0.0, map.get(key), file, fmt::format("{} must be > 0", key));
            return v;
        };
        const Vec3 center = map.has("center") ? readVec3(map.get("center"), file) : Vec3(0.0);
        if (type == "mesh") {
            require(map.has("file") != map.has("vertices"), node, file,
                    "a mesh needs either 'file' (an OBJ) or 'vertices' and 'indices'");
            if (map.has("file")) {
                const std::string path = resolvePath(file, readString(map.get("file"), file));
                objPath = path;
                try {
                    obj = loadObjCached(path);
                } catch (const Error& e) {
                    if (e.location().line > 0) throw;  // a position inside the OBJ
                    fail(map.get("file"), file, e.message() + " ('" + path + "')");
                }
                scene.warnings.insert(scene.warnings.end(), obj->warnings.begin(),
                                      obj->warnings.end());
            } else {
                mesh = readInlineMesh(map, file);
            }
        } else if (type == "icosphere") {
            mesh = makeIcosphere(readCount("subdivisions", 3, 0, 8));
            const double r = readPositive("radius", 1.0);
            placement =
                glm::translate(glm::dmat4(1.0), center) * glm::scale(glm::dmat4(1.0), Vec3(r));
        } else if (type == "torus") {
            const double major = readPositive("major", 1.0);
            const double minor = readPositive("minor", 0.35);
            mesh = makeTorus(major, minor, readCount("segments", 64, 3, 4096),
                             readCount("sides", 32, 3, 4096));
            placement = glm::translate(glm::dmat4(1.0), center);
        } else {
            mesh = makeCube();
            const double size = readPositive("size", 2.0);
            placement = glm::translate(glm::dmat4(1.0), center) *
                        glm::scale(glm::dmat4(1.0), Vec3(size / 2.0));
        }
        if (!obj) {
            const double crease = map.has("crease") ? readNumber(map.get("crease"), file) : 60.0;
            require(crease >= 0.0 && crease <= 180.0, map.has("crease") ? map.get("crease") : node,
                    file, "crease must be in [0, 180] degrees");
            removeDegenerate(mesh);
            if (mesh.skippedDegenerate > 0)
                scene.warnings.push_back(
                    {locate(node, file),
                     fmt::format("{} degenerate triangles skipped", mesh.skippedDegenerate)});
            require(mesh.triangleCount() > 0, node, file, "the mesh has no triangles");
            computeNormals(mesh, crease);
            object.mesh = std::make_shared<const TriangleMesh>(std::move(mesh));
        } else {
            if (obj->mesh.normals.empty()) {
                // Normals for the OBJ that has none: computed once per loaded file.
                auto copy = std::make_shared<TriangleMesh>(obj->mesh);
                computeNormals(*copy, 60.0);
                object.mesh = std::move(copy);
            } else {
                object.mesh = std::shared_ptr<const TriangleMesh>(obj, &obj->mesh);
            }
        }
        if (map.has("transform")) object.transform = readTransform(map.get("transform"), file);
        object.transform = object.transform * placement;
        if (map.has("shading")) object.shading = readShadingMode(map.get("shading"), file);
        object.material = readMaterialRef(map, scene, file);
        const int fallback = readMaterialRef(map, scene, file, "default_material");
        // Each group's material: the object's, else a scene material of the group's name,
        // else the MTL's, else default_material, else the default.
        for (const std::string& group : object.mesh->groups) {
            int m = object.material;
            if (m < 0 && !group.empty()) {
                m = materialIndex(scene, group);
                if (m < 0 && obj) {
                    for (const ObjMaterial& om : obj->materials) {
                        if (om.name != group) continue;
                        m = scene.addMaterial(om.name, om.material, om.maps);
                        break;  // the first of a name defined twice
                    }
                }
                if (m < 0) {
                    // At the OBJ's usemtl line.
                    const std::size_t g = object.groupMaterials.size();
                    const int line =
                        g < object.mesh->groupLines.size() ? object.mesh->groupLines[g] : 0;
                    scene.warnings.push_back(
                        {SourceLocation{objPath, line, 0},
                         fmt::format("usemtl '{}' names no material of the MTL libraries or the "
                                     "scene: the default material is used",
                                     group)});
                }
            }
            if (m < 0) m = fallback;
            object.groupMaterials.push_back(m < 0 ? defaultMaterial(scene) : m);
        }
        if (object.material < 0) object.material = object.groupMaterials.front();
    }
    if (object.material < 0) object.material = defaultMaterial(scene);
    return object;
}

void readModel(const YAML::Node& node, SceneDescription& scene, const Source& file) {
    const MapReader map(node, file, "model",
                        {"specular", "viewer", "terms", "shadows", "max_depth", "shading"});
    readModelOptions(node, file, scene.model);
    if (map.has("shading")) scene.shading = readShadingMode(map.get("shading"), file);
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

// Mesh files and textures as absolute paths, resolved as the loader resolves them, so that
// the exported text loads the same files from wherever it is saved.
void absolutePaths(const YAML::Node& root, const Source& file) {
    const auto absolute = [&](YAML::Node node) {
        if (node.IsScalar())
            node = std::filesystem::absolute(resolvePath(file, node.Scalar()))
                       .lexically_normal()
                       .string();
    };
    if (!root.IsMap()) return;
    const YAML::Node objects = root["objects"];
    if (objects && objects.IsSequence())
        for (const YAML::Node& o : objects)
            if (o.IsMap() && o["file"]) absolute(o["file"]);
    const YAML::Node materials = root["materials"];
    if (materials && materials.IsMap())
        for (const auto& entry : materials) {
            if (!entry.second.IsMap()) continue;
            for (const auto& key : entry.second)
                if (key.first.IsScalar() && key.first.Scalar().rfind("map_", 0) == 0)
                    absolute(key.second);
        }
}

std::string exportTree(const YAML::Node& root, const Source& file) {
    for (int i = 0; i < static_cast<int>(file.overrides.size()); ++i) applyOverride(root, file, i);
    absolutePaths(root, file);
    YAML::Emitter out;
    out << root;
    return std::string(out.c_str()) + "\n";
}

Source textSource(const std::string& text, const std::string& name,
                  const std::vector<std::string>& overrides) {
    Source source(name);
    source.lineCount = countLines(text);
    source.overrides = overrides;
    return source;
}

}  // namespace

SceneDescription loadSceneString(const std::string& text, const std::string& name,
                                 const std::vector<std::string>& overrides) {
    const Source source = textSource(text, name, overrides);
    SceneDescription scene = readScene(loadString(text, name), source);
    scene.name = stem(name);
    return scene;
}

SceneDescription loadSceneFile(const std::string& path, const std::vector<std::string>& overrides) {
    return loadSceneString(readFileText(path, "the scene file"), path, overrides);
}

std::string exportSceneString(const std::string& text, const std::string& name,
                              const std::vector<std::string>& overrides) {
    const YAML::Node root = loadString(text, name);
    if (root.IsNull()) fail(root, name, "the scene is empty");
    return exportTree(root, textSource(text, name, overrides));
}

std::string exportSceneFile(const std::string& path, const std::vector<std::string>& overrides) {
    return exportSceneString(readFileText(path, "the scene file"), path, overrides);
}

namespace {

void mergeDefaults(YAML::Node target, const YAML::Node& defaults, bool top) {
    for (const auto& entry : defaults) {
        const std::string key = entry.first.as<std::string>();
        const YAML::Node have = static_cast<const YAML::Node&>(target)[key];
        if (!have) {
            target[key] = entry.second;
        } else if (have.IsMap() && entry.second.IsMap()) {
            mergeDefaults(target[key], entry.second, false);
        } else if (top && key == "objects" && have.IsSequence() && entry.second.IsSequence()) {
            YAML::Node all(YAML::NodeType::Sequence);
            for (const YAML::Node& o : entry.second) all.push_back(o);
            for (const YAML::Node& o : have) all.push_back(o);
            target[key] = all;
        }
    }
}

// The overlay merged over the generated defaults, and the source its marks refer to.
std::pair<YAML::Node, Source> withDefaults(const std::string& defaults,
                                           const std::string& defaultsName,
                                           const std::string& overlayPath,
                                           const std::vector<std::string>& overrides) {
    const std::string text = overlayPath.empty() ? std::string() : readFileText(overlayPath, "the scene file");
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

}  // namespace

SceneDescription loadSceneWithDefaults(const std::string& defaults, const std::string& defaultsName,
                                       const std::string& overlayPath,
                                       const std::vector<std::string>& overrides) {
    const auto [root, source] = withDefaults(defaults, defaultsName, overlayPath, overrides);
    SceneDescription scene = readScene(root, source);
    scene.name = stem(defaultsName);
    return scene;
}

std::string exportSceneWithDefaults(const std::string& defaults, const std::string& defaultsName,
                                    const std::string& overlayPath,
                                    const std::vector<std::string>& overrides) {
    const auto [root, source] = withDefaults(defaults, defaultsName, overlayPath, overrides);
    return exportTree(root, source);
}

bool isOverrideError(const Error& error) { return error.location().file.rfind("--set ", 0) == 0; }

}  // namespace illum
