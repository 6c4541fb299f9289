// SPDX-License-Identifier: Apache-2.0
#include "illum/scene/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace illum {

namespace {

glm::dvec3 positionOf(const TriangleMesh& m, std::uint32_t v) {
    const std::size_t at = 3 * static_cast<std::size_t>(v);
    return {m.positions[at], m.positions[at + 1], m.positions[at + 2]};
}

// Twice the area times the unit normal.
glm::dvec3 areaNormal(const TriangleMesh& m, std::size_t triangle) {
    const glm::dvec3 a = positionOf(m, m.indices[3 * triangle]);
    const glm::dvec3 b = positionOf(m, m.indices[3 * triangle + 1]);
    const glm::dvec3 c = positionOf(m, m.indices[3 * triangle + 2]);
    return glm::cross(b - a, c - a);
}

void pushVec(std::vector<float>& out, const glm::dvec3& v) {
    out.push_back(static_cast<float>(v.x));
    out.push_back(static_cast<float>(v.y));
    out.push_back(static_cast<float>(v.z));
}

bool isDegenerate(const TriangleMesh& mesh, std::size_t triangle) {
    const double area = glm::length(areaNormal(mesh, triangle));
    return !(area > 0.0) || !std::isfinite(area);
}

}  // namespace

void removeDegenerate(TriangleMesh& mesh) {
    std::size_t kept = 0;
    const std::size_t count = mesh.triangleCount();
    for (std::size_t t = 0; t < count; ++t) {
        if (isDegenerate(mesh, t)) {
            ++mesh.skippedDegenerate;
            continue;
        }
        for (int k = 0; k < 3; ++k) mesh.indices[3 * kept + k] = mesh.indices[3 * t + k];
        if (!mesh.faceGroup.empty()) mesh.faceGroup[kept] = mesh.faceGroup[t];
        ++kept;
    }
    mesh.indices.resize(3 * kept);
    if (!mesh.faceGroup.empty()) mesh.faceGroup.resize(kept);
}

bool anyDegenerate(const TriangleMesh& mesh) {
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, mesh.triangleCount(), std::size_t{1} << 14), false,
        [&](const tbb::blocked_range<std::size_t>& r, bool found) {
            for (std::size_t t = r.begin(); t != r.end() && !found; ++t)
                found = isDegenerate(mesh, t);
            return found;
        },
        [](bool a, bool b) { return a || b; });
}

void computeNormals(TriangleMesh& mesh, double creaseDegrees) {
    if (!mesh.normals.empty()) return;
    const std::size_t vertices = mesh.vertexCount();
    const std::size_t triangles = mesh.triangleCount();
    std::vector<glm::dvec3> faceNormal(triangles);
    for (std::size_t t = 0; t < triangles; ++t) faceNormal[t] = areaNormal(mesh, t);

    // The faces around each vertex, as compressed rows.
    std::vector<std::uint32_t> start(vertices + 1, 0);
    for (std::uint32_t v : mesh.indices) ++start[v + 1];
    for (std::size_t v = 0; v < vertices; ++v) start[v + 1] += start[v];
    std::vector<std::uint32_t> faces(mesh.indices.size());
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t c = 0; c < mesh.indices.size(); ++c)
        faces[fill[mesh.indices[c]]++] = static_cast<std::uint32_t>(c / 3);

    const double cosCrease = std::cos(creaseDegrees * std::numbers::pi / 180.0);
    std::vector<float> normals(3 * vertices, 0.0f);
    std::vector<bool> used(vertices, false);
    // Vertices added by splitting, keyed by (original vertex, its normal's bits).
    std::map<std::pair<std::uint32_t, std::array<float, 3>>, std::uint32_t> split;
    for (std::size_t c = 0; c < mesh.indices.size(); ++c) {
        const std::uint32_t v = mesh.indices[c];
        const glm::dvec3 own = glm::normalize(faceNormal[c / 3]);
        glm::dvec3 sum(0.0);
        for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
            const glm::dvec3& other = faceNormal[faces[i]];
            if (glm::dot(own, glm::normalize(other)) >= cosCrease) sum += other;
        }
        const glm::dvec3 n = glm::length(sum) > 0.0 ? glm::normalize(sum) : own;
        const std::array<float, 3> bits = {static_cast<float>(n.x), static_cast<float>(n.y),
                                           static_cast<float>(n.z)};
        const std::size_t at = 3 * static_cast<std::size_t>(v);
        if (!used[v]) {
            used[v] = true;
            std::copy(bits.begin(), bits.end(), normals.begin() + static_cast<std::ptrdiff_t>(at));
            continue;
        }
        if (normals[at] == bits[0] && normals[at + 1] == bits[1] && normals[at + 2] == bits[2])
            continue;
        // A corner across a crease: its own copy of the vertex.
        const auto [it, added] =
            split.try_emplace({v, bits}, static_cast<std::uint32_t>(mesh.vertexCount()));
        if (added) {
            for (int k = 0; k < 3; ++k) mesh.positions.push_back(mesh.positions[at + k]);
            if (!mesh.uvs.empty()) {
                const std::size_t uv = 2 * static_cast<std::size_t>(v);
                mesh.uvs.push_back(mesh.uvs[uv]);
                mesh.uvs.push_back(mesh.uvs[uv + 1]);
            }
            if (!mesh.colors.empty())
                for (int k = 0; k < 3; ++k) mesh.colors.push_back(mesh.colors[at + k]);
            normals.insert(normals.end(), bits.begin(), bits.end());
        }
        mesh.indices[c] = it->second;
    }
    mesh.normals = std::move(normals);
}

