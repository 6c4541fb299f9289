// SPDX-License-Identifier: Apache-2.0
#pragma once

// The lecture's local illumination model (docs/model.md §3), as pure functions.
// Nothing here knows about rays, files or threads: callers hand in a surface point, its
// material, the lights and the viewer, and get back a breakdown of every term.

#include <span>

#include <array>

#include "illum/math/vec.h"
#include "illum/util/enum_names.h"

namespace illum {

enum class SpecularModel { phong, blinn };
enum class AttenuationMode { none, linear, quadratic, polynomial };
enum class LightType { point, directional, spot };
/// How the secondary-ray weights are chosen: constants kr, kt (SPEC §7.3), or Schlick's
/// approximation of the Fresnel factor F(θ) = F0 + (1 − F0)(1 − cos θ)^5.
enum class FresnelMode { none, schlick };
/// The specular coefficient: the constant ks, or the lecture's W(θ) as
/// W(θ) = ks + (1 − ks)(1 − cos θ)^5 with θ the light's angle of incidence (cos θ = N·L).
enum class SpecularWeight { constant, schlick };

template <>
struct EnumNames<SpecularModel> {
    static constexpr std::array<EnumName<SpecularModel>, 2> kTable = {
        {{SpecularModel::phong, "phong"}, {SpecularModel::blinn, "blinn"}}};
};
template <>
struct EnumNames<AttenuationMode> {
    static constexpr std::array<EnumName<AttenuationMode>, 4> kTable = {
        {{AttenuationMode::none, "none"},
         {AttenuationMode::linear, "linear"},
         {AttenuationMode::quadratic, "quadratic"},
         {AttenuationMode::polynomial, "polynomial"}}};
};
template <>
struct EnumNames<LightType> {
    static constexpr std::array<EnumName<LightType>, 3> kTable = {
        {{LightType::point, "point"},
         {LightType::directional, "directional"},
         {LightType::spot, "spot"}}};
};
template <>
struct EnumNames<FresnelMode> {
    static constexpr std::array<EnumName<FresnelMode>, 2> kTable = {
        {{FresnelMode::none, "none"}, {FresnelMode::schlick, "schlick"}}};
};
template <>
struct EnumNames<SpecularWeight> {
    static constexpr std::array<EnumName<SpecularWeight>, 2> kTable = {
        {{SpecularWeight::constant, "constant"}, {SpecularWeight::schlick, "schlick"}}};
};

/// A material of the improved model: I = ka·Ia·Od + f_att·Ip·[kd·Od·(N·L) + ks·Os·(R·V)^n].
/// Every coefficient is per channel; a scalar is the same value in every channel.
struct Material {
    Rgb ambient{0.5};    ///< ka, ≥ 0 (files: defaults to kd, "Ka e Kd são vulgarmente iguais")
    Rgb diffuse{0.5};    ///< kd, ≥ 0
    Rgb specular{0.0};   ///< ks, ≥ 0
    Rgb shininess{1.0};  ///< n, ≥ 0 (0 gives (·)^0 = 1 wherever N·L > 0)
    Rgb diffuseColor{1.0};       ///< Od, ≥ 0
    Rgb specularColor{1.0};      ///< Os, ≥ 0
    Rgb reflection{0.0};         ///< kr: weight of the mirror-reflected ray, ≥ 0
    Rgb transmission{0.0};       ///< kt: weight of the refracted ray, ≥ 0
    Rgb transmissionColor{1.0};  ///< filters the refracted ray, ≥ 0
    double ior = 1.5;            ///< ηr, the material's refractive index, > 0
    Rgb emission{0.0};           ///< Ke: light the surface gives off itself, ≥ 0 (OBJ/MTL)
    /// d: the surface's opacity in [0, 1]; below 1 the colour is d·local + (1 − d)·I(the ray
    /// continued straight through) (MTL's dissolve).
    double opacity = 1.0;
    FresnelMode fresnel = FresnelMode::none;
    SpecularWeight specularWeight = SpecularWeight::constant;
};

/// A light source. Point and spot lights have a position; directional and spot lights a
/// direction, which is the way their light travels (unit length).
struct Light {
    LightType type = LightType::point;
    Vec3 position{0.0};
    Vec3 direction{0.0, -1.0, 0.0};
    Rgb intensity{1.0};  ///< Ip, ≥ 0
    AttenuationMode attenuation = AttenuationMode::none;
    double constant = 1.0;         ///< kc of the polynomial mode, ≥ 0
    double linear = 0.0;           ///< kl of the polynomial mode, ≥ 0
    double quadratic = 0.0;        ///< kq of the polynomial mode, ≥ 0
    double cutoffDegrees = 180.0;  ///< spot cone half-angle, in (0, 180]
    double spotExponent = 0.0;     ///< spot falloff exponent, ≥ 0
};

/// The observer: at a position (local viewer) or infinitely far, looking along `direction`
/// (unit length), in which case V = −direction everywhere.
struct Viewer {
    bool infinite = false;
    Vec3 position{0.0};
    Vec3 direction{0.0, 0.0, -1.0};
};

/// Which terms the model sums and which specular formula it uses.
struct ModelOptions {
    SpecularModel specularModel = SpecularModel::phong;
    bool ambient = true;
    bool diffuse = true;
    bool specular = true;
};

/// The shaded point: position and unit normal facing the side the viewer is on.
struct SurfacePoint {
    Vec3 position{0.0};
    Vec3 normal{0.0, 1.0, 0.0};
};

/// One light's contribution with every intermediate quantity, for sums and for explanations.
struct LightTerms {
    Vec3 toLight{0.0};         ///< L
    Vec3 reflected{0.0};       ///< R = 2N(N·L) − L
    Vec3 halfway{0.0};         ///< H = (L + V)/|L + V|
    double distance = 0.0;     ///< d; +infinity for a directional light
    double attenuation = 1.0;  ///< f_att, the spot factor included
    double spot = 1.0;         ///< the spot factor alone (1 for other lights)
    double nDotL = 0.0;        ///< N·L, unclamped
    double rDotV = 0.0;        ///< R·V, unclamped
    double nDotH = 0.0;        ///< N·H, unclamped
    Rgb diffuse{0.0};          ///< f_att·Ip·kd·Od·max(N·L, 0), times the light's visibility
    Rgb specular{0.0};         ///< f_att·Ip·ks·Os·max(R·V or N·H, 0)^n, zero where N·L ≤ 0
};

/// The sums over all lights, and the total I = ambient + diffuse + specular.
struct Breakdown {
    Vec3 toViewer{0.0};  ///< V
    Rgb ambient{0.0};
    Rgb diffuse{0.0};
    Rgb specular{0.0};
    Rgb emission{0.0};  ///< Ke, the material's own light (0 for the lecture's materials)
    Rgb total{0.0};
};

/// V at `point`: towards a local viewer, or −direction for an infinite one.
Vec3 toViewer(const Viewer& viewer, const Vec3& point);

/// SPEC §3.1: ambient = ka·Ia·Od (never attenuated).
Rgb ambientTerm(const Material& material, const Rgb& ambientIntensity);

/// SPEC §4.1: f_att for a positional light at distance d (> 0): 1, 1/d, 1/d² or
/// min(1, 1/(kc + kl·d + kq·d²)).
double distanceAttenuation(const Light& light, double distance);

/// SPEC §4.3: OpenGL's spot factor max(−L·S, 0)^exponent inside the cone, 0 outside; 1 for
/// lights that are not spots. `toLight` is L, unit length.
double spotFactor(const Light& light, const Vec3& toLight);

/// How much of the breakdown to compute: `full` fills every field of LightTerms; `sums` only
/// what the total needs (a renderer's inner loop): N·H is left 0 under Phong, R·V under Blinn.
enum class Detail { full, sums };

/// One light's diffuse and specular terms at `surface`, seen from direction `toViewer` (V).
/// `visibility` scales the light (1 = unshadowed). A light at the point itself contributes 0.
LightTerms lightTerms(const SurfacePoint& surface, const Vec3& toViewer, const Material& material,
                      const Light& light, SpecularModel specularModel,
                      const Rgb& visibility = Rgb(1.0), Detail detail = Detail::full);

/// The whole model at one point seen from direction `toViewer` (V, unit): ambient + Σ lights
/// (diffuse + specular), honouring the term switches in `options`. `visibility` is empty
/// (every light visible) or one factor per light. `perLight` is empty or receives one full
/// LightTerms per light; nothing is allocated.
Breakdown shade(const SurfacePoint& surface, const Vec3& toViewer, const Material& material,
                const Rgb& ambientIntensity, std::span<const Light> lights,
                const ModelOptions& options, std::span<const Rgb> visibility = {},
                std::span<LightTerms> perLight = {});

/// The same with V taken from `viewer` (local or infinite).
Breakdown shade(const SurfacePoint& surface, const Viewer& viewer, const Material& material,
                const Rgb& ambientIntensity, std::span<const Light> lights,
                const ModelOptions& options, std::span<const Rgb> visibility = {},
                std::span<LightTerms> perLight = {});

}  // namespace illum
