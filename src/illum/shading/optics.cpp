#include "illum/shading/optics.h"

#include <algorithm>
#include <cmath>

namespace illum {

Vec3 reflect(const Vec3& d, const Vec3& n) { return d - 2.0 * glm::dot(d, n) * n; }

std::optional<Vec3> refract(const Vec3& d, const Vec3& n, double eta) {
    // SPEC: T = ηD + (ηc − sqrt(1 − η²(1 − c²)))N, c = −N·D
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

Rgb shadowTransmittance(const Material& m, double opacity) {
    return (1.0 - opacity) + opacity * m.transmission * m.transmissionColor;
}

}  // namespace illum
