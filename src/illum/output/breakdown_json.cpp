// SPDX-License-Identifier: Apache-2.0
#include "illum/output/breakdown_json.h"

#include <cmath>

namespace illum {

std::string dumpJson(const nlohmann::json& j, int indent) {
    return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

nlohmann::json toJson(const Vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

nlohmann::json toJson(const LightTerms& t) {
    nlohmann::json j;
    j["d"] = std::isfinite(t.distance) ? nlohmann::json(t.distance) : nlohmann::json(nullptr);
    j["f_att"] = t.attenuation;
    j["spot"] = t.spot;
    j["N.L"] = t.nDotL;
    j["R.V"] = t.rDotV;
    j["N.H"] = t.nDotH;
    j["L"] = toJson(t.toLight);
    j["R"] = toJson(t.reflected);
    j["H"] = toJson(t.halfway);
    j["diffuse"] = toJson(t.diffuse);
    j["specular"] = toJson(t.specular);
    return j;
}

nlohmann::json toJson(const PointResult& r) {
    nlohmann::json j;
    j["point"] = toJson(r.point.surface.position);
    if (!r.point.name.empty()) j["name"] = r.point.name;
    j["normal"] = toJson(r.point.surface.normal);
    j["V"] = toJson(r.breakdown.toViewer);
    j["I"] = toJson(r.breakdown.total);
    j["ambient"] = toJson(r.breakdown.ambient);
    j["diffuse"] = toJson(r.breakdown.diffuse);
    j["specular"] = toJson(r.breakdown.specular);
    j["lights"] = nlohmann::json::array();
    for (const LightTerms& t : r.lights) j["lights"].push_back(toJson(t));
    return j;
}

nlohmann::json evaluationJson(const std::vector<PointResult>& results) {
    nlohmann::json points = nlohmann::json::array();
    for (const PointResult& r : results) points.push_back(toJson(r));
    return {{"points", points}};
}

nlohmann::json sweepJson(const SweepResult& result) {
    nlohmann::json samples = nlohmann::json::array();
    for (const SweepSample& s : result.samples) {
        nlohmann::json points = nlohmann::json::array();
        for (const PointResult& r : s.points) points.push_back(toJson(r));
        samples.push_back({{"t", s.t},
                           {"light", toJson(s.light)},
                           {"viewer", toJson(s.viewer)},
                           {"points", points}});
    }
    nlohmann::json maxima = nlohmann::json::array();
    for (const SweepMaximum& m : result.maxima) {
        const ProbePoint& p = result.samples[m.sample].points[m.point].point;
        nlohmann::json j = {{"point", toJson(p.surface.position)},
                            {"t", m.t},
                            {"light", toJson(result.samples[m.sample].light)},
                            {"viewer", toJson(result.samples[m.sample].viewer)},
                            {"I", toJson(m.intensity)}};
        if (!p.name.empty()) j["name"] = p.name;
        maxima.push_back(j);
    }
    return {{"samples", samples}, {"max", maxima}};
}

nlohmann::json sweepFindingsJson(const SweepResult& result) {
    nlohmann::json j = sweepJson(result);
    const SweepFindings found = sweepFindings(result);
    for (std::size_t i = 0; i < found.specularZero.size(); ++i)
        j["max"][i]["specular_zero"] = static_cast<bool>(found.specularZero[i]);
    j["start_order"] = found.startOrder;
    return j;
}

nlohmann::json probeJson(const Probe& probe) {
    validate(probe);
    if (probe.sweep) return sweepFindingsJson(evaluateSweep(probe));
    return evaluationJson(evaluate(probe));
}

}  // namespace illum
