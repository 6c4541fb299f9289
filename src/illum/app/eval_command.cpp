// SPDX-License-Identifier: Apache-2.0
#include "illum/app/eval_command.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "illum/app/exit_codes.h"
#include "illum/app/flag_values.h"
#include "illum/io/model_yaml.h"
#include "illum/io/probe_yaml.h"
#include "illum/output/breakdown_json.h"
#include "illum/output/drawing.h"
#include "illum/output/exercise_figure.h"
#include "illum/output/figure_words.h"
#include "illum/output/svg_plot.h"
#include "illum/shading/terms.h"
#include "illum/shading/validate.h"
#include "illum/util/error.h"

namespace illum::app {

CLI::App* addEvalCommand(CLI::App& app, EvalFlags& f) {
    CLI::App* cmd = app.add_subcommand(
        "eval",
        "Evaluate the illumination model at points given by hand (the lecture's exercise).\n"
        "Examples:\n"
        "  illum eval --point 0,0,0 --normal 0,1,0 --viewer 0,5,5 --light 0,5,0 \\\n"
        "             --ka 0.1 --kd 0.45 --ks 0.5 --n 27 --ia 1 --ip 1 --json\n"
        "  illum eval examples/lecture/exercise.yaml --plot plot.svg --plot-seconds 4");
    cmd->add_option("probe", f.probeFile, "A probe file (YAML); flags given as well override it");
    cmd->add_option("--point", f.points, "Surface point X,Y,Z (repeatable)");
    cmd->add_option("--normal", f.normals,
                    "Surface normal X,Y,Z: once for every point, or once per point");
    cmd->add_option("--viewer", f.viewer, "Viewer position X,Y,Z (local viewer)");
    cmd->add_option("--viewer-direction", f.viewerDirection,
                    "Direction X,Y,Z an infinite viewer looks along (V = -direction)");
    cmd->add_option("--light", f.lights, "Point light position X,Y,Z (repeatable)");
    cmd->add_option("--light-direction", f.lightDirections,
                    "Direction X,Y,Z a directional light's light travels (repeatable)");
    cmd->add_option("--ka", f.ka, "Ambient coefficient ka: S or R,G,B (default: kd)");
    cmd->add_option("--kd", f.kd, "Diffuse coefficient kd: S or R,G,B (default 0.5)");
    cmd->add_option("--ks", f.ks, "Specular coefficient ks: S or R,G,B (default 0)");
    cmd->add_option("--n", f.n, "Specular exponent n: S or R,G,B (default 1)");
    cmd->add_option("--od", f.od, "Diffuse colour Od: S or R,G,B (default 1)");
    cmd->add_option("--os", f.os, "Specular colour Os: S or R,G,B (default 1)");
    cmd->add_option("--ia", f.ia, "Ambient intensity Ia: S or R,G,B (default 1)");
    cmd->add_option("--ip", f.ip,
                    "Light intensity Ip: S or R,G,B, once for every light or once per light "
                    "(default 1)");
    cmd->add_option("--specular", f.specular,
                    fmt::format("Specular model: {} (R.V)^n or {} (N.H)^n",
                                nameOf(SpecularModel::phong), nameOf(SpecularModel::blinn)))
        ->check(CLI::IsMember(namesOf<SpecularModel>()));
    cmd->add_option("--attenuation", f.attenuation,
                    fmt::format("Distance attenuation of positional lights: {}",
                                fmt::join(namesOf<AttenuationMode>(), "|")))
        ->check(CLI::IsMember(namesOf<AttenuationMode>()));
    cmd->add_option("--kc", f.kc, "Polynomial attenuation constant kc (default 1)");
    cmd->add_option("--kl", f.kl, "Polynomial attenuation linear kl (default 0)");
    cmd->add_option("--kq", f.kq, "Polynomial attenuation quadratic kq (default 0)");
    cmd->add_option("--sweep-light", f.sweepLight,
                    "Move a point light X0,Y0,Z0:X1,Y1,Z1 (becomes light 1)");
    cmd->add_option("--sweep-viewer", f.sweepViewer,
                    "Move the viewer X0,Y0,Z0:X1,Y1,Z1, at the same speed as the light");
    cmd->add_option("--samples", f.samples, "Samples along a sweep, t = 0..1 (default 11)")
        ->check(CLI::Range(2, 1000000));
    cmd->add_flag("--json", f.json, "Print JSON instead of a table");
    cmd->add_option("--plot", f.plot,
                    "With a sweep: write an SVG plot of I at each point against t, maxima marked");
    cmd->add_option("--figure", f.figure,
                    "With a sweep: draw the geometry (surface, points, PL0 -> PL1, PV0 -> PV1, N, "
                    "L at --figure-t) beside the plot of I(t), as .svg or .png")
        ->type_name("FILE");
    cmd->add_option("--figure-t", f.figureT,
                    "With --figure: the sweep's t in [0, 1] that it shows (default 0)")
        ->type_name("T");
    cmd->add_option("--attenuation-plot", f.attenuationPlot,
                    "Write an SVG plot of f_att(d) under the four modes (1, 1/d, 1/d^2, "
                    "min(1, 1/(kc + kl d + kq d^2))) with the first light's kc, kl, kq")
        ->type_name("FILE");
    cmd->add_option("--distances", f.distances,
                    "With --attenuation-plot: the range of d, D0:D1 (default 1:20)")
        ->type_name("D0:D1");
    cmd->add_option("--plot-seconds", f.plotSeconds,
                    "With --plot: animate the SVG (SMIL): a line at the current t and a dot on "
                    "each curve, t from 0 to 1 in S seconds, each sample a frame of S/(samples-1) "
                    "s, looping in step with a WebP of as many frames");
    addLangFlag(*cmd, f.lang);
    return cmd;
}

namespace {

// --plot-seconds' range, so that SMIL's times keep a plain decimal notation (plotSvg's
// precondition).
constexpr double kMinPlotSeconds = 0.001, kMaxPlotSeconds = 1e6;

// Maps a model field to the flag that sets it, for usage errors.
const std::map<std::string, std::string>& fieldFlags() {
    static const std::map<std::string, std::string> flags = {{"ka", "--ka"},
                                                             {"kd", "--kd"},
                                                             {"ks", "--ks"},
                                                             {"n", "--n"},
                                                             {"color", "--od"},
                                                             {"specular_color", "--os"},
                                                             {"intensity", "--ip"},
                                                             {"kc", "--kc"},
                                                             {"kl", "--kl"},
                                                             {"kq", "--kq"},
                                                             {"direction", "--light-direction"},
                                                             {"position", "--light"},
                                                             {"points", "--point"},
                                                             {"normal", "--normal"},
                                                             {"lights", "--light"},
                                                             {"viewer", "--viewer"},
                                                             {"ambient", "--ia"},
                                                             {"samples", "--samples"},
                                                             {"sweep", "--sweep-light"}};
    return flags;
}

std::string flagFor(const std::string& field) {
    const auto it = fieldFlags().find(field);
    return it == fieldFlags().end() ? field : it->second;
}

Vec3 unitFlag(const std::string& text, const std::string& flag) {
    const Vec3 v = parseVec3(text, flag);
    if (!(glm::length(v) > 0.0)) throw FlagError{flag, "must not be the zero vector"};
    return glm::normalize(v);
}

// Applies the flags on top of `probe` (default or read from a file).
void applyFlags(const EvalFlags& f, Probe& probe) {
    const bool fromFile = !f.probeFile.empty();
    if (!f.points.empty()) {
        probe.points.clear();
        for (const std::string& p : f.points)
            probe.points.push_back({"", {parseVec3(p, "--point"), Vec3(0.0, 1.0, 0.0)}});
    } else if (!fromFile) {
        throw FlagError{"--point", "at least one --point is required"};
    }
    if (!f.normals.empty()) {
        if (f.normals.size() != 1 && f.normals.size() != probe.points.size())
            throw FlagError{"--normal", fmt::format("give one normal, or one per point ({})",
                                                    probe.points.size())};
        for (std::size_t i = 0; i < probe.points.size(); ++i)
            probe.points[i].surface.normal =
                unitFlag(f.normals[f.normals.size() == 1 ? 0 : i], "--normal");
    } else if (!fromFile) {
        throw FlagError{"--normal", "--normal is required"};
    }

    if (!f.viewer.empty() && !f.viewerDirection.empty())
        throw FlagError{"--viewer", "give --viewer or --viewer-direction, not both"};
    if (!f.viewer.empty()) {
        probe.viewer = {false, parseVec3(f.viewer, "--viewer"), Vec3(0.0, 0.0, -1.0)};
    } else if (!f.viewerDirection.empty()) {
        probe.viewer = {true, Vec3(0.0), unitFlag(f.viewerDirection, "--viewer-direction")};
    } else if (!fromFile && f.sweepViewer.empty()) {
        throw FlagError{"--viewer", "--viewer or --viewer-direction is required"};
    }

    Sweep sweep = probe.sweep.value_or(Sweep{});
    const bool sweeping = probe.sweep || !f.sweepLight.empty() || !f.sweepViewer.empty();
    if (!f.sweepViewer.empty()) {
        const auto [from, to] = parseVec3Range(f.sweepViewer, "--sweep-viewer");
        sweep.viewer = Segment{from, to};
        probe.viewer = {false, from, Vec3(0.0, 0.0, -1.0)};
    }

    const bool newLights = !f.lights.empty() || !f.lightDirections.empty() || !f.sweepLight.empty();
    if (newLights) {
        probe.lights.clear();
        if (!f.sweepLight.empty()) {
            const auto [from, to] = parseVec3Range(f.sweepLight, "--sweep-light");
            sweep.light = Segment{from, to};
            Light light;
            light.position = from;
            probe.lights.push_back(light);
        }
        for (const std::string& p : f.lights) {
            Light light;
            light.position = parseVec3(p, "--light");
            probe.lights.push_back(light);
        }
        for (const std::string& d : f.lightDirections) {
            Light light;
            light.type = LightType::directional;
            light.direction = unitFlag(d, "--light-direction");
            probe.lights.push_back(light);
        }
    } else if (!fromFile) {
        throw FlagError{"--light",
                        "at least one --light, --light-direction or --sweep-light is "
                        "required"};
    }
    if (!f.ip.empty()) {
        if (f.ip.size() != 1 && f.ip.size() != probe.lights.size())
            throw FlagError{
                "--ip", fmt::format("give one --ip, or one per light ({})", probe.lights.size())};
        for (std::size_t i = 0; i < probe.lights.size(); ++i)
            probe.lights[i].intensity = parseRgb(f.ip[f.ip.size() == 1 ? 0 : i], "--ip");
    }
    const bool polynomialFlags = !f.kc.empty() || !f.kl.empty() || !f.kq.empty();
    const std::string_view polynomial = nameOf(AttenuationMode::polynomial);
    if (polynomialFlags && f.attenuation != polynomial)
        throw FlagError{!f.kc.empty()   ? "--kc"
                        : !f.kl.empty() ? "--kl"
                                        : "--kq",
                        fmt::format("only applies with --attenuation {}", polynomial)};
    for (Light& light : probe.lights) {
        if (light.type == LightType::directional) continue;
        if (!f.attenuation.empty()) light.attenuation = yaml::parseAttenuation(f.attenuation);
        if (!f.kc.empty()) light.constant = parseNumber(f.kc, "--kc");
        if (!f.kl.empty()) light.linear = parseNumber(f.kl, "--kl");
        if (!f.kq.empty()) light.quadratic = parseNumber(f.kq, "--kq");
    }

    Material& m = probe.material;
    if (!f.kd.empty()) m.diffuse = parseRgb(f.kd, "--kd");
    if (!f.ka.empty()) {
        m.ambient = parseRgb(f.ka, "--ka");
    } else if (!fromFile) {
        m.ambient = m.diffuse;  // "Ka e Kd são vulgarmente iguais"
    }
    if (!f.ks.empty()) m.specular = parseRgb(f.ks, "--ks");
    if (!f.n.empty()) m.shininess = parseRgb(f.n, "--n");
    if (!f.od.empty()) m.diffuseColor = parseRgb(f.od, "--od");
    if (!f.os.empty()) m.specularColor = parseRgb(f.os, "--os");
    if (!f.ia.empty()) {
        probe.ambientIntensity = parseRgb(f.ia, "--ia");
        const Rgb& ia = probe.ambientIntensity;
        if (ia.r < 0.0 || ia.g < 0.0 || ia.b < 0.0) throw FlagError{"--ia", "Ia must be >= 0"};
    }
    if (!f.specular.empty()) probe.options.specularModel = yaml::parseSpecularModel(f.specular);

    if (sweeping) {
        if (f.samples != 0) sweep.samples = f.samples;
        probe.sweep = sweep;
    } else if (f.samples != 0) {
        throw FlagError{"--samples", "only applies with --sweep-light or --sweep-viewer"};
    }
    if (!f.plot.empty() && !probe.sweep)
        throw FlagError{"--plot",
                        "only applies to a sweep (--sweep-light, --sweep-viewer or a "
                        "probe file's sweep)"};
    if (!f.figure.empty() && !probe.sweep)
        throw FlagError{"--figure",
                        "only applies to a sweep (--sweep-light, --sweep-viewer or a "
                        "probe file's sweep)"};
    if (!f.figure.empty() && !isDrawingPath(f.figure))
        throw FlagError{"--figure",
                        fmt::format("'{}': a figure is written as .png or .svg", f.figure)};
    if (!f.figureT.empty()) {
        if (f.figure.empty()) throw FlagError{"--figure-t", "only applies with --figure"};
        const double t = parseNumber(f.figureT, "--figure-t");
        if (!(t >= 0.0 && t <= 1.0))
            throw FlagError{"--figure-t", fmt::format("must be in [0, 1] (got {})", f.figureT)};
    }
    if (!f.plotSeconds.empty()) {
        if (f.plot.empty()) throw FlagError{"--plot-seconds", "only applies with --plot"};
        const double seconds = parseNumber(f.plotSeconds, "--plot-seconds");
        if (!(seconds >= kMinPlotSeconds && seconds <= kMaxPlotSeconds))
            throw FlagError{"--plot-seconds",
                            fmt::format("must be in [{}, {}] seconds (got {})", kMinPlotSeconds,
                                        kMaxPlotSeconds, f.plotSeconds)};
    }
}

std::string num(double v) { return fmt::format("{:.6g}", v); }

std::string vec(const Vec3& v) { return fmt::format("({}, {}, {})", num(v.x), num(v.y), num(v.z)); }

std::string channels(const Rgb& c) {
    return fmt::format("{:>12.6g}{:>12.6g}{:>12.6g}", c.r, c.g, c.b);
}

std::string intensity(const Rgb& c) {
    if (c.r == c.g && c.g == c.b) return num(c.r);
    return vec(c);
}

// f_att's formula, then the light type or attenuation mode it comes from in parentheses.
std::string attenuationFormula(const Light& light) {
    if (light.type == LightType::directional) return fmt::format("1 ({})", nameOf(light.type));
    const char* formula = "";
    switch (light.attenuation) {
        case AttenuationMode::none:
            formula = "1";
            break;
        case AttenuationMode::linear:
            formula = "1/d";
            break;
        case AttenuationMode::quadratic:
            formula = "1/d^2";
            break;
        case AttenuationMode::polynomial:
            formula = "min(1, 1/(kc + kl d + kq d^2))";
            break;
    }
    return fmt::format("{} ({})", formula, nameOf(light.attenuation));
}

using i18n::Lang;

std::string pointTitle(Lang lang, const ProbePoint& p, std::size_t index) {
    return p.name.empty() ? i18n::tr(lang, "point {0}", index + 1)
                          : i18n::tr(lang, "point {0}", p.name);
}

void printTable(Lang lang, const Probe& probe, const std::vector<PointResult>& results) {
    const bool blinn = probe.options.specularModel == SpecularModel::blinn;
    for (std::size_t i = 0; i < results.size(); ++i) {
        const PointResult& r = results[i];
        fmt::print("{} {}   N = {}   V = {}\n", pointTitle(lang, r.point, i),
                   vec(r.point.surface.position), vec(r.point.surface.normal),
                   vec(r.breakdown.toViewer));
        fmt::print("  {:<40}{:>12}{:>12}{:>12}\n", "", "R", "G", "B");
        fmt::print("  {:<40}{}\n", i18n::text(lang, "ambient   ka*Ia*Od"),
                   channels(r.breakdown.ambient));
        for (std::size_t j = 0; j < r.lights.size(); ++j) {
            const Light& light = probe.lights[j];
            const LightTerms& t = r.lights[j];
            if (light.type == LightType::directional) {
                fmt::print("{}\n", i18n::tr(lang, "  light {0}: {1}, travelling along {2}", j + 1,
                                            nameOf(light.type), vec(light.direction)));
            } else {
                fmt::print("{}\n", i18n::tr(lang, "  light {0}: {1} at {2}", j + 1,
                                            nameOf(light.type), vec(light.position)));
            }
            fmt::print("    d = {}   f_att = {} = {}\n",
                       std::isfinite(t.distance) ? num(t.distance) : std::string("inf"),
                       attenuationFormula(light), num(t.attenuation));
            fmt::print("    L = {}   R = {}   H = {}\n", vec(t.toLight), vec(t.reflected),
                       vec(t.halfway));
            fmt::print("    N.L = {}   R.V = {}   N.H = {}\n", num(t.nDotL), num(t.rDotV),
                       num(t.nDotH));
            fmt::print("    {:<38}{}\n", i18n::text(lang, "diffuse  f_att*Ip*kd*Od*(N.L)"),
                       channels(t.diffuse));
            fmt::print("    {:<38}{}\n",
                       blinn ? i18n::text(lang, "specular f_att*Ip*ks*Os*(N.H)^n")
                             : i18n::text(lang, "specular f_att*Ip*ks*Os*(R.V)^n"),
                       channels(t.specular));
        }
        fmt::print("  {:<40}{}\n\n", i18n::text(lang, "I = ambient + sum(diffuse + specular)"),
                   channels(r.breakdown.total));
    }
}

// f_att(d) under each mode, with `light`'s kc, kl, kq, at 200 distances in [d0, d1].
Plot attenuationPlot(const Light& light, double d0, double d1) {
    Plot plot;
    plot.title = fmt::format(fmt::runtime(figureWord("attenuation.plot.title")), light.constant,
                             light.linear, light.quadratic);
    plot.xLabel = figureWord("attenuation.plot.x");
    plot.yLabel = figureWord("attenuation.plot.y");
    plot.xMin = d0;
    plot.xMax = d1;
    for (const AttenuationMode mode : {AttenuationMode::none, AttenuationMode::linear,
                                       AttenuationMode::quadratic, AttenuationMode::polynomial}) {
        Light l = light;
        l.attenuation = mode;
        PlotSeries s;
        s.label = mode == AttenuationMode::polynomial
                      ? figureWord("attenuation.plot.polynomial")
                      : axisValue("lights.0.attenuation", nameOf(mode));
        for (int k = 0; k <= 200; ++k) {
            const double d = d0 + (d1 - d0) * k / 200.0;
            s.x.push_back(d);
            s.y.push_back(distanceAttenuation(l, d));
        }
        plot.series.push_back(std::move(s));
    }
    return plot;
}

Plot sweepPlot(Lang lang, const Probe& probe, const SweepResult& result) {
    Plot plot;
    plot.lang = lang;
    plot.title = i18n::text(lang, "I at each point as the light and the viewer move");
    plot.xLabel =
        i18n::text(lang, "t  (light P_L0 -> P_L1, viewer P_V0 -> P_V1, at the same speed)");
    plot.yLabel = "I";
    for (std::size_t i = 0; i < probe.points.size(); ++i) {
        PlotSeries s;
        s.label = probe.points[i].name.empty() ? i18n::tr(lang, "point {0}", i + 1)
                                               : probe.points[i].name;
        for (const SweepSample& sample : result.samples) {
            const Rgb& c = sample.points[i].breakdown.total;
            s.x.push_back(sample.t);
            s.y.push_back((c.r + c.g + c.b) / 3.0);  // = I for a grey scene
        }
        s.marked = static_cast<int>(result.maxima[i].sample);
        plot.series.push_back(std::move(s));
    }
    return plot;
}

void printSweepTable(Lang lang, const Probe& probe, const SweepResult& result) {
    const Sweep& sweep = *probe.sweep;
    fmt::print("{}", i18n::tr(lang, "sweep: {0} samples, t from 0 to 1", sweep.samples));
    if (sweep.light)
        fmt::print("{}", i18n::tr(lang, "; light {0} -> {1}", vec(sweep.light->from),
                                  vec(sweep.light->to)));
    if (sweep.viewer)
        fmt::print("{}", i18n::tr(lang, "; viewer {0} -> {1}", vec(sweep.viewer->from),
                                  vec(sweep.viewer->to)));
    fmt::print("\n\n{:>6}  {:<28}{:<28}", "t", i18n::text(lang, "light"),
               i18n::text(lang, "viewer"));
    for (std::size_t i = 0; i < probe.points.size(); ++i)
        fmt::print(
            "{:>14}",
            "I(" + (probe.points[i].name.empty() ? std::to_string(i + 1) : probe.points[i].name) +
                ")");
    fmt::print("\n");
    for (const SweepSample& s : result.samples) {
        fmt::print("{:>6.3f}  {:<28}{:<28}", s.t, vec(s.light), vec(s.viewer));
        for (const PointResult& r : s.points) fmt::print("{:>14}", intensity(r.breakdown.total));
        fmt::print("\n");
    }
    const SweepFindings found = sweepFindings(result);
    fmt::print("\n{}\n", i18n::text(lang, "greatest intensity (by the sum of R, G, B):"));
    for (const SweepMaximum& m : result.maxima) {
        const SweepSample& s = result.samples[m.sample];
        const PointResult& r = s.points[m.point];
        fmt::print("{}", i18n::tr(lang, "  {0}: I = {1} at t = {2} (light {3}, viewer {4})",
                                  pointTitle(lang, probe.points[m.point], m.point),
                                  intensity(m.intensity), num(m.t), vec(s.light), vec(s.viewer)));
        if (!r.lights.empty())
            fmt::print("{}", i18n::tr(lang, ", where N.L = {0}", num(r.lights[0].nDotL)));
        fmt::print("\n");
        if (found.specularZero[m.point])
            fmt::print("{}\n", i18n::text(lang,
                                          "    the specular term is 0 at every sample (ks*Os = 0 "
                                          "or no highlight), so V does not enter I: the viewer's "
                                          "position does not matter"));
    }
    fmt::print("{}", i18n::text(lang, "at t = 0, brightest first:"));
    for (std::size_t k = 0; k < found.startOrder.size(); ++k) {
        const std::size_t i = found.startOrder[k];
        fmt::print("{} {} (I = {})", k ? "," : "", pointTitle(lang, probe.points[i], i),
                   intensity(result.samples.front().points[i].breakdown.total));
    }
    fmt::print("\n");
}

}  // namespace

int runEval(const EvalFlags& f) {
    Probe probe;
    try {
        if (!f.probeFile.empty()) probe = loadProbeFile(f.probeFile);
    } catch (const Error& e) {
        fmt::print(stderr, "{}\n", e.what());
        return kExitBadInput;
    }
    try {
        applyFlags(f, probe);
        // The file itself was checked when loaded: what fails now comes from the flags.
        if (auto bad = check(probe)) throw FlagError{flagFor(bad->field), bad->message};
    } catch (const FlagError& e) {
        fmt::print(stderr, "illum eval: error: {}: {}\n", e.flag, e.what);
        return kExitUsage;
    } catch (const Error& e) {
        fmt::print(stderr, "illum eval: error: {}\n", e.message());
        return f.probeFile.empty() ? kExitUsage : kExitBadInput;
    }

    const i18n::Lang lang = langOf(f.lang);
    setFigureLanguage(lang);  // the drawn exercise and the f_att plot
    if (!f.attenuationPlot.empty()) {
        const std::size_t colon = f.distances.find(':');
        double d0 = 0.0, d1 = 0.0;
        try {
            if (colon == std::string::npos) throw FlagError{"--distances", "expected D0:D1"};
            d0 = parseNumber(f.distances.substr(0, colon), "--distances");
            d1 = parseNumber(f.distances.substr(colon + 1), "--distances");
            if (!(d0 > 0.0 && d1 > d0))
                throw FlagError{"--distances",
                                fmt::format("needs 0 < D0 < D1 (got {})", f.distances)};
            if (probe.lights.empty()) throw FlagError{"--attenuation-plot", "needs a light"};
        } catch (const FlagError& e) {
            fmt::print(stderr, "illum eval: error: {}: {}\n", e.flag, e.what);
            return kExitUsage;
        }
        try {
            writePlotSvg(attenuationPlot(probe.lights.front(), d0, d1), f.attenuationPlot);
        } catch (const Error& e) {
            fmt::print(stderr, "illum eval: {}\n", e.what());
            return kExitOutput;
        }
    }
    if (probe.sweep) {
        const SweepResult result = evaluateSweep(probe);
        if (!f.plot.empty()) {
            try {
                Plot plot = sweepPlot(lang, probe, result);
                // Checked in applyFlags: in [kMinPlotSeconds, kMaxPlotSeconds].
                if (!f.plotSeconds.empty())
                    plot.animationSeconds = parseNumber(f.plotSeconds, "--plot-seconds");
                writePlotSvg(plot, f.plot);
            } catch (const Error& e) {
                fmt::print(stderr, "illum eval: {}\n", e.what());
                return kExitOutput;
            }
        }
        if (!f.figure.empty()) {
            try {
                // Checked in applyFlags: a number in [0, 1].
                const double t = f.figureT.empty() ? 0.0 : parseNumber(f.figureT, "--figure-t");
                writeDrawing(exerciseFigure(probe, result, t), f.figure);
            } catch (const Error& e) {
                fmt::print(stderr, "illum eval: {}\n", e.what());
                return e.location().file == f.figure ? kExitOutput : kExitBadInput;
            }
        }
        if (f.json) {
            fmt::print("{}\n", dumpJson(sweepFindingsJson(result)));
        } else {
            printSweepTable(lang, probe, result);
        }
    } else {
        const std::vector<PointResult> results = evaluate(probe);
        if (f.json) {
            fmt::print("{}\n", dumpJson(evaluationJson(results)));
        } else {
            printTable(lang, probe, results);
        }
    }
    return kExitOk;
}

}  // namespace illum::app
