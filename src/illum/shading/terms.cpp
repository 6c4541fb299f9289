#include "illum/shading/terms.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace illum {

Vec3 toViewer(const Viewer& viewer, const Vec3& point) {
    if (viewer.infinite) return -safeNormalize(viewer.direction);
    return safeNormalize(viewer.position - point);
}

Rgb ambientTerm(const Material& material, const Rgb& ambientIntensity) {
    // SPEC: ambient — ka·Iaλ·Odλ
    return material.ambient * ambientIntensity * material.diffuseColor;
}

double distanceAttenuation(const Light& light, double distance) {
    switch (light.attenuation) {
        case AttenuationMode::none:
            return 1.0;  // "denominador 1"
        case AttenuationMode::linear:
            return 1.0 / distance;  // unclamped, as in the lecture
        case AttenuationMode::quadratic:
            return 1.0 / (distance * distance);  // unclamped, as in the lecture
        case AttenuationMode::polynomial: {
            // f_att = min(1, 1/(kc + kl·d + kq·d²)); a zero denominator gives +inf, so 1.
            const double denominator =
                light.constant + light.linear * distance + light.quadratic * distance * distance;
            return std::min(1.0, 1.0 / denominator);
        }
    }
    return 1.0;
}

double spotFactor(const Light& light, const Vec3& toLight) {
    // A cut-off of 180° is OpenGL's "no cone": the light shines everywhere, unweighted.
    if (light.type != LightType::spot || light.cutoffDegrees >= 180.0) return 1.0;
    // OpenGL: −L·S is the cosine between the spot axis and the direction to the point.
    const double cosAngle = -glm::dot(toLight, safeNormalize(light.direction));
    const double cosCutoff = std::cos(light.cutoffDegrees * (M_PI / 180.0));
    if (cosAngle < cosCutoff) return 0.0;
    return std::pow(std::max(cosAngle, 0.0), light.spotExponent);
}

LightTerms lightTerms(const SurfacePoint& surface, const Vec3& toViewer, const Material& material,
                      const Light& light, SpecularModel specularModel, const Rgb& visibility) {
    LightTerms terms;
    const Vec3& n = surface.normal;
    if (light.type == LightType::directional) {
        terms.toLight = -safeNormalize(light.direction);
        terms.distance = std::numeric_limits<double>::infinity();
        terms.attenuation = 1.0;  // SPEC: directional lights have f_att = 1
    } else {
        const Vec3 offset = light.position - surface.position;
        terms.distance = glm::length(offset);
        if (!(terms.distance > 0.0)) {
            // A light at the shaded point itself has no direction: it contributes nothing.
            terms.attenuation = 0.0;
            return terms;
        }
        terms.toLight = offset / terms.distance;
        terms.spot = spotFactor(light, terms.toLight);
        terms.attenuation = distanceAttenuation(light, terms.distance) * terms.spot;
    }
    const Vec3& l = terms.toLight;
    const Vec3& v = toViewer;
    terms.nDotL = glm::dot(n, l);
    terms.reflected = 2.0 * n * terms.nDotL - l;  // SPEC: R = 2N(N·L) − L
    terms.halfway = safeNormalize(l + v);         // SPEC: H = (L + V)/|L + V|
    terms.rDotV = glm::dot(terms.reflected, v);
    terms.nDotH = glm::dot(n, terms.halfway);

    if (terms.nDotL <= 0.0) return terms;  // no diffuse and, SPEC, no highlight from behind

    const Rgb incoming = terms.attenuation * light.intensity * visibility;  // f_att·Ipλ
    // SPEC: diffuse (Lambert) — f_att·Ipλ·kd·Odλ·max(N·L, 0)
    terms.diffuse = incoming * material.diffuse * material.diffuseColor * terms.nDotL;
    // SPEC: specular — Phong max(R·V, 0)^nλ or Blinn max(N·H, 0)^nλ, per channel exponent.
    const double cosAlpha =
        std::max(specularModel == SpecularModel::phong ? terms.rDotV : terms.nDotH, 0.0);
    const Rgb highlight(std::pow(cosAlpha, material.shininess.r),
                        std::pow(cosAlpha, material.shininess.g),
                        std::pow(cosAlpha, material.shininess.b));
    terms.specular = incoming * material.specular * material.specularColor * highlight;
    return terms;
}

Breakdown shade(const SurfacePoint& surface, const Viewer& viewer, const Material& material,
                const Rgb& ambientIntensity, std::span<const Light> lights,
                const ModelOptions& options, std::span<const Rgb> visibility,
                std::span<LightTerms> perLight) {
    Breakdown result;
    result.toViewer = toViewer(viewer, surface.position);
    if (options.ambient) result.ambient = ambientTerm(material, ambientIntensity);
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const Rgb lightVisibility = visibility.empty() ? Rgb(1.0) : visibility[i];
        LightTerms terms = lightTerms(surface, result.toViewer, material, lights[i],
                                      options.specularModel, lightVisibility);
        if (!options.diffuse) terms.diffuse = Rgb(0.0);
        if (!options.specular) terms.specular = Rgb(0.0);
        result.diffuse += terms.diffuse;
        result.specular += terms.specular;
        if (!perLight.empty()) perLight[i] = terms;
    }
    // SPEC: I = ambient + Σ_lights (diffuse + specular)
    result.total = result.ambient + result.diffuse + result.specular;
    return result;
}

}  // namespace illum
