// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace illum {

/// Points and directions in world space, double precision.
using Vec3 = glm::dvec3;
/// A per-channel (R, G, B) quantity in linear intensity; a scalar broadcasts to all three.
using Rgb = glm::dvec3;

/// v / |v|, or the zero vector when |v| is zero (so degenerate input never yields NaN).
inline Vec3 safeNormalize(const Vec3& v) {
    const double length = glm::length(v);
    return length > 0.0 ? v / length : Vec3(0.0);
}

inline bool isFinite(const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace illum