TriangleMesh makeIcosphere(int subdivisions) {
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<glm::dvec3> p = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                                 {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                                 {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
    for (auto& v : p) v = glm::normalize(v);
    std::vector<std::uint32_t> tri = {0, 11, 5, 0, 5,  1,  0,  1,  7,  0,  7, 10, 0, 10, 11,
                                      1, 5,  9, 5, 11, 4,  11, 10, 2,  10, 7, 6,  7, 1,  8,
                                      3, 9,  4, 3, 4,  2,  3,  2,  6,  3,  6, 8,  3, 8,  9,
                                      4, 9,  5, 2, 4,  11, 6,  2,  10, 8,  6, 7,  9, 8,  1};
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middle;
        const auto mid = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            const auto [it, added] = middle.try_emplace(key, static_cast<std::uint32_t>(p.size()));
            if (added) p.push_back(glm::normalize(p[a] + p[b]));
            return it->second;
        };
        std::vector<std::uint32_t> next;
        next.reserve(tri.size() * 4);
        for (std::size_t t = 0; t < tri.size(); t += 3) {
            const std::uint32_t a = tri[t], b = tri[t + 1], c = tri[t + 2];
            const std::uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
            next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        tri = std::move(next);
    }
    TriangleMesh mesh;
    for (const auto& v : p) {
        pushVec(mesh.positions, v);
        pushVec(mesh.normals, v);
        // Equirectangular uv, for textures.
        mesh.uvs.push_back(static_cast<float>(0.5 + std::atan2(v.z, v.x) / (2 * std::numbers::pi)));
        mesh.uvs.push_back(
            static_cast<float>(0.5 + std::asin(std::clamp(v.y, -1.0, 1.0)) / std::numbers::pi));
    }
    mesh.indices = std::move(tri);
    return mesh;
}

TriangleMesh makeTorus(double major, double minor, int segments, int sides) {
    TriangleMesh mesh;
    const double tau = 2.0 * std::numbers::pi;
    for (int i = 0; i <= segments; ++i) {
        const double a = tau * i / segments;
        const glm::dvec3 ring(std::cos(a), 0.0, -std::sin(a));
        for (int j = 0; j <= sides; ++j) {
            const double b = tau * j / sides;
            const glm::dvec3 n = std::cos(b) * ring + glm::dvec3(0.0, std::sin(b), 0.0);
            pushVec(mesh.positions, major * ring + minor * n);
            pushVec(mesh.normals, n);
            mesh.uvs.push_back(static_cast<float>(static_cast<double>(i) / segments));
            mesh.uvs.push_back(static_cast<float>(static_cast<double>(j) / sides));
        }
    }
    const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * (sides + 1) + j); };
    for (int i = 0; i < segments; ++i) {
        for (int j = 0; j < sides; ++j) {
            mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1),
                                                     at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    }
    return mesh;
}

TriangleMesh makeCube() {
    TriangleMesh mesh;
    // Each face: its normal and two in-plane axes (u, v) with u × v = n.
    const glm::dvec3 axes[6][3] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
    for (const auto& [n, u, v] : axes) {
        const auto base = static_cast<std::uint32_t>(mesh.vertexCount());
        for (const auto& [su, sv] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
            pushVec(mesh.positions, n + static_cast<double>(su) * u + static_cast<double>(sv) * v);
            pushVec(mesh.normals, n);
            mesh.uvs.push_back(su > 0 ? 1.0f : 0.0f);
            mesh.uvs.push_back(sv > 0 ? 1.0f : 0.0f);
        }
        mesh.indices.insert(mesh.indices.end(),
                            {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return mesh;
}

}  // namespace illum
