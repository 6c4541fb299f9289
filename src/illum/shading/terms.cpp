// SPDX-License-Identifier: Apache-2.0
#include "illum/shading/terms.h"

#include "illum/shading/terms_core.h"

namespace illum {

namespace {

V3<double> toV3(const Vec3& v) { return {v.x, v.y, v.z}; }
Vec3 toVec3(const V3<double>& v) { return {v.x, v.y, v.z}; }

LightTerms toLightTerms(const LightTermsT<double>& t) {
    LightTerms out;
    out.toLight = toVec3(t.toLight);
    out.reflected = toVec3(t.reflected);
    out.halfway = toVec3(t.halfway);
    out.distance = t.distance;
    out.attenuation = t.attenuation;
    out.spot = t.spot;
    out.nDotL = t.nDotL;
    out.rDotV = t.rDotV;
    out.nDotH = t.nDotH;
    out.diffuse = toVec3(t.diffuse);
    out.specular = toVec3(t.specular);
    return out;
}

}  // namespace

Vec3 toViewer(const Viewer& viewer, const Vec3& point) {
    if (viewer.infinite) return -safeNormalize(viewer.direction);
    return safeNormalize(viewer.position - point);
}

Rgb ambientTerm(const Material& material, const Rgb& ambientIntensity) {
    // SPEC §3.1: ambient — ka·Iaλ·Odλ (never attenuated)
    return material.ambient * ambientIntensity * material.diffuseColor;
}

double distanceAttenuation(const Light& light, double distance) {
    return distanceAttenuationT(light, distance);
}

double spotFactor(const Light& light, const Vec3& toLight) {
    return spotFactorT(light, toV3(toLight));
}

LightTerms lightTerms(const SurfacePoint& surface, const Vec3& toViewer, const Material& material,
                      const Light& light, SpecularModel specularModel, const Rgb& visibility,
                      Detail detail) {
    return toLightTerms(lightTermsT(toV3(surface.position), toV3(surface.normal), toV3(toViewer),
                                    material, light, specularModel, toV3(visibility), detail));
}

Breakdown shade(const SurfacePoint& surface, const Vec3& toViewer, const Material& material,
                const Rgb& ambientIntensity, std::span<const Light> lights,
                const ModelOptions& options, std::span<const Rgb> visibility,
                std::span<LightTerms> perLight) {
    Breakdown result;
    result.toViewer = toViewer;
    const auto visibilityOf = [&](std::size_t i) {
        return visibility.empty() ? V3<double>{1.0, 1.0, 1.0} : toV3(visibility[i]);
    };
    const auto keep = [&](std::size_t i, const LightTermsT<double>& t) {
        if (!perLight.empty()) perLight[i] = toLightTerms(t);
    };
    const SumsT<double> sums = shadeT<double>(
        toV3(surface.position), toV3(surface.normal), toV3(toViewer), material, ambientIntensity,
        lights, options, visibilityOf, perLight.empty() ? Detail::sums : Detail::full, keep);
    result.ambient = toVec3(sums.ambient);
    result.diffuse = toVec3(sums.diffuse);
    result.specular = toVec3(sums.specular);
    result.emission = toVec3(sums.emission);
    result.total = toVec3(sums.total);
    return result;
}

Breakdown shade(const SurfacePoint& surface, const Viewer& viewer, const Material& material,
                const Rgb& ambientIntensity, std::span<const Light> lights,
                const ModelOptions& options, std::span<const Rgb> visibility,
                std::span<LightTerms> perLight) {
    return shade(surface, toViewer(viewer, surface.position), material, ambientIntensity, lights,
                 options, visibility, perLight);
}

}  // namespace illum
