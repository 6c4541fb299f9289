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

/// Schlick's approximation of the Fresnel reflectance at an interface from index `etaI` into
/// `etaR`: F0 + (1 − F0)(1 − cos θ)^5 with F0 = ((ηi − ηr)/(ηi + ηr))², `cosIncidence` = cos θi.
double schlick(double cosIncidence, double etaI, double etaR);

/// The weights of the secondary rays in SPEC's local + kr·I(reflected) + kt·I(transmitted):
/// kr, and kt filtered by the transmission colour; on total internal reflection all of kt goes
/// to the reflected ray and none is transmitted. Under `fresnel: schlick` (only when the
/// material asks) the Fresnel factor `fresnel` = F(θ) splits them instead: (kr + kt)·F
/// reflected, kt·(1 − F)·Tc transmitted.
struct SecondaryWeights {
    Rgb reflected{0.0};
    Rgb transmitted{0.0};
};
SecondaryWeights secondaryWeights(const Material& material, bool totalInternalReflection,
                                  double fresnel = 0.0);

/// What a surface of `material` with opacity d = `opacity` lets through to a shadow ray
/// (no bending, no caustics): (1 − d) + d·kt·Tc; 0 for an opaque, non-transmitting one.
Rgb shadowTransmittance(const Material& material, double opacity);

}  // namespace illum
