// SPDX-License-Identifier: Apache-2.0
#include "illum/shading/validate.h"

#include <cmath>

#include <fmt/format.h>

#include "illum/util/error.h"

namespace illum {

namespace {

std::string show(const Rgb& c) {
    if (c.r == c.g && c.g == c.b) return fmt::format("{}", c.r);
    return fmt::format("[{}, {}, {}]", c.r, c.g, c.b);
}

std::optional<Invalid> nonNegative(const char* field, double value) {
    if (!std::isfinite(value)) return Invalid{field, fmt::format("{} must be finite", field)};
    if (value < 0.0) return Invalid{field, fmt::format("{} must be >= 0 (got {})", field, value)};
    return std::nullopt;
}

std::optional<Invalid> nonNegative(const char* field, const Rgb& value) {
    if (!isFinite(value)) return Invalid{field, fmt::format("{} must be finite", field)};
    if (value.r < 0.0 || value.g < 0.0 || value.b < 0.0)
        return Invalid{field, fmt::format("{} must be >= 0 (got {})", field, show(value))};
    return std::nullopt;
}

std::optional<Invalid> unitDirection(const char* field, const Vec3& value) {
    if (!isFinite(value)) return Invalid{field, fmt::format("{} must be finite", field)};
    if (!(glm::length(value) > 0.0))
        return Invalid{field, fmt::format("{} must not be the zero vector", field)};
    return std::nullopt;
}

template <typename T>
void throwIfInvalid(const T& value) {
    if (auto bad = check(value)) throw Error(bad->message);
}

}  // namespace

std::optional<Invalid> check(const Material& m) {
    // kd before ka: files default ka to kd, and a bad kd must be reported as kd.
    for (auto bad :
         {nonNegative("kd", m.diffuse), nonNegative("ka", m.ambient), nonNegative("ks", m.specular),
          nonNegative("n", m.shininess), nonNegative("color", m.diffuseColor),
          nonNegative("specular_color", m.specularColor), nonNegative("kr", m.reflection),
          nonNegative("kt", m.transmission), nonNegative("transmission_color", m.transmissionColor),
          nonNegative("emission", m.emission)}) {
        if (bad) return bad;
    }
    if (!(std::isfinite(m.ior) && m.ior > 0.0))
        return Invalid{"ior", fmt::format("ior must be finite and > 0 (got {})", m.ior)};
    if (!(m.opacity >= 0.0 && m.opacity <= 1.0))
        return Invalid{"opacity", fmt::format("opacity must be in [0, 1] (got {})", m.opacity)};
    return std::nullopt;
}

std::optional<Invalid> check(const Light& light) {
    if (auto bad = nonNegative("intensity", light.intensity)) return bad;
    if (light.type != LightType::directional && !isFinite(light.position))
        return Invalid{"position", "position must be finite"};
    if (light.type != LightType::point) {
        if (auto bad = unitDirection("direction", light.direction)) return bad;
    }
    for (auto bad : {nonNegative("kc", light.constant), nonNegative("kl", light.linear),
                     nonNegative("kq", light.quadratic)}) {
        if (bad) return bad;
    }
    if (light.type == LightType::spot) {
        if (!(light.cutoffDegrees > 0.0 && light.cutoffDegrees <= 180.0))
            return Invalid{"cutoff", fmt::format("cutoff must be in (0, 180] degrees (got {})",
                                                 light.cutoffDegrees)};
        if (auto bad = nonNegative("exponent", light.spotExponent)) return bad;
    }
    return std::nullopt;
}

std::optional<Invalid> check(const DepthCue& cue) {
    for (auto bad : {nonNegative("front", cue.front), nonNegative("back", cue.back),
                     nonNegative("color", cue.color)}) {
        if (bad) return bad;
    }
    // s0 blends I with Idc: the scale factors are weights in [0, 1].
    if (!(cue.frontScale >= 0.0 && cue.frontScale <= 1.0))
        return Invalid{"sf", fmt::format("sf must be in [0, 1] (got {})", cue.frontScale)};
    if (!(cue.backScale >= 0.0 && cue.backScale <= 1.0))
        return Invalid{"sb", fmt::format("sb must be in [0, 1] (got {})", cue.backScale)};
    if (!(cue.back > cue.front))
        return Invalid{
            "back", fmt::format("back ({}) must be greater than front ({})", cue.back, cue.front)};
    return std::nullopt;
}

void validate(const Material& material) { throwIfInvalid(material); }
void validate(const Light& light) { throwIfInvalid(light); }
void validate(const DepthCue& cue) { throwIfInvalid(cue); }

}  // namespace illum
