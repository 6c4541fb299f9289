// SPDX-License-Identifier: Apache-2.0
#pragma once

// `illum eval` probe files: points on a surface, one material, lights, a viewer, and an
// optional sweep (docs/model.md §10.4).

#include <string>

#include "illum/shading/probe.h"

namespace illum {

/// Reads a probe file; every error is an Error with file:line:col.
Probe loadProbeFile(const std::string& path);
/// The same from text; `name` stands for the file in diagnostics.
Probe loadProbeString(const std::string& text, const std::string& name);

}  // namespace illum
