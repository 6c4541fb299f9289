#pragma once

// Mirror reflection and Snell refraction (SPEC.md, "Refraction and reflection").

#include <optional>

#include "illum/math/vec.h"
#include "illum/shading/terms.h"

namespace illum {

/// The mirror image of the incident direction `d` about the unit normal `n`: d − 2(d·n)n.
/// With d = −L this is the lecture's R = 2N(N·L) − L.
Vec3 reflect(const Vec3& d, const Vec3& n);

/// Snell's law, ηi·sin θi = ηr·sin θr. `d` is the unit incident direction (towards the
/// surface), `n` the unit normal on the incident side (n·d ≤ 0), `eta` = ηi/ηr.
/// Returns T = η·d + (η·c − sqrt(1 − η²(1 − c²)))·n with c = −n·d, or nothing on total
/// internal reflection (negative root argument).
std::optional<Vec3> refract(const Vec3& d, const Vec3& n, double eta);

/// The weights of the secondary rays in SPEC's local + kr·I(reflected) + kt·I(transmitted):
/// kr, and kt filtered by the transmission colour; on total internal reflection all of kt goes
/// to the reflected ray and none is transmitted.
struct SecondaryWeights {
    Rgb reflected{0.0};
    Rgb transmitted{0.0};
};
SecondaryWeights secondaryWeights(const Material& material, bool totalInternalReflection);

}  // namespace illum
