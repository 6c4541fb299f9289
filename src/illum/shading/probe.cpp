// SPDX-License-Identifier: Apache-2.0
#include "illum/shading/probe.h"

#include <algorithm>

#include <fmt/format.h>

#include "illum/util/error.h"

namespace illum {

namespace {

std::string pointLabel(const ProbePoint& p, std::size_t index) {
    if (!p.name.empty()) return fmt::format("point {}", p.name);
    return fmt::format("point {}", index + 1);
}

std::optional<Invalid> checkPositions(const Probe& probe, const Vec3* lightPosition,
                                      const Vec3* viewerPosition) {
    for (std::size_t i = 0; i < probe.points.size(); ++i) {
        const Vec3& p = probe.points[i].surface.position;
        for (std::size_t j = 0; j < probe.lights.size(); ++j) {
            const Light& light = probe.lights[j];
            if (light.type == LightType::directional) continue;
            const Vec3& at = (j == 0 && lightPosition) ? *lightPosition : light.position;
            if (at == p)
                return Invalid{"lights", fmt::format("light {} is at {} itself: L is undefined",
                                                     j + 1, pointLabel(probe.points[i], i))};
        }
        if (!probe.viewer.infinite) {
            const Vec3& at = viewerPosition ? *viewerPosition : probe.viewer.position;
            if (at == p)
                return Invalid{"viewer", fmt::format("the viewer is at {} itself: V is undefined",
                                                     pointLabel(probe.points[i], i))};
        }
    }
    return std::nullopt;
}

std::vector<PointResult> evaluateAll(const Probe& probe, const std::vector<Light>& lights,
                                     const Viewer& viewer) {
    std::vector<PointResult> results;
    results.reserve(probe.points.size());
    for (const ProbePoint& p : probe.points) {
        PointResult r;
        r.point = p;
        r.lights.resize(lights.size());
        r.breakdown = shade(p.surface, viewer, probe.material, probe.ambientIntensity, lights,
                            probe.options, {}, r.lights);
        results.push_back(std::move(r));
    }
    return results;
}

}  // namespace

std::optional<Invalid> check(const Probe& probe) {
    if (probe.points.empty()) return Invalid{"points", "no point to evaluate"};
    if (auto bad = check(probe.material)) return bad;
    const Rgb& ia = probe.ambientIntensity;
    if (!isFinite(ia) || ia.r < 0.0 || ia.g < 0.0 || ia.b < 0.0)
        return Invalid{"ambient", "ambient intensity Ia must be finite and >= 0"};
    for (std::size_t j = 0; j < probe.lights.size(); ++j) {
        if (auto bad = check(probe.lights[j]))
            return Invalid{bad->field, fmt::format("light {}: {}", j + 1, bad->message)};
    }
    for (std::size_t i = 0; i < probe.points.size(); ++i) {
        const SurfacePoint& s = probe.points[i].surface;
        if (!isFinite(s.position))
            return Invalid{"points", fmt::format("{}: the position must be finite",
                                                 pointLabel(probe.points[i], i))};
        if (!isFinite(s.normal) || !(glm::length(s.normal) > 0.0))
            return Invalid{"normal",
                           fmt::format("{}: the normal must be finite and not the zero vector",
                                       pointLabel(probe.points[i], i))};
    }
    const Vec3& look = probe.viewer.infinite ? probe.viewer.direction : probe.viewer.position;
    if (!isFinite(look)) return Invalid{"viewer", "the viewer must be finite"};
    if (probe.viewer.infinite && !(glm::length(look) > 0.0))
        return Invalid{"viewer", "the viewer direction must not be the zero vector"};
    if (!probe.sweep) return checkPositions(probe, nullptr, nullptr);

    const Sweep& sweep = *probe.sweep;
    if (sweep.samples < 2) return Invalid{"samples", "a sweep needs at least 2 samples"};
    if (!sweep.light && !sweep.viewer)
        return Invalid{"sweep", "a sweep must move the light or the viewer"};
    if (sweep.light && (probe.lights.empty() || probe.lights[0].type == LightType::directional))
        return Invalid{"sweep",
                       "a light sweep moves the first light, which must be a point or "
                       "spot light"};
    if (sweep.viewer && probe.viewer.infinite)
        return Invalid{"sweep", "a viewer sweep needs a local viewer, not a viewer direction"};
    for (const Segment* s :
         {sweep.light ? &*sweep.light : nullptr, sweep.viewer ? &*sweep.viewer : nullptr}) {
        if (s && (!isFinite(s->from) || !isFinite(s->to)))
            return Invalid{"sweep", "sweep end points must be finite"};
    }
    for (int k = 0; k < sweep.samples; ++k) {
        const double t = static_cast<double>(k) / (sweep.samples - 1);
        const Vec3 light = sweep.light ? sweep.light->at(t) : Vec3(0.0);
        const Vec3 viewer = sweep.viewer ? sweep.viewer->at(t) : Vec3(0.0);
        auto bad =
            checkPositions(probe, sweep.light ? &light : nullptr, sweep.viewer ? &viewer : nullptr);
        if (bad) {
            bad->field = "sweep";
            bad->message += fmt::format(" at t = {}", t);
            return bad;
        }
    }
    return std::nullopt;
}

void validate(const Probe& probe) {
    if (auto bad = check(probe)) throw Error(bad->message);
}

std::vector<PointResult> evaluate(const Probe& probe) {
    validate(probe);
    return evaluateAll(probe, probe.lights, probe.viewer);
}

SweepResult evaluateSweep(const Probe& probe) {
    if (!probe.sweep) throw Error("the probe has no sweep");
    validate(probe);
    const Sweep& sweep = *probe.sweep;
    SweepResult result;
    result.maxima.resize(probe.points.size());
    std::vector<double> best(probe.points.size(), -1.0);
    std::vector<Light> lights = probe.lights;
    Viewer viewer = probe.viewer;
    for (int k = 0; k < sweep.samples; ++k) {
        SweepSample sample;
        // Both move at the same speed: the same t for the light and the viewer.
        sample.t = static_cast<double>(k) / (sweep.samples - 1);
        if (sweep.light) lights[0].position = sweep.light->at(sample.t);
        if (sweep.viewer) viewer.position = sweep.viewer->at(sample.t);
        sample.light = lights.empty() ? Vec3(0.0) : lights[0].position;
        sample.viewer = viewer.position;
        sample.points = evaluateAll(probe, lights, viewer);
        for (std::size_t i = 0; i < sample.points.size(); ++i) {
            const Rgb& total = sample.points[i].breakdown.total;
            const double sum = total.r + total.g + total.b;
            if (sum > best[i]) {
                best[i] = sum;
                result.maxima[i] = {i, static_cast<std::size_t>(k), sample.t, total};
            }
        }
        result.samples.push_back(std::move(sample));
    }
    return result;
}

SweepFindings sweepFindings(const SweepResult& result) {
    SweepFindings f;
    const std::size_t points = result.maxima.size();
    f.specularZero.assign(points, true);
    for (const SweepSample& s : result.samples)
        for (std::size_t i = 0; i < points; ++i) {
            const Rgb& spec = s.points[i].breakdown.specular;
            if (spec.r != 0.0 || spec.g != 0.0 || spec.b != 0.0) f.specularZero[i] = false;
        }
    for (std::size_t i = 0; i < points; ++i) f.startOrder.push_back(i);
    const auto sum = [&](std::size_t i) {
        const Rgb& c = result.samples.front().points[i].breakdown.total;
        return c.r + c.g + c.b;
    };
    std::stable_sort(f.startOrder.begin(), f.startOrder.end(),
                     [&](std::size_t a, std::size_t b) { return sum(a) > sum(b); });
    return f;
}

}  // namespace illum
