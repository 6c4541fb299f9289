// SPDX-License-Identifier: Apache-2.0
// The scene file's objects (docs/scene-format.md): spheres, planes, boxes, meshes from OBJ
// files or written inline, and the generated shapes (icosphere, torus, cube), each with its
// material references.

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <utility>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "illum/io/model_reader.h"
#include "illum/io/scene_yaml_parts.h"

namespace illum::scene_yaml {

using namespace illum::yaml;

namespace {

Vec3 readDirection(const YAML::Node& node, const Source& file) {
    const Vec3 v = readVec3(node, file);
    require(glm::length(v) > 0.0, node, file, "must not be the zero vector");
    return glm::normalize(v);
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

// The shared default material: a plain white diffuse one.
int defaultMaterial(SceneDescription& scene) {
    const int index = materialIndex(scene, "(default)");
    return index >= 0 ? index : scene.addMaterial("(default)", Material{});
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

void readSphere(const YAML::Node& node, const SceneDescription& scene, const Source& file,
                ObjectDescription& object) {
    const MapReader map(node, file, "sphere", {"type", "center", "radius", "material"});
    object.type = ObjectType::sphere;
    object.center = readVec3(map.require("center"), file);
    object.radius = readNumber(map.require("radius"), file);
    require(object.radius > 0.0, map.get("radius"), file, "radius must be > 0");
    object.material = readMaterialRef(map, scene, file);
}

void readPlane(const YAML::Node& node, const SceneDescription& scene, const Source& file,
               ObjectDescription& object) {
    const MapReader map(node, file, "plane", {"type", "point", "normal", "material"});
    object.type = ObjectType::plane;
    object.point = readVec3(map.require("point"), file);
    object.normal = readDirection(map.require("normal"), file);
    object.material = readMaterialRef(map, scene, file);
}

void readBox(const YAML::Node& node, const SceneDescription& scene, const Source& file,
             ObjectDescription& object) {
    const MapReader map(node, file, "box", {"type", "min", "max", "material", "transform"});
    object.type = ObjectType::box;
    object.min = readVec3(map.require("min"), file);
    object.max = readVec3(map.require("max"), file);
    require(
        object.min.x < object.max.x && object.min.y < object.max.y && object.min.z < object.max.z,
        map.get("max"), file, "max must be greater than min on every axis");
    if (map.has("transform")) object.transform = readTransform(map.get("transform"), file);
    object.material = readMaterialRef(map, scene, file);
}

// The keys of a mesh object of type `type` (mesh or a generated shape).
std::vector<std::string> meshKeys(const std::string& type) {
    std::vector<std::string> keys = {"type", "material", "transform", "shading"};
    if (type == "mesh")
        keys.insert(keys.end(), {"file", "vertices", "indices", "normals", "uvs", "crease",
                                 "default_material", "point_radius"});
    if (type == "icosphere") keys.insert(keys.end(), {"subdivisions", "center", "radius"});
    if (type == "torus") keys.insert(keys.end(), {"major", "minor", "segments", "sides", "center"});
    if (type == "cube") keys.insert(keys.end(), {"center", "size"});
    return keys;
}

// Where a mesh object's triangles come from: an OBJ file, or a mesh read or generated here
// with the placement its shape parameters make (before the object's own transform).
struct MeshSource {
    std::shared_ptr<const ObjModel> obj;
    std::string objPath;
    TriangleMesh mesh;
    glm::dmat4 placement{1.0};
};

// type: mesh, from `file` (an OBJ, its warnings into the scene's) or written inline.
MeshSource readMeshData(const YAML::Node& node, const MapReader& map, SceneDescription& scene,
                        const Source& file) {
    MeshSource source;
    require(
        map.has("file") != map.has("vertices"), node, file,
        "a mesh needs either 'file' (a model: OBJ, glTF, PLY, ...) or 'vertices' and 'indices'");
    if (!map.has("file")) {
        source.mesh = readInlineMesh(map, file);
        return source;
    }
    const std::string path = resolvePath(file, readString(map.get("file"), file));
    source.objPath = path;
    try {
        source.obj = loadModelCached(path);
    } catch (const Error& e) {
        if (e.location().line > 0) throw;  // a position inside the OBJ
        fail(map.get("file"), file, e.message() + " ('" + path + "')");
    }
    scene.warnings.insert(scene.warnings.end(), source.obj->warnings.begin(),
                          source.obj->warnings.end());
    return source;
}

// type: icosphere, torus or cube, from its parameters.
MeshSource generatedShape(const std::string& type, const MapReader& map, const Source& file) {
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
    MeshSource source;
    if (type == "icosphere") {
        source.mesh = makeIcosphere(readCount("subdivisions", 3, 0, 8));
        const double r = readPositive("radius", 1.0);
        source.placement =
            glm::translate(glm::dmat4(1.0), center) * glm::scale(glm::dmat4(1.0), Vec3(r));
    } else if (type == "torus") {
        const double major = readPositive("major", 1.0);
        const double minor = readPositive("minor", 0.35);
        source.mesh = makeTorus(major, minor, readCount("segments", 64, 3, 4096),
                                readCount("sides", 32, 3, 4096));
        source.placement = glm::translate(glm::dmat4(1.0), center);
    } else {
        source.mesh = makeCube();
        const double size = readPositive("size", 2.0);
        source.placement =
            glm::translate(glm::dmat4(1.0), center) * glm::scale(glm::dmat4(1.0), Vec3(size / 2.0));
    }
    return source;
}

// A mesh read or generated here, cleaned and with its normals (crease angle).
std::shared_ptr<const TriangleMesh> finishedMesh(TriangleMesh mesh, const YAML::Node& node,
                                                 const MapReader& map, SceneDescription& scene,
                                                 const Source& file) {
    const double crease = map.has("crease") ? readNumber(map.get("crease"), file) : 60.0;
    require(crease >= 0.0 && crease <= 180.0, map.has("crease") ? map.get("crease") : node, file,
            "crease must be in [0, 180] degrees");
    removeDegenerate(mesh);
    if (mesh.skippedDegenerate > 0)
        scene.warnings.push_back({locate(node, file), fmt::format("{} degenerate triangles skipped",
                                                                  mesh.skippedDegenerate)});
    require(mesh.triangleCount() > 0, node, file, "the mesh has no triangles");
    computeNormals(mesh, crease);
    return std::make_shared<const TriangleMesh>(std::move(mesh));
}

// An OBJ's mesh, shared with the loaded model; normals for the OBJ that has none, computed
// once per loaded file.
std::shared_ptr<const TriangleMesh> objMesh(const std::shared_ptr<const ObjModel>& obj) {
    if (!obj->mesh.normals.empty()) return {obj, &obj->mesh};
    // The model read last and its mesh with normals: an animation reads its scene once per
    // frame, and the same OBJ then costs no second computation (nor a second copy to compare).
    static std::mutex mutex;
    static std::weak_ptr<const ObjModel> lastModel;
    static std::weak_ptr<const TriangleMesh> lastMesh;
    const std::lock_guard<std::mutex> lock(mutex);
    if (lastModel.lock() == obj)
        if (std::shared_ptr<const TriangleMesh> mesh = lastMesh.lock()) return mesh;
    auto copy = std::make_shared<TriangleMesh>(obj->mesh);
    computeNormals(*copy, 60.0);
    // The mesh keeps its model alive, so that the pair stays valid while the mesh is used.
    auto holder = std::make_shared<
        std::pair<std::shared_ptr<const ObjModel>, std::shared_ptr<const TriangleMesh>>>(obj, copy);
    std::shared_ptr<const TriangleMesh> mesh(holder, holder->second.get());
    lastModel = obj;
    lastMesh = mesh;
    return mesh;
}

// Each group's material: the object's, else a scene material of the group's name, else the
// MTL's, else `fallback` (default_material), else the default.
void assignGroupMaterials(ObjectDescription& object, const MeshSource& source, int fallback,
                          SceneDescription& scene) {
    for (const std::string& group : object.mesh->groups) {
        int m = object.material;
        if (m < 0 && !group.empty()) {
            m = materialIndex(scene, group);
            if (m < 0 && source.obj) {
                for (const ObjMaterial& om : source.obj->materials) {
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
                    {SourceLocation{source.objPath, line, 0},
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

void readMeshObject(const YAML::Node& node, const std::string& type, SceneDescription& scene,
                    const Source& file, ObjectDescription& object) {
    object.type = ObjectType::mesh;
    const MapReader map(node, file, type, meshKeys(type));
    MeshSource source =
        type == "mesh" ? readMeshData(node, map, scene, file) : generatedShape(type, map, file);
    object.mesh = source.obj ? objMesh(source.obj)
                             : finishedMesh(std::move(source.mesh), node, map, scene, file);
    if (map.has("transform")) object.transform = readTransform(map.get("transform"), file);
    object.transform = object.transform * source.placement;
    if (map.has("shading")) object.shading = readEnum<ShadingMode>(map.get("shading"), file);
    if (map.has("point_radius")) {
        object.pointRadius = readNumber(map.get("point_radius"), file);
        require(object.pointRadius > 0.0 && std::isfinite(object.pointRadius),
                map.get("point_radius"), file, "point_radius must be > 0");
    }
    object.material = readMaterialRef(map, scene, file);
    const int fallback = readMaterialRef(map, scene, file, "default_material");
    assignGroupMaterials(object, source, fallback, scene);
}

}  // namespace

int materialIndex(const SceneDescription& scene, const std::string& name) {
    const auto it = std::find(scene.materialNames.begin(), scene.materialNames.end(), name);
    return it == scene.materialNames.end() ? -1
                                           : static_cast<int>(it - scene.materialNames.begin());
}

ObjectDescription readObject(const YAML::Node& node, SceneDescription& scene, const Source& file) {
    require(node.IsMap(), node, file, "an object must be a mapping");
    const YAML::Node typeNode = node["type"];
    // The objects' types, then the generated shapes (meshes made from a few numbers).
    static const std::vector<std::string> kTypes = [] {
        std::vector<std::string> types = namesOf<ObjectType>();
        types.insert(types.end(), {"icosphere", "torus", "cube"});
        return types;
    }();
    require(static_cast<bool>(typeNode), node, file,
            "an object needs 'type' (" + nameList(kTypes) + ")");
    const std::string type = readChoice(typeNode, file, kTypes);
    ObjectDescription object;
    object.where = locate(node, file);
    switch (enumFromName<ObjectType>(type).value_or(ObjectType::mesh)) {
        case ObjectType::sphere:
            readSphere(node, scene, file, object);
            break;
        case ObjectType::plane:
            readPlane(node, scene, file, object);
            break;
        case ObjectType::box:
            readBox(node, scene, file, object);
            break;
        case ObjectType::mesh:
            readMeshObject(node, type, scene, file, object);
            break;
    }
    if (object.material < 0) object.material = defaultMaterial(scene);
    return object;
}

}  // namespace illum::scene_yaml
