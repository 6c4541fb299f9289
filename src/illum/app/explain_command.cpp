#include "illum/app/explain_command.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "illum/app/exit_codes.h"
#include "illum/app/scene_loading.h"
#include "illum/io/breakdown_json.h"
#include "illum/io/model_yaml.h"
#include "illum/render/explain.h"
#include "illum/shading/optics.h"

namespace illum::app {

CLI::App* addExplainCommand(CLI::App& app, ExplainFlags& f) {
    CLI::App* cmd = app.add_subcommand(
        "explain",
        "Explain one pixel: the object hit, N, L, V, R, H, f_att and every term per channel,\n"
        "written as the lecture writes it with the numbers substituted.\n"
        "Examples:\n"
        "  illum explain --pixel 1256,836                 # the n = 27, ks = 0.5 highlight of the "
        "grid\n"
        "  illum explain examples/lecture/depth-cue.yaml --pixel 400,225 --json");
    addSceneFlags(*cmd, f.scene);
    cmd->add_option("--pixel", f.pixel, "Pixel X,Y (x from the left, y from the top)")->required();
    cmd->add_flag("--json", f.json, "Print JSON instead of text");
    return cmd;
}

namespace {

// Four decimals, trailing zeros dropped ("0.45", "1", "0.7071"); tiny or huge values in
// scientific notation.
std::string num(double v) {
    if (v == 0.0) return "0";
    if (std::isinf(v)) return "inf";
    const double a = std::fabs(v);
    if (a < 1e-3 || a >= 1e5) return fmt::format("{:.4g}", v);
    std::string s = fmt::format("{:.4f}", v);
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s == "-0" ? "0" : s;
}

// A number as a factor in a formula: negatives in parentheses, "(−40)".
std::string factor(double v) { return v < 0.0 ? "(" + num(v) + ")" : num(v); }

std::string vec(const Vec3& v) { return fmt::format("({}, {}, {})", num(v.x), num(v.y), num(v.z)); }

const char* kChannel[3] = {"R", "G", "B"};

const char* objectType(ObjectType t) {
    switch (t) {
        case ObjectType::sphere:
            return "sphere";
        case ObjectType::plane:
            return "plane";
        case ObjectType::box:
            return "box";
    }
    return "object";
}

// "f_att = <formula> = <numbers> = <value>" for one light.
std::string attenuationLine(const Light& light, const LightTerms& t) {
    if (light.type == LightType::directional) return "f_att = 1 (a directional light)";
    const double d = t.distance;
    std::string s;
    switch (light.attenuation) {
        case AttenuationMode::none:
            s = "f_att = 1 (attenuation none)";
            break;
        case AttenuationMode::linear:
            s = fmt::format("f_att = 1/d = 1/{}", num(d));
            break;
        case AttenuationMode::quadratic:
            s = fmt::format("f_att = 1/d² = 1/{}²", num(d));
            break;
        case AttenuationMode::polynomial:
            s = fmt::format(
                "f_att = min(1, 1/(kc + kl·d + kq·d²)) = min(1, 1/({} + {}·{} + {}·{}²))",
                num(light.constant), num(light.linear), num(d), num(light.quadratic), num(d));
            break;
    }
    if (light.type == LightType::spot)
        s += fmt::format(" · spot {} (max(−L·S, 0)^{}, cut-off {}°)", num(t.spot),
                         num(light.spotExponent), num(light.cutoffDegrees));
    return s + " = " + num(t.attenuation);
}

void printText(const SceneDescription& d, const PixelExplanation& e) {
    fmt::print("pixel ({}, {}) of {}x{}: centre ray from {} along {}\n", e.x, e.y, d.output.width,
               d.output.height, vec(e.ray.origin), vec(e.ray.direction));
    if (!e.hit) {
        if (d.depthCue)
            fmt::print(
                "no hit: the ray leaves the scene; with depth cueing it gets the "
                "atmosphere's colour Idc = {}\n",
                vec(d.depthCue->color));
        else
            fmt::print("no hit: the ray leaves the scene and gets the background {}\n",
                       vec(d.background));
        fmt::print("final (linear, as rendered) = {}\n", vec(e.final));
        fmt::print("8-bit ({}) = ({}, {}, {})\n",
                   d.output.encoding == Encoding::srgb ? "srgb" : "linear", e.final8[0],
                   e.final8[1], e.final8[2]);
        return;
    }
    const ObjectDescription& o = d.objects[e.object];
    const Material& m = d.materials[e.material];
    fmt::print("hit: object {} ({}, {}:{}), material '{}', at distance t = {}\n", e.object,
               objectType(o.type), o.where.line, o.where.column, d.materialNames[e.material],
               num(e.distance));
    fmt::print("  P = {}   N = {}   V = {}\n", vec(e.surface.position), vec(e.surface.normal),
               vec(e.breakdown.toViewer));
    fmt::print("ambient = ka·Ia·Od{}\n", d.model.ambient ? "" : "   (off: model.terms)");
    for (int c = 0; c < 3; ++c)
        fmt::print("  ambient_{} = {}·{}·{} = {}\n", kChannel[c], num(m.ambient[c]),
                   num(d.ambient[c]), num(m.diffuseColor[c]), num(e.breakdown.ambient[c]));
    const bool blinn = d.model.specularModel == SpecularModel::blinn;
    for (std::size_t i = 0; i < d.lights.size(); ++i) {
        const Light& light = d.lights[i];
        const LightTerms& t = e.lights[i];
        if (light.type == LightType::directional)
            fmt::print("light {} ({}, travelling along {}):\n", i + 1,
                       yaml::lightTypeName(light.type), vec(light.direction));
        else
            fmt::print("light {} ({} at {}, attenuation {}):\n", i + 1,
                       yaml::lightTypeName(light.type), vec(light.position),
                       yaml::attenuationName(light.attenuation));
        fmt::print("  L = {}   d = {}\n", vec(t.toLight), num(t.distance));
        fmt::print("  {}\n", attenuationLine(light, t));
        fmt::print("  R = 2N(N·L) − L = {}   H = (L + V)/|L + V| = {}\n", vec(t.reflected),
                   vec(t.halfway));
        fmt::print("  N·L = {}   R·V = {}   N·H = {}\n", num(t.nDotL), num(t.rDotV), num(t.nDotH));
        const double vis = e.visibility[i];
        if (d.shadows)
            fmt::print("  shadow ray: {}\n", vis > 0.0 ? "the light is visible (×1)"
                                                       : "blocked, the light is hidden (×0)");
        if (t.nDotL <= 0.0) {
            fmt::print(
                "  N·L ≤ 0: the light is behind the surface, no diffuse and no specular "
                "term\n");
            continue;
        }
        const std::string shadowFactor = d.shadows ? fmt::format("{}·", num(vis)) : "";
        const char* visName = d.shadows ? "vis·" : "";
        for (int c = 0; c < 3; ++c)
            fmt::print("  diffuse_{} = f_att·Ip·{}kd·Od·(N·L) = {}·{}·{}{}·{}·{} = {}{}\n",
                       kChannel[c], visName, num(t.attenuation), num(light.intensity[c]),
                       shadowFactor, num(m.diffuse[c]), num(m.diffuseColor[c]), num(t.nDotL),
                       num(t.diffuse[c]), d.model.diffuse ? "" : "   (off: model.terms)");
        const double cosAlpha = std::max(blinn ? t.nDotH : t.rDotV, 0.0);
        for (int c = 0; c < 3; ++c)
            fmt::print(
                "  specular_{} = f_att·Ip·{}ks·Os·max({}, 0)^n = {}·{}·{}{}·{}·{}^{} = {}{}\n",
                kChannel[c], visName, blinn ? "N·H" : "R·V", num(t.attenuation),
                num(light.intensity[c]), shadowFactor, num(m.specular[c]), num(m.specularColor[c]),
                num(cosAlpha), num(m.shininess[c]), num(t.specular[c]),
                d.model.specular ? "" : "   (off: model.terms)");
    }
    fmt::print("I = ambient + Σ(diffuse + specular) = {}\n", vec(e.breakdown.total));
    if (!e.secondary) {
        fmt::print("reflected = 0, transmitted = 0 (no secondary rays: {})\n",
                   d.maxDepth < 1 ? "model.max_depth is 0" : "the material has no kr or kt");
    } else {
        const Rgb weight = secondaryWeights(m, e.totalInternalReflection).reflected;
        fmt::print("reflected (ray of depth 1 along {}): {}·I(reflected) = {}{}\n",
                   vec(e.reflectedDirection), e.totalInternalReflection ? "(kr + kt)" : "kr",
                   vec(e.reflected), weight == Rgb(0.0) ? "   (kr = 0: not traced)" : "");
        if (m.transmission == Rgb(0.0)) {
            fmt::print("transmitted = 0 (kt = 0)\n");
        } else if (e.totalInternalReflection) {
            fmt::print(
                "transmitted = 0: total internal reflection ({} the object, η = ηi/ηr = {}: "
                "1 − η²(1 − c²) < 0), kt goes to the reflected ray\n",
                e.entering ? "entering" : "leaving", num(e.eta));
        } else {
            fmt::print(
                "transmitted (ray of depth 1, {} the object, η = ηi/ηr = {}, T = ηD + (ηc − "
                "sqrt(1 − η²(1 − c²)))N = {}): kt·Tc·I(transmitted) = {}\n",
                e.entering ? "entering" : "leaving", num(e.eta), vec(e.transmittedDirection),
                vec(e.transmitted));
        }
        fmt::print("I = local + reflected + transmitted = {}\n", vec(e.composite));
    }
    if (d.depthCue && e.depth && e.depthCueScale) {
        const DepthCue& cue = *d.depthCue;
        const double depth = *e.depth;
        const double s0 = *e.depthCueScale;
        fmt::print("depth cue: depth {} = {}", cue.radial ? "|P − eye|" : "along the view axis",
                   num(depth));
        if (depth <= cue.front)
            fmt::print(" ≤ front {}: s0 = sf = {}\n", num(cue.front), num(s0));
        else if (depth >= cue.back)
            fmt::print(" ≥ back {}: s0 = sb = {}\n", num(cue.back), num(s0));
        else
            fmt::print(
                ", s0 = sb + (z0 − zb)(sf − sb)/(zf − zb) = {} + ({} − {})({} − {})/({} − "
                "{}) = {}\n",
                num(cue.backScale), factor(-depth), factor(-cue.back), factor(cue.frontScale),
                factor(cue.backScale), factor(-cue.front), factor(-cue.back), num(s0));
        for (int c = 0; c < 3; ++c)
            fmt::print("  I'_{} = s0·I + (1 − s0)·Idc = {}·{} + {}·{} = {}\n", kChannel[c], num(s0),
                       num(e.breakdown.total[c]), num(1.0 - s0), num(cue.color[c]),
                       num(e.afterDepthCue[c]));
    }
    fmt::print("final (linear, as rendered) = {}\n", vec(e.final));
    fmt::print("8-bit ({}) = ({}, {}, {})\n",
               d.output.encoding == Encoding::srgb ? "srgb" : "linear", e.final8[0], e.final8[1],
               e.final8[2]);
}

nlohmann::json toJsonExplanation(const SceneDescription& d, const PixelExplanation& e) {
    nlohmann::json j;
    j["pixel"] = {e.x, e.y};
    j["size"] = {d.output.width, d.output.height};
    j["ray"] = {{"origin", toJson(e.ray.origin)}, {"direction", toJson(e.ray.direction)}};
    j["hit"] = e.hit;
    j["final"] = toJson(e.final);
    j["final_8bit"] = {e.final8[0], e.final8[1], e.final8[2]};
    j["encoding"] = d.output.encoding == Encoding::srgb ? "srgb" : "linear";
    if (!e.hit) {
        j["miss_color"] = toJson(d.depthCue ? d.depthCue->color : d.background);
        return j;
    }
    j["object"] = e.object;
    j["object_type"] = objectType(d.objects[e.object].type);
    j["material"] = d.materialNames[e.material];
    j["t"] = e.distance;
    j["point"] = toJson(e.surface.position);
    j["normal"] = toJson(e.surface.normal);
    j["V"] = toJson(e.breakdown.toViewer);
    j["ambient"] = toJson(e.breakdown.ambient);
    j["diffuse"] = toJson(e.breakdown.diffuse);
    j["specular"] = toJson(e.breakdown.specular);
    j["reflected"] = toJson(e.reflected);
    j["transmitted"] = toJson(e.transmitted);
    j["local"] = toJson(e.breakdown.total);
    j["I"] = toJson(e.composite);
    if (e.secondary)
        j["secondary"] = {{"reflected_direction", toJson(e.reflectedDirection)},
                          {"transmitted_direction", toJson(e.transmittedDirection)},
                          {"eta", e.eta},
                          {"entering", e.entering},
                          {"total_internal_reflection", e.totalInternalReflection},
                          {"depth", 1}};
    j["lights"] = nlohmann::json::array();
    for (std::size_t i = 0; i < e.lights.size(); ++i) {
        nlohmann::json l = toJson(e.lights[i]);
        l["visibility"] = e.visibility[i];
        l["type"] = yaml::lightTypeName(d.lights[i].type);
        j["lights"].push_back(l);
    }
    if (e.depth && e.depthCueScale)
        j["depth_cue"] = {
            {"depth", *e.depth}, {"s0", *e.depthCueScale}, {"I'", toJson(e.afterDepthCue)}};
    else
        j["depth_cue"] = nullptr;
    return j;
}

bool parsePixel(const std::string& text, int& x, int& y) {
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos) return false;
    const auto parse = [](std::string_view s, int& out) {
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
        return ec == std::errc() && end == s.data() + s.size();
    };
    const std::string_view all(text);
    return parse(all.substr(0, comma), x) && parse(all.substr(comma + 1), y);
}

}  // namespace

int runExplain(const ExplainFlags& f) {
    int x = 0, y = 0;
    if (!parsePixel(f.pixel, x, y)) {
        fmt::print(stderr, "illum explain: error: --pixel: expected X,Y, got '{}'\n", f.pixel);
        return kExitUsage;
    }
    int exitCode = kExitOk;
    std::optional<SceneDescription> description = loadScene(f.scene, "explain", exitCode);
    if (!description) return exitCode;
    const int width = description->output.width;
    const int height = description->output.height;
    if (x < 0 || y < 0 || x >= width || y >= height) {
        fmt::print(stderr, "illum explain: error: --pixel: ({}, {}) is outside the {}x{} image\n",
                   x, y, width, height);
        return kExitUsage;
    }
    try {
        const Scene scene(std::move(*description));
        const PixelExplanation e = explainPixel(scene, x, y);
        if (f.json) {
            fmt::print("{}\n", toJsonExplanation(scene.description(), e).dump(2));
        } else {
            printText(scene.description(), e);
        }
    } catch (const Error& e) {
        fmt::print(stderr, "illum explain: {}\n", e.what());
        return kExitBadInput;
    }
    return kExitOk;
}

}  // namespace illum::app
