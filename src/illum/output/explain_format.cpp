// SPDX-License-Identifier: Apache-2.0
#include "illum/output/explain_format.h"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "illum/output/breakdown_json.h"
#include "illum/shading/optics.h"

namespace illum {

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
std::string factor(double v) { return v < 0.0 ? fmt::format("({})", num(v)) : num(v); }

std::string vec(const Vec3& v) { return fmt::format("({}, {}, {})", num(v.x), num(v.y), num(v.z)); }

const char* kChannel[3] = {"R", "G", "B"};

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

// The closing lines: the renderer's linear value and its 8-bit code in the scene's encoding.
std::string finalLines(const SceneDescription& d, const PixelExplanation& e) {
    return fmt::format("final (linear, as rendered) = {}\n8-bit ({}) = ({}, {}, {})\n",
                       vec(e.final), nameOf(d.output.encoding), e.final8[0], e.final8[1],
                       e.final8[2]);
}

void printSecondary(std::string& out, const SceneDescription& d, const PixelExplanation& e,
                    const Material& m);

void printText(std::string& out, const SceneDescription& d, const PixelExplanation& e) {
    out += fmt::format("pixel ({}, {}) of {}x{}: centre ray from {} along {}\n", e.x, e.y, e.width,
                       e.height, vec(e.ray.origin), vec(e.ray.direction));
    if (!e.hit) {
        if (d.depthCue)
            out += fmt::format(
                "no hit: the ray leaves the scene; with depth cueing it gets the "
                "atmosphere's colour Idc = {}\n",
                vec(d.depthCue->color));
        else
            out += fmt::format("no hit: the ray leaves the scene and gets the background {}\n",
                               vec(d.background));
        out += finalLines(d, e);
        return;
    }
    const ObjectDescription& o = d.objects[e.object];
    const Material& m = d.materials[e.material];
    out += fmt::format("hit: object {} ({}, {}:{}), material '{}', at distance t = {}\n", e.object,
                       nameOf(o.type), o.where.line, o.where.column, d.materialNames[e.material],
                       num(e.distance));
    if (e.isMesh) {
        out += fmt::format("  mesh triangle, {} shading, barycentric weights ({}, {}, {})\n",
                           std::string(nameOf(e.shading)), num(e.barycentric[0]),
                           num(e.barycentric[1]), num(e.barycentric[2]));
        if (e.shading == ShadingMode::flat)
            out += fmt::format(
                "  flat: the face is shaded once, at its centroid, with its face normal\n");
        if (e.shading == ShadingMode::phong)
            out += fmt::format("  phong: N interpolated from the vertex normals\n");
    }
    out += fmt::format("  P = {}   N = {}   V = {}\n", vec(e.surface.position),
                       vec(e.surface.normal), vec(e.breakdown.toViewer));
    const SurfaceFactors& f = e.factors;
    const bool mapped = f.ambient != Rgb(1.0) || f.diffuse != Rgb(1.0) || f.specular != Rgb(1.0);
    if (e.isMesh && e.shading == ShadingMode::gouraud) {
        out += fmt::format(
            "gouraud: the model was evaluated at the triangle's three vertices (once per frame) "
            "and the terms are interpolated with the weights above:\n");
        out +=
            fmt::format("  ambient = {}   diffuse = {}   specular = {}\n", vec(e.breakdown.ambient),
                        vec(e.breakdown.diffuse), vec(e.breakdown.specular));
        if (mapped)
            out +=
                fmt::format("  (material maps applied: ambient ×{}, diffuse ×{}, specular ×{})\n",
                            vec(f.ambient), vec(f.diffuse), vec(f.specular));
        if (e.breakdown.emission != Rgb(0.0))
            out += fmt::format("emission Ke = {}\n", vec(e.breakdown.emission));
        out += fmt::format("I = ambient + diffuse + specular{} = {}\n",
                           e.breakdown.emission != Rgb(0.0) ? " + Ke" : "", vec(e.breakdown.total));
        printSecondary(out, d, e, m);
        return;
    }
    out += fmt::format("ambient = ka·Ia·Od{}\n", d.model.ambient ? "" : "   (off: model.terms)");
    for (int c = 0; c < 3; ++c)
        out += fmt::format("  ambient_{} = {}·{}·{} = {}\n", kChannel[c], num(m.ambient[c]),
                           num(d.ambient[c]), num(m.diffuseColor[c]), num(e.breakdown.ambient[c]));
    const bool blinn = d.model.specularModel == SpecularModel::blinn;
    for (std::size_t i = 0; i < d.lights.size(); ++i) {
        const Light& light = d.lights[i];
        const LightTerms& t = e.lights[i];
        if (light.type == LightType::directional)
            out += fmt::format("light {} ({}, travelling along {}):\n", i + 1,
                               std::string(nameOf(light.type)), vec(light.direction));
        else
            out += fmt::format("light {} ({} at {}, attenuation {}):\n", i + 1,
                               std::string(nameOf(light.type)), vec(light.position),
                               std::string(nameOf(light.attenuation)));
        out += fmt::format("  L = {}   d = {}\n", vec(t.toLight), num(t.distance));
        out += fmt::format("  {}\n", attenuationLine(light, t));
        out += fmt::format("  R = 2N(N·L) − L = {}   H = (L + V)/|L + V| = {}\n", vec(t.reflected),
                           vec(t.halfway));
        out += fmt::format("  N·L = {}   R·V = {}   N·H = {}\n", num(t.nDotL), num(t.rDotV),
                           num(t.nDotH));
        const Rgb& visRgb = e.visibility[i];
        const bool grey = visRgb.r == visRgb.g && visRgb.g == visRgb.b;
        const double vis = visRgb.r;
        if (d.shadows) {
            if (visRgb == Rgb(1.0))
                out += fmt::format("  shadow ray: the light is visible (×1)\n");
            else if (visRgb == Rgb(0.0))
                out += fmt::format("  shadow ray: blocked, the light is hidden (×0)\n");
            else
                out += fmt::format(
                    "  shadow ray: through transparent surfaces, kt·Tc on the way: ×{}\n",
                    grey ? num(vis) : vec(visRgb));
        }
        if (t.nDotL <= 0.0) {
            out += fmt::format(
                "  N·L ≤ 0: the light is behind the surface, no diffuse and no specular "
                "term\n");
            continue;
        }
        std::string shadowFactor;
        if (d.shadows) shadowFactor = fmt::format("{}·", num(vis));
        const char* visName = d.shadows ? "vis·" : "";
        for (int c = 0; c < 3; ++c)
            out += fmt::format("  diffuse_{} = f_att·Ip·{}kd·Od·(N·L) = {}·{}·{}{}·{}·{} = {}{}\n",
                               kChannel[c], visName, num(t.attenuation), num(light.intensity[c]),
                               d.shadows ? fmt::format("{}·", num(visRgb[c])) : shadowFactor,
                               num(m.diffuse[c]), num(m.diffuseColor[c]), num(t.nDotL),
                               num(t.diffuse[c]), d.model.diffuse ? "" : "   (off: model.terms)");
        const double cosAlpha = std::max(blinn ? t.nDotH : t.rDotV, 0.0);
        for (int c = 0; c < 3; ++c)
            out += fmt::format(
                "  specular_{} = f_att·Ip·{}ks·Os·max({}, 0)^n = {}·{}·{}{}·{}·{}^{} = {}{}\n",
                kChannel[c], visName, blinn ? "N·H" : "R·V", num(t.attenuation),
                num(light.intensity[c]),
                d.shadows ? fmt::format("{}·", num(visRgb[c])) : shadowFactor,
                m.specularWeight == SpecularWeight::schlick
                    ? fmt::format("W({})", num(m.specular[c]))
                    : num(m.specular[c]),
                num(m.specularColor[c]), num(cosAlpha), num(m.shininess[c]), num(t.specular[c]),
                d.model.specular ? "" : "   (off: model.terms)");
    }
    if (m.specularWeight == SpecularWeight::schlick)
        out += fmt::format(
            "  (specular_weight schlick: W(ks) = ks + (1 − ks)(1 − N·L)^5 replaces ks)\n");
    if (mapped)
        out += fmt::format(
            "material maps at uv: ambient ×{}, diffuse ×{}, specular ×{} (applied to the terms "
            "above): ambient {} diffuse {} specular {}\n",
            vec(f.ambient), vec(f.diffuse), vec(f.specular), vec(e.breakdown.ambient),
            vec(e.breakdown.diffuse), vec(e.breakdown.specular));
    if (e.breakdown.emission != Rgb(0.0))
        out += fmt::format("emission Ke = {}\n", vec(e.breakdown.emission));
    out += fmt::format("I = ambient + Σ(diffuse + specular){} = {}\n",
                       e.breakdown.emission != Rgb(0.0) ? " + Ke" : "", vec(e.breakdown.total));
    printSecondary(out, d, e, m);
}

void printSecondary(std::string& out, const SceneDescription& d, const PixelExplanation& e,
                    const Material& m) {
    if (!e.secondary) {
        out +=
            fmt::format("reflected = 0, transmitted = 0 (no secondary rays: {})\n",
                        d.maxDepth < 1 ? "model.max_depth is 0" : "the material has no kr or kt");
    } else {
        const bool schlick = m.fresnel == FresnelMode::schlick;
        const Rgb weight =
            secondaryWeights(m, e.totalInternalReflection, schlick ? 1.0 : 0.0).reflected;
        out += fmt::format("reflected (ray of depth 1 along {}): {}·I(reflected) = {}{}\n",
                           vec(e.reflectedDirection),
                           e.totalInternalReflection ? "(kr + kt)"
                           : schlick                 ? "(kr + kt)·F(θ) [fresnel: schlick]"
                                                     : "kr",
                           vec(e.reflected), weight == Rgb(0.0) ? "   (kr = 0: not traced)" : "");
        if (m.transmission == Rgb(0.0)) {
            out += fmt::format("transmitted = 0 (kt = 0)\n");
        } else if (e.totalInternalReflection) {
            out += fmt::format(
                "transmitted = 0: total internal reflection ({} the object, η = ηi/ηr = {}: "
                "1 − η²(1 − c²) < 0), kt goes to the reflected ray\n",
                e.entering ? "entering" : "leaving", num(e.eta));
        } else {
            out += fmt::format(
                "transmitted (ray of depth 1, {} the object, η = ηi/ηr = {}, T = ηD + (ηc − "
                "sqrt(1 − η²(1 − c²)))N = {}): {}·I(transmitted) = {}\n",
                e.entering ? "entering" : "leaving", num(e.eta), vec(e.transmittedDirection),
                m.fresnel == FresnelMode::schlick ? "kt·(1 − F(θ))·Tc" : "kt·Tc",
                vec(e.transmitted));
        }
        out += fmt::format("I = local + reflected + transmitted = {}\n", vec(e.composite));
    }
    if (e.factors.opacity < 1.0)
        out += fmt::format("dissolve d = {}: I = d·I + (1 − d)·I(behind) with I(behind) = {}: {}\n",
                           num(e.factors.opacity), vec(e.behind), vec(e.composite));
    if (d.depthCue && e.depth && e.depthCueScale) {
        const DepthCue& cue = *d.depthCue;
        const double depth = *e.depth;
        const double s0 = *e.depthCueScale;
        out += fmt::format("depth cue: depth {} = {}",
                           cue.radial ? "|P − eye|" : "along the view axis", num(depth));
        if (depth <= cue.front)
            out += fmt::format(" ≤ front {}: s0 = sf = {}\n", num(cue.front), num(s0));
        else if (depth >= cue.back)
            out += fmt::format(" ≥ back {}: s0 = sb = {}\n", num(cue.back), num(s0));
        else
            out += fmt::format(
                ", s0 = sb + (z0 − zb)(sf − sb)/(zf − zb) = {} + ({} − {})({} − {})/({} − "
                "{}) = {}\n",
                num(cue.backScale), factor(-depth), factor(-cue.back), factor(cue.frontScale),
                factor(cue.backScale), factor(-cue.front), factor(-cue.back), num(s0));
        for (int c = 0; c < 3; ++c)
            out += fmt::format("  I'_{} = s0·I + (1 − s0)·Idc = {}·{} + {}·{} = {}\n", kChannel[c],
                               num(s0), num(e.composite[c]), num(1.0 - s0), num(cue.color[c]),
                               num(e.afterDepthCue[c]));
    }
    out += finalLines(d, e);
}

}  // namespace

