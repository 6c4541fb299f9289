#include "illum/shading/optics.h"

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

SecondaryWeights secondaryWeights(const Material& m, bool totalInternalReflection) {
    if (totalInternalReflection) return {m.reflection + m.transmission, Rgb(0.0)};
    return {m.reflection, m.transmission * m.transmissionColor};
}

}  // namespace illum
