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

using i18n::Lang;

// "f_att = <formula> = <numbers> = <value>" for one light.
std::string attenuationLine(Lang lang, const Light& light, const LightTerms& t) {
    if (light.type == LightType::directional)
        return std::string(i18n::text(lang, "f_att = 1 (a directional light)"));
    const double d = t.distance;
    std::string s;
    switch (light.attenuation) {
        case AttenuationMode::none:
            s = i18n::text(lang, "f_att = 1 (attenuation none)");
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
        s += i18n::tr(lang, " · spot {0} (max(−L·S, 0)^{1}, cut-off {2}°)", num(t.spot),
                      num(light.spotExponent), num(light.cutoffDegrees));
    return s + " = " + num(t.attenuation);
}

// The closing lines: the renderer's linear value and its 8-bit code in the scene's encoding.
std::string finalLines(Lang lang, const SceneDescription& d, const PixelExplanation& e) {
    return i18n::tr(lang, "final (linear, as rendered) = {0}", vec(e.final)) + "\n" +
           i18n::tr(lang, "8-bit ({0}) = ({1}, {2}, {3})", nameOf(d.output.encoding), e.final8[0],
                    e.final8[1], e.final8[2]) +
           "\n";
}

// The names of the three terms, as the formulas below write them.
struct TermNames {
    std::string_view ambient, diffuse, specular;
};

TermNames termNames(Lang lang) {
    return {i18n::text(lang, "ambient"), i18n::text(lang, "diffuse"), i18n::text(lang, "specular")};
}

void printSecondary(std::string& out, Lang lang, const SceneDescription& d,
                    const PixelExplanation& e, const Material& m);

void printText(std::string& out, Lang lang, const SceneDescription& d, const PixelExplanation& e) {
    const TermNames w = termNames(lang);
    const std::string_view off = i18n::text(lang, "   (off: model.terms)");
    out += i18n::tr(lang, "pixel ({0}, {1}) of {2}x{3}: centre ray from {4} along {5}", e.x, e.y,
                    e.width, e.height, vec(e.ray.origin), vec(e.ray.direction)) +
           "\n";
    if (!e.hit) {
        if (d.depthCue)
            out += i18n::tr(lang,
                            "no hit: the ray leaves the scene; with depth cueing it gets the "
                            "atmosphere's colour Idc = {0}",
                            vec(d.depthCue->color)) +
                   "\n";
        else
            out += i18n::tr(lang, "no hit: the ray leaves the scene and gets the background {0}",
                            vec(d.background)) +
                   "\n";
        out += finalLines(lang, d, e);
        return;
    }
    const ObjectDescription& o = d.objects[e.object];
    const Material& m = d.materials[e.material];
    out += i18n::tr(lang, "hit: object {0} ({1}, {2}:{3}), material '{4}', at distance t = {5}",
                    e.object, nameOf(o.type), o.where.line, o.where.column,
                    d.materialNames[e.material], num(e.distance)) +
           "\n";
    if (e.isMesh) {
        out += i18n::tr(lang, "  mesh triangle, {0} shading, barycentric weights ({1}, {2}, {3})",
                        nameOf(e.shading), num(e.barycentric[0]), num(e.barycentric[1]),
                        num(e.barycentric[2])) +
               "\n";
        if (e.shading == ShadingMode::flat)
            out += fmt::format(
                "{}\n",
                i18n::text(
                    lang,
                    "  flat: the face is shaded once, at its centroid, with its face normal"));
        if (e.shading == ShadingMode::phong)
            out += fmt::format("{}\n",
                               i18n::text(lang, "  phong: N interpolated from the vertex normals"));
    }
    out += fmt::format("  P = {}   N = {}   V = {}\n", vec(e.surface.position),
                       vec(e.surface.normal), vec(e.breakdown.toViewer));
    const SurfaceFactors& f = e.factors;
    const bool mapped = f.ambient != Rgb(1.0) || f.diffuse != Rgb(1.0) || f.specular != Rgb(1.0);
    const bool emits = e.breakdown.emission != Rgb(0.0);
    if (e.isMesh && e.shading == ShadingMode::gouraud) {
        out += fmt::format("{}\n", i18n::text(lang,
                                              "gouraud: the model was evaluated at the triangle's "
                                              "three vertices (once per frame) and the terms are "
                                              "interpolated with the weights above:"));
        out +=
            fmt::format("  {} = {}   {} = {}   {} = {}\n", w.ambient, vec(e.breakdown.ambient),
                        w.diffuse, vec(e.breakdown.diffuse), w.specular, vec(e.breakdown.specular));
        if (mapped)
            out += i18n::tr(lang,
                            "  (material maps applied: ambient ×{0}, diffuse ×{1}, specular ×{2})",
                            vec(f.ambient), vec(f.diffuse), vec(f.specular)) +
                   "\n";
        if (emits) out += i18n::tr(lang, "emission Ke = {0}", vec(e.breakdown.emission)) + "\n";
        out += fmt::format("I = {} + {} + {}{} = {}\n", w.ambient, w.diffuse, w.specular,
                           emits ? " + Ke" : "", vec(e.breakdown.total));
        printSecondary(out, lang, d, e, m);
        return;
    }
    out += fmt::format("{} = ka·Ia·Od{}\n", w.ambient, d.model.ambient ? "" : off);
    for (int c = 0; c < 3; ++c)
        out += fmt::format("  {}_{} = {}·{}·{} = {}\n", w.ambient, kChannel[c], num(m.ambient[c]),
                           num(d.ambient[c]), num(m.diffuseColor[c]), num(e.breakdown.ambient[c]));
    const bool blinn = d.model.specularModel == SpecularModel::blinn;
    for (std::size_t i = 0; i < d.lights.size(); ++i) {
        const Light& light = d.lights[i];
        const LightTerms& t = e.lights[i];
        if (light.type == LightType::directional)
            out += i18n::tr(lang, "light {0} ({1}, travelling along {2}):", i + 1,
                            nameOf(light.type), vec(light.direction)) +
                   "\n";
        else
            out += i18n::tr(lang, "light {0} ({1} at {2}, attenuation {3}):", i + 1,
                            nameOf(light.type), vec(light.position), nameOf(light.attenuation)) +
                   "\n";
        out += fmt::format("  L = {}   d = {}\n", vec(t.toLight), num(t.distance));
        out += fmt::format("  {}\n", attenuationLine(lang, light, t));
        out += fmt::format("  R = 2N(N·L) − L = {}   H = (L + V)/|L + V| = {}\n", vec(t.reflected),
                           vec(t.halfway));
        out += fmt::format("  N·L = {}   R·V = {}   N·H = {}\n", num(t.nDotL), num(t.rDotV),
                           num(t.nDotH));
        const Rgb& visRgb = e.visibility[i];
        const bool grey = visRgb.r == visRgb.g && visRgb.g == visRgb.b;
        const double vis = visRgb.r;
        if (d.shadows) {
            if (visRgb == Rgb(1.0))
                out += fmt::format("{}\n",
                                   i18n::text(lang, "  shadow ray: the light is visible (×1)"));
            else if (visRgb == Rgb(0.0))
                out += fmt::format(
                    "{}\n", i18n::text(lang, "  shadow ray: blocked, the light is hidden (×0)"));
            else
                out += i18n::tr(lang,
                                "  shadow ray: through transparent surfaces, kt·Tc on the way: "
                                "×{0}",
                                grey ? num(vis) : vec(visRgb)) +
                       "\n";
        }
        if (t.nDotL <= 0.0) {
            out += fmt::format("{}\n", i18n::text(lang,
                                                  "  N·L ≤ 0: the light is behind the surface, no "
                                                  "diffuse and no specular term"));
            continue;
        }
        std::string shadowFactor;
        if (d.shadows) shadowFactor = fmt::format("{}·", num(vis));
        const char* visName = d.shadows ? "vis·" : "";
        for (int c = 0; c < 3; ++c)
            out += fmt::format("  {}_{} = f_att·Ip·{}kd·Od·(N·L) = {}·{}·{}{}·{}·{} = {}{}\n",
                               w.diffuse, kChannel[c], visName, num(t.attenuation),
                               num(light.intensity[c]),
                               d.shadows ? fmt::format("{}·", num(visRgb[c])) : shadowFactor,
                               num(m.diffuse[c]), num(m.diffuseColor[c]), num(t.nDotL),
                               num(t.diffuse[c]), d.model.diffuse ? "" : off);
        const double cosAlpha = std::max(blinn ? t.nDotH : t.rDotV, 0.0);
        for (int c = 0; c < 3; ++c)
            out += fmt::format(
                "  {}_{} = f_att·Ip·{}ks·Os·max({}, 0)^n = {}·{}·{}{}·{}·{}^{} = {}{}\n",
                w.specular, kChannel[c], visName, blinn ? "N·H" : "R·V", num(t.attenuation),
                num(light.intensity[c]),
                d.shadows ? fmt::format("{}·", num(visRgb[c])) : shadowFactor,
                m.specularWeight == SpecularWeight::schlick
                    ? fmt::format("W({})", num(m.specular[c]))
                    : num(m.specular[c]),
                num(m.specularColor[c]), num(cosAlpha), num(m.shininess[c]), num(t.specular[c]),
                d.model.specular ? "" : off);
    }
    if (m.specularWeight == SpecularWeight::schlick)
        out += fmt::format(
            "{}\n",
            i18n::text(
                lang, "  (specular_weight schlick: W(ks) = ks + (1 − ks)(1 − N·L)^5 replaces ks)"));
    if (mapped)
        out += i18n::tr(lang,
                        "material maps at uv: ambient ×{0}, diffuse ×{1}, specular ×{2} (applied "
                        "to the terms above): ambient {3} diffuse {4} specular {5}",
                        vec(f.ambient), vec(f.diffuse), vec(f.specular), vec(e.breakdown.ambient),
                        vec(e.breakdown.diffuse), vec(e.breakdown.specular)) +
               "\n";
    if (emits) out += i18n::tr(lang, "emission Ke = {0}", vec(e.breakdown.emission)) + "\n";
    out += fmt::format("I = {} + Σ({} + {}){} = {}\n", w.ambient, w.diffuse, w.specular,
                       emits ? " + Ke" : "", vec(e.breakdown.total));
    printSecondary(out, lang, d, e, m);
}

void printSecondary(std::string& out, Lang lang, const SceneDescription& d,
                    const PixelExplanation& e, const Material& m) {
    if (!e.secondary) {
        out += i18n::tr(lang, "reflected = 0, transmitted = 0 (no secondary rays: {0})",
                        d.maxDepth < 1 ? i18n::text(lang, "model.max_depth is 0")
                                       : i18n::text(lang, "the material has no kr or kt")) +
               "\n";
    } else {
        const bool schlick = m.fresnel == FresnelMode::schlick;
        const Rgb weight =
            secondaryWeights(m, e.totalInternalReflection, schlick ? 1.0 : 0.0).reflected;
        out += i18n::tr(lang, "reflected (ray of depth 1 along {0}): {1}·I(reflected) = {2}{3}",
                        vec(e.reflectedDirection),
                        e.totalInternalReflection ? "(kr + kt)"
                        : schlick                 ? "(kr + kt)·F(θ) [fresnel: schlick]"
                                                  : "kr",
                        vec(e.reflected),
                        weight == Rgb(0.0) ? i18n::text(lang, "   (kr = 0: not traced)") : "") +
               "\n";
        const std::string_view side = e.entering ? i18n::text(lang, "entering the object")
                                                 : i18n::text(lang, "leaving the object");
        if (m.transmission == Rgb(0.0)) {
            out += fmt::format("{}\n", i18n::text(lang, "transmitted = 0 (kt = 0)"));
        } else if (e.totalInternalReflection) {
            out += i18n::tr(lang,
                            "transmitted = 0: total internal reflection ({0}, η = ηi/ηr = {1}: "
                            "1 − η²(1 − c²) < 0), kt goes to the reflected ray",
                            side, num(e.eta)) +
                   "\n";
        } else {
            out += i18n::tr(lang,
                            "transmitted (ray of depth 1, {0}, η = ηi/ηr = {1}, T = ηD + (ηc − "
                            "sqrt(1 − η²(1 − c²)))N = {2}): {3}·I(transmitted) = {4}",
                            side, num(e.eta), vec(e.transmittedDirection),
                            m.fresnel == FresnelMode::schlick ? "kt·(1 − F(θ))·Tc" : "kt·Tc",
                            vec(e.transmitted)) +
                   "\n";
        }
        out += i18n::tr(lang, "I = local + reflected + transmitted = {0}", vec(e.composite)) + "\n";
    }
    if (e.factors.opacity < 1.0)
        out += i18n::tr(lang,
                        "dissolve d = {0}: I = d·I + (1 − d)·I(behind) with I(behind) = {1}: {2}",
                        num(e.factors.opacity), vec(e.behind), vec(e.composite)) +
               "\n";
    if (d.depthCue && e.depth && e.depthCueScale) {
        const DepthCue& cue = *d.depthCue;
        const double depth = *e.depth;
        const double s0 = *e.depthCueScale;
        out += i18n::tr(
            lang, "depth cue: depth {0} = {1}",
            cue.radial ? std::string_view("|P − eye|") : i18n::text(lang, "along the view axis"),
            num(depth));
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
    out += finalLines(lang, d, e);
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

std::string explanationText(const SceneDescription& d, const PixelExplanation& e, i18n::Lang lang) {
    std::string out;
    printText(out, lang, d, e);
    return out;
}

}  // namespace illum
