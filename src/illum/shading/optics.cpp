// SPDX-License-Identifier: Apache-2.0
#include "illum/shading/optics.h"

#include <algorithm>
#include <cmath>

namespace illum {

Vec3 reflect(const Vec3& d, const Vec3& n) { return d - 2.0 * glm::dot(d, n) * n; }

std::optional<Vec3> refract(const Vec3& d, const Vec3& n, double eta) {
    // SPEC §7.2: T = ηD + (ηc − sqrt(1 − η²(1 − c²)))N, c = −N·D
    const double c = -glm::dot(n, d);
    const double k = 1.0 - eta * eta * (1.0 - c * c);
    if (k < 0.0) return std::nullopt;  // total internal reflection
    return eta * d + (eta * c - std::sqrt(k)) * n;
}

double schlick(double cosIncidence, double etaI, double etaR) {
    const double r0 = (etaI - etaR) / (etaI + etaR);
    const double f0 = r0 * r0;
    const double m = 1.0 - std::clamp(cosIncidence, 0.0, 1.0);
    return f0 + (1.0 - f0) * m * m * m * m * m;
}

SecondaryWeights secondaryWeights(const Material& m, bool totalInternalReflection, double fresnel) {
    if (totalInternalReflection) return {m.reflection + m.transmission, Rgb(0.0)};
    if (m.fresnel == FresnelMode::schlick)
        return {(m.reflection + m.transmission) * fresnel,
                m.transmission * (1.0 - fresnel) * m.transmissionColor};
    return {m.reflection, m.transmission * m.transmissionColor};
}

InterfaceRays interfaceRays(const Vec3& direction, const Vec3& outward, const Vec3& shadingOutward,
                            const Material& m, double outsideIor) {
    InterfaceRays r;
    r.entering = glm::dot(direction, outward) < 0.0;
    r.facing = r.entering ? shadingOutward : -shadingOutward;  // the incident side
    if (glm::dot(r.facing, direction) > 0.0) r.facing = r.entering ? outward : -outward;
    r.offsetSide = r.entering ? outward : -outward;
    r.reflected = reflect(direction, r.facing);
    const double etaI = r.entering ? outsideIor : m.ior;
    const double etaR = r.entering ? m.ior : outsideIor;
    const bool transmits = m.transmission != Rgb(0.0);
    if (transmits) {
        // SPEC §7.2: a ray leaving an object swaps ηi and ηr and flips N.
        r.eta = etaI / etaR;
        if (const auto t = refract(direction, r.facing, r.eta)) {
            r.transmitted = glm::normalize(*t);
        } else {
            r.totalInternalReflection = true;
        }
    }
    if (m.fresnel == FresnelMode::schlick) {
        // SPEC §7.4: cos θ on the less dense side, the larger angle (θt when leaving glass).
        double c = -glm::dot(direction, r.facing);
        if (etaI > etaR && !r.totalInternalReflection && transmits)
            c = -glm::dot(r.transmitted, r.facing);
        r.fresnel = schlick(std::abs(c), etaI, etaR);
    }
    r.weights = secondaryWeights(m, r.totalInternalReflection, r.fresnel);
    return r;
}

Rgb shadowTransmittance(const Material& m, double opacity) {
    return (1.0 - opacity) + opacity * m.transmission * m.transmissionColor;
}

}  // namespace illum
