// SPDX-License-Identifier: Apache-2.0
#pragma once

// The lecture's model in YAML: materials, lights, model options and depth cueing, shared by
// scene files and `illum eval` probe files. Every range error names file:line:col.

#include <array>
#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "illum/io/yaml_reader.h"
#include "illum/shading/depth_cue.h"
#include "illum/shading/terms.h"

namespace illum::yaml {

/// {ka, kd, ks, n, color, specular_color, kr, kt, ior, transmission_color, emission, opacity,
/// fresnel, specular_weight}; ka defaults to kd. Where `maps` is given, also map_ka, map_kd,
/// map_ks, map_d and map_ke, whose nodes (texture paths) it receives in that order.
Material readMaterial(const YAML::Node& node, const Source& file,
                      std::array<std::optional<YAML::Node>, 5>* maps = nullptr);

/// {type: point|directional|spot, position, direction, intensity, attenuation, kc, kl, kq,
///  cutoff, exponent}.
Light readLight(const YAML::Node& node, const Source& file);

/// The `specular: phong|blinn` and `terms: [ambient, diffuse, specular]` keys of a model
/// mapping into `options`; the caller's MapReader decides which other keys are allowed.
void readModelOptions(const YAML::Node& node, const Source& file, ModelOptions& options);

/// {front, back, sf, sb, color, radial}.
DepthCue readDepthCue(const YAML::Node& node, const Source& file);

/// A light's attenuation mode by its name in files and flags.
AttenuationMode parseAttenuation(const std::string& name);
SpecularModel parseSpecularModel(const std::string& name);

}  // namespace illum::yaml
