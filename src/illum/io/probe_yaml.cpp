// SPDX-License-Identifier: Apache-2.0
#include "illum/io/probe_yaml.h"

#include "illum/io/model_yaml.h"
#include "illum/io/yaml_reader.h"

namespace illum {

namespace {

using namespace illum::yaml;

Segment readSegment(const YAML::Node& node, const Source& file) {
    const MapReader map(node, file, "sweep path", {"from", "to"});
    return {readVec3(map.require("from"), file), readVec3(map.require("to"), file)};
}

Viewer readViewer(const YAML::Node& node, const Source& file) {
    const MapReader map(node, file, "viewer", {"position", "direction"});
    Viewer viewer;
    if (map.has("position") == map.has("direction"))
        fail(node, file, "the viewer needs exactly one of 'position' or 'direction'");
    if (map.has("position")) {
        viewer.position = readVec3(map.get("position"), file);
    } else {
        viewer.infinite = true;
        viewer.direction = readVec3(map.get("direction"), file);
        if (!(glm::length(viewer.direction) > 0.0))
            fail(map.get("direction"), file, "direction must not be the zero vector");
        viewer.direction = glm::normalize(viewer.direction);
    }
    return viewer;
}

Vec3 readNormal(const YAML::Node& node, const Source& file) {
    const Vec3 n = readVec3(node, file);
    if (!(glm::length(n) > 0.0)) fail(node, file, "the normal must not be the zero vector");
    return glm::normalize(n);
}

Probe readProbe(const YAML::Node& root, const Source& file) {
    const MapReader map(
        root, file, "probe file",
        {"points", "normal", "material", "ambient", "lights", "viewer", "model", "sweep"});
    Probe probe;
    const Vec3 defaultNormal =
        map.has("normal") ? readNormal(map.get("normal"), file) : Vec3(0.0, 1.0, 0.0);

    const YAML::Node points = map.require("points");
    if (!points.IsSequence() || points.size() == 0)
        fail(points, file, "points must be a non-empty list");
    for (const YAML::Node& p : points) {
        ProbePoint point;
        point.surface.normal = defaultNormal;
        if (p.IsSequence()) {
            point.surface.position = readVec3(p, file);
        } else {
            const MapReader pm(p, file, "point", {"name", "position", "normal"});
            if (pm.has("name")) point.name = readString(pm.get("name"), file);
            point.surface.position = readVec3(pm.require("position"), file);
            if (pm.has("normal")) point.surface.normal = readNormal(pm.get("normal"), file);
        }
        probe.points.push_back(point);
    }

    if (map.has("material")) probe.material = readMaterial(map.get("material"), file);
    if (map.has("ambient")) {
        probe.ambientIntensity = readRgb(map.get("ambient"), file);
        const Rgb& ia = probe.ambientIntensity;
        if (ia.r < 0.0 || ia.g < 0.0 || ia.b < 0.0)
            fail(map.get("ambient"), file, "ambient (Ia) must be >= 0");
    }
    const YAML::Node lights = map.require("lights");
    if (!lights.IsSequence()) fail(lights, file, "lights must be a list");
    for (const YAML::Node& l : lights) probe.lights.push_back(readLight(l, file));
    probe.viewer = readViewer(map.require("viewer"), file);
    if (map.has("model")) {
        const MapReader mm(map.get("model"), file, "model", {"specular", "terms"});
        readModelOptions(mm.node(), file, probe.options);
    }
    if (map.has("sweep")) {
        const MapReader sm(map.get("sweep"), file, "sweep", {"light", "viewer", "samples"});
        Sweep sweep;
        if (sm.has("light")) sweep.light = readSegment(sm.get("light"), file);
        if (sm.has("viewer")) sweep.viewer = readSegment(sm.get("viewer"), file);
        if (sm.has("samples")) {
            sweep.samples = readInt(sm.get("samples"), file);
            if (sweep.samples < 2 || sweep.samples > 1000000)
                fail(sm.get("samples"), file, "samples must be in [2, 1000000]");
        }
        if (!sweep.light && !sweep.viewer)
            fail(sm.node(), file, "a sweep needs 'light' or 'viewer'");
        if (sweep.light && (probe.lights.empty() || probe.lights[0].type == LightType::directional))
            fail(sm.get("light"), file,
                 "a light sweep moves the first light, which must be a point or spot light");
        if (sweep.viewer && probe.viewer.infinite)
            fail(sm.get("viewer"), file, "a viewer sweep needs a viewer with a position");
        probe.sweep = sweep;
    }
    if (auto bad = check(probe)) {
        const char* key = bad->field == "normal" ? "normal" : bad->field.c_str();
        const YAML::Node at = map.has(key) ? map.get(key) : root;
        fail(at, file, bad->message);
    }
    return probe;
}

}  // namespace

Probe loadProbeFile(const std::string& path) { return readProbe(loadFile(path), path); }

Probe loadProbeString(const std::string& text, const std::string& name) {
    return readProbe(loadString(text, name), name);
}

}  // namespace illum
