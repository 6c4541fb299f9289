// SPDX-License-Identifier: Apache-2.0
#pragma once

// Mirror reflection and Snell refraction (docs/model.md §7).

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

/// The weights of the secondary rays (SPEC §7.3) in local + kr·I(reflected) + kt·I(transmitted):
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

/// What a ray meets at the surface of a material with kr or kt (SPEC §7.2–7.4): the side it
/// comes from, the normal it sees, the mirror and the refracted directions and the weights of
/// the rays that continue from there. The renderer traces those rays; this only decides them.
struct InterfaceRays {
    bool entering = true;   ///< the ray comes from outside (against the outward normal)
    Vec3 facing{0.0};       ///< the normal on the incident side, that bends the rays
    Vec3 offsetSide{0.0};   ///< the geometric normal on the incident side
    Vec3 reflected{0.0};    ///< the mirror direction about `facing`
    Vec3 transmitted{0.0};  ///< the refracted unit direction (kt > 0, no TIR), else 0
    double eta = 1.0;       ///< ηi/ηr of the refraction (1 without kt)
    bool totalInternalReflection = false;
    double fresnel = 0.0;      ///< F(θ) under `fresnel: schlick`, else 0
    SecondaryWeights weights;  ///< of the reflected and the transmitted ray
};

/// The interface a ray along unit `direction` meets on a surface of `material` whose outward
/// geometric normal is `outward` and outward shading normal `shadingOutward` (a smooth mesh's
/// interpolated one), with the outside medium of index `outsideIor`:
/// - the side comes from the geometric normal, the bending from the shading normal (turned
///   to the geometric one where it leans past the ray);
/// - SPEC §7.2: entering, η = η_outside/η_material; leaving swaps ηi and ηr and flips N;
/// - under Schlick, cos θ is taken on the less dense side (the larger of θi and θt), so that
///   F reaches 1 at the critical angle.
InterfaceRays interfaceRays(const Vec3& direction, const Vec3& outward, const Vec3& shadingOutward,
                            const Material& material, double outsideIor);

/// What a surface of `material` with opacity d = `opacity` lets through to a shadow ray
/// (no bending, no caustics): (1 − d) + d·kt·Tc; 0 for an opaque, non-transmitting one.
Rgb shadowTransmittance(const Material& material, double opacity);

}  // namespace illum
