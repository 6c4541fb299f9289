// SPDX-License-Identifier: Apache-2.0
#include "illum/io/model_yaml.h"

#include <fmt/format.h>

#include "illum/io/yaml_reader.h"
#include "illum/shading/validate.h"

namespace illum::yaml {

namespace {

// Throws the first range error of `value` at the position of its key in `map`.
template <typename T>
void checkAt(const MapReader& map, const T& value) {
    if (auto bad = check(value)) {
        const char* key = bad->field.c_str();
        const YAML::Node at = map.has(key) ? map.get(key) : map.node();
        fail(at, map.file(), bad->message);
    }
}

}  // namespace

AttenuationMode parseAttenuation(const std::string& name) {
    if (const auto mode = enumFromName<AttenuationMode>(name)) return *mode;
    throw Error(fmt::format("unknown attenuation '{}' (expected {})", name,
                            nameList(namesOf<AttenuationMode>(), " or ")));
}

SpecularModel parseSpecularModel(const std::string& name) {
    if (const auto model = enumFromName<SpecularModel>(name)) return *model;
    throw Error(fmt::format("unknown specular model '{}' (expected {})", name,
                            nameList(namesOf<SpecularModel>(), " or ")));
}

Material readMaterial(const YAML::Node& node, const Source& file,
                      std::array<std::optional<YAML::Node>, 5>* maps) {
    std::vector<std::string> keys = {"ka",       "kd",
                                     "ks",       "n",
                                     "color",    "specular_color",
                                     "kr",       "kt",
                                     "ior",      "transmission_color",
                                     "emission", "opacity",
                                     "fresnel",  "specular_weight"};
    static constexpr const char* kMapKeys[5] = {"map_ka", "map_kd", "map_ks", "map_d", "map_ke"};
    if (maps) keys.insert(keys.end(), std::begin(kMapKeys), std::end(kMapKeys));
    const MapReader map(node, file, "material", keys);
    if (maps) {
        for (int i = 0; i < 5; ++i)
            if (map.has(kMapKeys[i])) (*maps)[i] = map.get(kMapKeys[i]);
    }
    Material m;
    if (map.has("kd")) m.diffuse = readRgb(map.get("kd"), file);
    // "Ka e Kd são vulgarmente iguais": without ka, ka = kd.
    m.ambient = map.has("ka") ? readRgb(map.get("ka"), file) : m.diffuse;
    if (map.has("ks")) m.specular = readRgb(map.get("ks"), file);
    if (map.has("n")) m.shininess = readRgb(map.get("n"), file);
    if (map.has("color")) m.diffuseColor = readRgb(map.get("color"), file);
    if (map.has("specular_color")) m.specularColor = readRgb(map.get("specular_color"), file);
    if (map.has("kr")) m.reflection = readRgb(map.get("kr"), file);
    if (map.has("kt")) m.transmission = readRgb(map.get("kt"), file);
    if (map.has("ior")) m.ior = readNumber(map.get("ior"), file);
    if (map.has("transmission_color"))
        m.transmissionColor = readRgb(map.get("transmission_color"), file);
    if (map.has("emission")) m.emission = readRgb(map.get("emission"), file);
    if (map.has("opacity")) m.opacity = readNumber(map.get("opacity"), file);
    if (map.has("fresnel")) m.fresnel = readEnum<FresnelMode>(map.get("fresnel"), file);
    if (map.has("specular_weight"))
        m.specularWeight = readEnum<SpecularWeight>(map.get("specular_weight"), file);
    checkAt(map, m);
    return m;
}

Light readLight(const YAML::Node& node, const Source& file) {
    if (!node.IsMap()) fail(node, file, "a light must be a mapping");
    Light light;
    if (const YAML::Node typeNode = node["type"]) light.type = readEnum<LightType>(typeNode, file);
    std::vector<std::string> allowed = {"type", "intensity"};
    switch (light.type) {
        case LightType::point:
            allowed.insert(allowed.end(), {"position", "attenuation", "kc", "kl", "kq"});
            break;
        case LightType::directional:
            allowed.insert(allowed.end(), {"direction"});
            break;
        case LightType::spot:
            allowed.insert(allowed.end(), {"position", "direction", "attenuation", "kc", "kl", "kq",
                                           "cutoff", "exponent"});
            break;
    }
    const MapReader map(node, file, fmt::format("{} light", nameOf(light.type)), allowed);
    if (light.type != LightType::directional)
        light.position = readVec3(map.require("position"), file);
    if (light.type != LightType::point) light.direction = readVec3(map.require("direction"), file);
    if (map.has("intensity")) light.intensity = readRgb(map.get("intensity"), file);
    if (map.has("attenuation"))
        light.attenuation = readEnum<AttenuationMode>(map.get("attenuation"), file);
    // kc, kl, kq describe the light even while another mode is chosen (a class flips modes
    // with --set lights.0.attenuation=...); only polynomial uses them.
    if (map.has("kc")) light.constant = readNumber(map.get("kc"), file);
    if (map.has("kl")) light.linear = readNumber(map.get("kl"), file);
    if (map.has("kq")) light.quadratic = readNumber(map.get("kq"), file);
    if (map.has("cutoff")) light.cutoffDegrees = readNumber(map.get("cutoff"), file);
    if (map.has("exponent")) light.spotExponent = readNumber(map.get("exponent"), file);
    if (light.type == LightType::spot && !map.has("cutoff"))
        fail(node, file, "a spot light needs 'cutoff' (degrees)");
    checkAt(map, light);
    if (light.type != LightType::point) light.direction = glm::normalize(light.direction);
    return light;
}

void readModelOptions(const YAML::Node& node, const Source& file, ModelOptions& options) {
    if (node["specular"]) options.specularModel = readEnum<SpecularModel>(node["specular"], file);
    if (const YAML::Node terms = node["terms"]) {
        if (!terms.IsSequence()) fail(terms, file, "terms must be a list, e.g. [ambient, diffuse]");
        options.ambient = options.diffuse = options.specular = false;
        for (const YAML::Node& t : terms) {
            const std::string name = readChoice(t, file, {"ambient", "diffuse", "specular"});
            if (name == "ambient") options.ambient = true;
            if (name == "diffuse") options.diffuse = true;
            if (name == "specular") options.specular = true;
        }
    }
}

DepthCue readDepthCue(const YAML::Node& node, const Source& file) {
    const MapReader map(node, file, "depth_cue", {"front", "back", "sf", "sb", "color", "radial"});
    DepthCue cue;
    cue.front = readNumber(map.require("front"), file);
    cue.back = readNumber(map.require("back"), file);
    if (map.has("sf")) cue.frontScale = readNumber(map.get("sf"), file);
    if (map.has("sb")) cue.backScale = readNumber(map.get("sb"), file);
    if (map.has("color")) cue.color = readRgb(map.get("color"), file);
    if (map.has("radial")) cue.radial = readBool(map.get("radial"), file);
    checkAt(map, cue);
    return cue;
}

}  // namespace illum::yaml
