// SPDX-License-Identifier: Apache-2.0
// MTL libraries (readMtlString, obj_reader.h): read by tinyobjloader, mapped here onto the
// lecture's model (docs/obj-mtl.md), with a warning at its line for what illum does not
// support or only approximates.

#include <algorithm>
#include <charconv>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include "illum/io/obj_reader.h"
#include "illum/util/file_text.h"

namespace illum {

namespace {

struct MtlLine {
    int line = 0;
    std::string key;
};

// Which keys each material of an MTL file sets, with their lines (tinyobjloader keeps no
// positions, and its defaults do not tell "absent" from "zero").
struct MtlScan {
    std::vector<MtlLine> stray;                     ///< keys before the first newmtl
    std::vector<std::vector<MtlLine>> perMaterial;  ///< by newmtl, in order (as tinyobjloader)
    std::vector<int> newmtlLines;                   ///< each newmtl's line
};

MtlScan scanMtl(const std::string& text) {
    MtlScan scan;
    std::istringstream in(text);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::istringstream words(line);
        std::string key;
        if (!(words >> key) || key[0] == '#') continue;
        if (key == "newmtl") {
            scan.newmtlLines.push_back(number);
            scan.perMaterial.emplace_back();
            continue;
        }
        (scan.perMaterial.empty() ? scan.stray : scan.perMaterial.back()).push_back({number, key});
    }
    return scan;
}

// tinyobjloader reads floats; the double the file wrote (0.4, not 0.4000000059604645).
double exact(tinyobj::real_t f) {
    const std::string text = fmt::format("{}", f);
    double d = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), d);
    return d;
}

Rgb rgbOf(const tinyobj::real_t* c) { return {exact(c[0]), exact(c[1]), exact(c[2])}; }

const std::set<std::string>& supportedMtlKeys() {
    static const std::set<std::string> keys = {"Ka",     "Kd",     "Ks",     "Ke",   "Ns",
                                               "Ni",     "d",      "Tr",     "Tf",   "illum",
                                               "map_Ka", "map_Kd", "map_Ks", "map_d"};
    return keys;
}

// One material's keys, with their lines, and where its warnings go.
struct MtlKeys {
    const std::vector<MtlLine>& lines;
    const std::string& name;  ///< the library, for the warnings
    std::vector<Warning>& warnings;

    int lineOf(const char* key) const {
        for (const MtlLine& l : lines)
            if (l.key == key) return l.line;
        return 0;
    }
    bool has(const char* key) const { return lineOf(key) > 0; }
    void warn(int line, std::string message) const {
        warnings.push_back({SourceLocation{name, line, 0}, std::move(message)});
    }
};

// The transparency the file asks for (d, or Tr as 1 − d).
struct Dissolve {
    double d = 1.0;
    bool transparent = false;
};

// The lecture's coefficients times the colours: MTL's Kd is kd·Od. We keep the colour in Od
// and Os with kd = 1, ks = 1, ka = 1 (× Ka/Kd, below) so that the product is exactly the
// file's value.
Material lectureMaterial(const tinyobj::material_t& t, const MtlKeys& keys) {
    Material m;
    const Rgb kd = keys.has("Kd") ? rgbOf(t.diffuse) : Rgb(0.8);
    const Rgb ks = keys.has("Ks") ? rgbOf(t.specular) : Rgb(0.0);
    m.diffuse = Rgb(1.0);
    m.diffuseColor = kd;
    // Ka is ka·Od: with Od = Kd, ka = Ka/Kd per channel (Ka where Kd is 0, Od then 1).
    const Rgb ka = keys.has("Ka") ? rgbOf(t.ambient) : kd;
    m.ambient = Rgb(kd.r > 0 ? ka.r / kd.r : ka.r, kd.g > 0 ? ka.g / kd.g : ka.g,
                    kd.b > 0 ? ka.b / kd.b : ka.b);
    if (kd.r == 0 || kd.g == 0 || kd.b == 0) {
        // Od of 0 would also zero the ambient channel: keep ka·Od = Ka there.
        for (int c = 0; c < 3; ++c)
            if (kd[c] == 0) m.ambient[c] = 0.0;
    }
    m.specular = Rgb(1.0);
    m.specularColor = ks;
    m.shininess = Rgb(keys.has("Ns") ? std::max(exact(t.shininess), 0.0) : 10.0);
    if (keys.has("Ke")) m.emission = glm::max(rgbOf(t.emission), Rgb(0.0));
    if (keys.has("Ni")) m.ior = t.ior > 0 ? exact(t.ior) : 1.0;
    return m;
}

