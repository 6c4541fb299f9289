// SPDX-License-Identifier: Apache-2.0
#pragma once

// Scene S2 of bench/README.md: a bumpy tube around a (2,3) torus knot, 2000 × 250 quads
// split into 1,000,000 triangles over 500,000 vertices with area-weighted normals, tilted 35° about
// x. Shared by make_s2 (which writes the OBJ, POV-Ray and scene files) and illum_bench.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace s2 {

struct Mesh {
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec3> normals;
    std::vector<std::uint32_t> indices;
};

inline Mesh make(int along = 2000, int around = 250) {
    const double tau = 2.0 * std::numbers::pi;
    const auto knot = [](double t) {
        return 1.25 * glm::dvec3((2.0 + std::cos(3.0 * t)) * std::cos(2.0 * t),
                                 (2.0 + std::cos(3.0 * t)) * std::sin(2.0 * t), -std::sin(3.0 * t));
    };
    Mesh m;
    m.positions.resize(static_cast<std::size_t>(along) * around);
    for (int i = 0; i < along; ++i) {
        const double t = tau * i / along;
        const glm::dvec3 c = knot(t);
        const glm::dvec3 d = glm::normalize(knot(t + 1e-4) - knot(t - 1e-4));
        const glm::dvec3 a = glm::normalize(glm::cross(d, glm::dvec3(0, 0, 1)));
        const glm::dvec3 b = glm::cross(d, a);
        for (int j = 0; j < around; ++j) {
            const double u = static_cast<double>(i) / along, v = static_cast<double>(j) / around;
            const double r =
                0.52 * (1.0 + 0.12 * std::sin(tau * 60.0 * u) * std::sin(tau * 10.0 * v));
            const double th = tau * v;
            m.positions[static_cast<std::size_t>(i) * around + j] =
                c + r * (std::cos(th) * a + std::sin(th) * b);
        }
    }
    for (int i = 0; i < along; ++i) {
        for (int j = 0; j < around; ++j) {
            const auto at = [&](int ii, int jj) {
                return static_cast<std::uint32_t>((ii % along) * around + (jj % around));
            };
            const std::uint32_t q[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
            // Counter-clockwise seen from outside: outward normals, back faces culled by GL.
            m.indices.insert(m.indices.end(), {q[0], q[2], q[1], q[0], q[3], q[2]});
        }
    }
    m.normals.assign(m.positions.size(), glm::dvec3(0.0));
    for (std::size_t f = 0; f < m.indices.size(); f += 3) {
        const glm::dvec3& p0 = m.positions[m.indices[f]];
        const glm::dvec3 e =
            glm::cross(m.positions[m.indices[f + 1]] - p0, m.positions[m.indices[f + 2]] - p0);
        for (int k = 0; k < 3; ++k) m.normals[m.indices[f + k]] += e;
    }
    // Tilt 35° about x.
    const double ca = std::cos(35.0 * std::numbers::pi / 180.0);
    const double sa = std::sin(35.0 * std::numbers::pi / 180.0);
    const auto tilt = [&](const glm::dvec3& q) {
        return glm::dvec3(q.x, ca * q.y - sa * q.z, sa * q.y + ca * q.z);
    };
    for (auto& p : m.positions) p = tilt(p);
    for (auto& n : m.normals) n = tilt(glm::normalize(n));
    return m;
}

}  // namespace s2