nlohmann::json explanationJson(const SceneDescription& d, const PixelExplanation& e) {
    nlohmann::json j;
    j["pixel"] = {e.x, e.y};
    j["size"] = {e.width, e.height};
    j["ray"] = {{"origin", toJson(e.ray.origin)}, {"direction", toJson(e.ray.direction)}};
    j["hit"] = e.hit;
    j["final"] = toJson(e.final);
    j["final_8bit"] = {e.final8[0], e.final8[1], e.final8[2]};
    j["encoding"] = std::string(nameOf(d.output.encoding));
    if (!e.hit) {
        j["miss_color"] = toJson(d.depthCue ? d.depthCue->color : d.background);
        return j;
    }
    j["object"] = e.object;
    j["object_type"] = std::string(nameOf(d.objects[e.object].type));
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
    j["emission"] = toJson(e.breakdown.emission);
    j["local"] = toJson(e.breakdown.total);
    if (e.isMesh) {
        j["shading"] = std::string(nameOf(e.shading));
        j["barycentric"] = {e.barycentric[0], e.barycentric[1], e.barycentric[2]};
    }
    j["maps"] = {{"ambient", toJson(e.factors.ambient)},
                 {"diffuse", toJson(e.factors.diffuse)},
                 {"specular", toJson(e.factors.specular)}};
    j["opacity"] = e.factors.opacity;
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
        const Rgb& vis = e.visibility[i];
        l["visibility"] = vis.r == vis.g && vis.g == vis.b ? nlohmann::json(vis.r) : toJson(vis);
        l["type"] = std::string(nameOf(d.lights[i].type));
        j["lights"].push_back(l);
    }
    if (e.depth && e.depthCueScale)
        j["depth_cue"] = {
            {"depth", *e.depth}, {"s0", *e.depthCueScale}, {"I'", toJson(e.afterDepthCue)}};
    else
        j["depth_cue"] = nullptr;
    return j;
}

std::string explanationText(const SceneDescription& d, const PixelExplanation& e) {
    std::string out;
    printText(out, d, e);
    return out;
}

}  // namespace illum