// The illumination model `model` (MTL's illum 0-10) on top of the lecture's material (whose
// Od and Os hold Kd and Ks).
void applyIllumModel(int model, const tinyobj::material_t& t, const Dissolve& dissolve,
                     const MtlKeys& keys, Material& m) {
    const Rgb kd = m.diffuseColor;
    const Rgb ks = m.specularColor;
    const Rgb tf = keys.has("Tf") ? glm::max(rgbOf(t.transmittance), Rgb(0.0)) : Rgb(1.0);
    const int illumLine = keys.lineOf("illum");
    switch (model) {
        case 0:  // colour only: Kd, unlit
            m.emission = kd;
            m.ambient = m.diffuse = m.specular = Rgb(0.0);
            break;
        case 1:  // ambient + Lambert, no highlight
            m.specular = Rgb(0.0);
            break;
        case 2:  // + highlight (the scene's specular model; Blinn in an OBJ's own scene)
            break;
        case 3:  // + ray-traced reflection, weighted by Ks
        case 8:
            m.reflection = ks;
            if (model == 8)
                keys.warn(illumLine,
                          "illum 8 (reflection without ray tracing) is approximated "
                          "by illum 3 (ray-traced reflection)");
            break;
        case 5:  // + Fresnel reflection
            m.reflection = ks;
            m.fresnel = FresnelMode::schlick;
            break;
        case 4:  // glass: transparency without bending, ray-traced reflection
        case 9:
        case 6:  // refraction
        case 7:  // refraction with Fresnel
            m.reflection = ks;
            m.transmission = Rgb(dissolve.transparent ? 1.0 - dissolve.d : 0.0);
            m.transmissionColor = tf;
            if (model == 4 || model == 9) m.ior = 1.0;
            if (model == 7) m.fresnel = FresnelMode::schlick;
            if (model == 9)
                keys.warn(illumLine,
                          "illum 9 (glass without ray-traced reflection) is "
                          "approximated by illum 4 (glass, ray-traced reflection)");
            if (!dissolve.transparent)
                keys.warn(illumLine, fmt::format("illum {} asks for transparency but d is 1 (or "
                                                 "Tr 0): the material is opaque",
                                                 model));
            break;
        case 10:
            keys.warn(illumLine,
                      "illum 10 (shadows on invisible surfaces) is not supported; "
                      "shaded as illum 2");
            break;
        default:
            keys.warn(illumLine, fmt::format("illum {} is not a valid illumination model (0-10); "
                                             "shaded as illum 2",
                                             model));
            break;
    }
    // Dissolve outside glass: d·local + (1 − d)·what lies behind.
    if (dissolve.transparent && model != 4 && model != 6 && model != 7 && model != 9)
        m.opacity = dissolve.d;
}

// The texture `file` of map `key` into `map`, its resolved path into `path`; a file that
// cannot be read is a warning and no map.
void loadMap(const char* key, const std::string& file, const tinyobj::texture_option_t& option,
             const std::string& folder, const MtlKeys& keys, TextureMap& map, std::string& path) {
    if (file.empty()) return;
    const int line = keys.lineOf(key);
    path = resolveFilePath(folder, file);
    try {
        map.texture = loadTexture(path);
    } catch (const Error& e) {
        keys.warn(line,
                  fmt::format("{} '{}' cannot be read ({}); ignored", key, path, e.message()));
        path.clear();
        return;
    }
    map.scale[0] = static_cast<float>(option.scale[0]);
    map.scale[1] = static_cast<float>(option.scale[1]);
    map.offset[0] = static_cast<float>(option.origin_offset[0]);
    map.offset[1] = static_cast<float>(option.origin_offset[1]);
    map.clamp = option.clamp;
}

ObjMaterial objMaterial(const tinyobj::material_t& t, int newmtlLine, const std::string& folder,
                        const MtlKeys& keys) {
    ObjMaterial out;
    out.name = t.name;
    out.where = {keys.name, newmtlLine, 0};
    for (const MtlLine& l : keys.lines) {
        if (!supportedMtlKeys().count(l.key))
            keys.warn(l.line, fmt::format("'{}' is not supported by illum; ignored", l.key));
    }
    out.material = lectureMaterial(t, keys);
    // tinyobjloader folds Tr into dissolve as 1 − Tr.
    Dissolve dissolve;
    dissolve.d = std::clamp(exact(t.dissolve), 0.0, 1.0);
    dissolve.transparent = (keys.has("d") || keys.has("Tr")) && dissolve.d < 1.0;
    const int model = keys.has("illum") ? t.illum : 2;
    applyIllumModel(model, t, dissolve, keys, out.material);

    loadMap("map_Ka", t.ambient_texname, t.ambient_texopt, folder, keys, out.maps.ambient,
            out.mapPaths[0]);
    loadMap("map_Kd", t.diffuse_texname, t.diffuse_texopt, folder, keys, out.maps.diffuse,
            out.mapPaths[1]);
    loadMap("map_Ks", t.specular_texname, t.specular_texopt, folder, keys, out.maps.specular,
            out.mapPaths[2]);
    loadMap("map_d", t.alpha_texname, t.alpha_texopt, folder, keys, out.maps.opacity,
            out.mapPaths[3]);
    if (model == 0) {  // the colour is Kd·map_Kd
        out.maps.emission = out.maps.diffuse;
        out.mapPaths[4] = out.mapPaths[1];
    }
    return out;
}

}  // namespace

void readMtlString(const std::string& text, const std::string& name, const std::string& folder,
                   std::vector<ObjMaterial>& materials, std::vector<Warning>& warnings) {
    std::map<std::string, int> index;
    std::vector<tinyobj::material_t> parsed;
    std::istringstream in(text);
    std::string warn, err;
    tinyobj::LoadMtl(&index, &parsed, &in, &warn, &err);
    if (!err.empty()) throw Error(SourceLocation{name, 0, 0}, err);
    (void)warn;  // tinyobjloader's own warnings duplicate ours, without lines
    const MtlScan scan = scanMtl(text);
    const std::size_t firstWarning = warnings.size();
    if (!scan.stray.empty())
        warnings.push_back({SourceLocation{name, scan.stray.front().line, 0},
                            "values before the first newmtl are ignored"});
    for (std::size_t i = 0; i < parsed.size() && i < scan.newmtlLines.size(); ++i) {
        const MtlKeys keys{scan.perMaterial[i], name, warnings};
        materials.push_back(objMaterial(parsed[i], scan.newmtlLines[i], folder, keys));
    }
    std::stable_sort(
        warnings.begin() + static_cast<std::ptrdiff_t>(firstWarning), warnings.end(),
        [](const Warning& a, const Warning& b) { return a.where.line < b.where.line; });
}

}  // namespace illum
