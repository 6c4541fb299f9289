// SPDX-License-Identifier: Apache-2.0
#pragma once

// The shading breakdown as JSON, the one shape shared by `illum eval --json`, `illum explain
// --json` and the viewer's API (docs/model.md §10.1).

#include <string>

#include <nlohmann/json.hpp>

#include "illum/shading/probe.h"

namespace illum {

/// `j` as text, `indent` spaces deep (−1: one line). Strings from input files (point and
/// material names) may hold invalid UTF-8: such bytes become U+FFFD instead of an exception.
std::string dumpJson(const nlohmann::json& j, int indent = 2);

nlohmann::json toJson(const Vec3& v);
/// {"d", "f_att", "spot", "N.L", "R.V", "N.H", "L", "R", "H", "diffuse", "specular"};
/// "d" is null for a directional light.
nlohmann::json toJson(const LightTerms& terms);
/// {"point", "name"?, "normal", "V", "I", "ambient", "diffuse", "specular", "lights"}.
nlohmann::json toJson(const PointResult& result);
/// {"points": [...]}.
nlohmann::json evaluationJson(const std::vector<PointResult>& results);
/// {"samples": [{"t", "light", "viewer", "points"}], "max": [{"point", "name"?, "t", "I"}]}.
nlohmann::json sweepJson(const SweepResult& result);

/// sweepJson with the findings: `max[i].specular_zero` and `start_order` (`illum eval --json`).
nlohmann::json sweepFindingsJson(const SweepResult& result);

/// What `illum eval --json` prints for `probe`: evaluationJson, or sweepFindingsJson when it
/// has a sweep.
nlohmann::json probeJson(const Probe& probe);

}  // namespace illum
