// SPDX-License-Identifier: Apache-2.0
#pragma once

// The model's value ranges, in one place. Loaders map the offending field back to its source
// position (a YAML key, a command-line flag); the library API validates before shading.

#include <optional>
#include <string>

#include "illum/shading/depth_cue.h"
#include "illum/shading/terms.h"

namespace illum {

/// An out-of-range value: `field` is its name in scene files (ka, kd, ks, n, color,
/// specular_color, intensity, kc, ...), `message` says what is wrong with it.
struct Invalid {
    std::string field;
    std::string message;
};

std::optional<Invalid> check(const Material& material);
std::optional<Invalid> check(const Light& light);
std::optional<Invalid> check(const DepthCue& cue);

/// Throws Error with "field: message" for the first invalid value.
void validate(const Material& material);
void validate(const Light& light);
void validate(const DepthCue& cue);

}  // namespace illum
