// SPDX-License-Identifier: Apache-2.0
#include "illum/scene/shape_arrays.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace illum::detail {

namespace {

void addBox(const ObjectDescription& box, int object, TriangleSet& triangles) {
    const auto base = static_cast<unsigned>(triangles.vertices.size() / 3);
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec4 local((corner & 1) ? box.max.x : box.min.x,
                               (corner & 2) ? box.max.y : box.min.y,
                               (corner & 4) ? box.max.z : box.min.z, 1.0);
        const glm::dvec4 world = box.transform * local;
        for (int c = 0; c < 3; ++c) triangles.vertices.push_back(static_cast<float>(world[c]));
    }
    const glm::dvec4 middle = box.transform * glm::dvec4(0.5 * (box.min + box.max), 1.0);
    const Vec3 center(middle.x, middle.y, middle.z);
    // Two triangles per face, corners numbered by bits (x = 1, y = 2, z = 4).
    static constexpr unsigned kFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                              {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    const float* v = triangles.vertices.data();
    for (const auto& f : kFaces) {
        for (const auto& tri : {std::array<unsigned, 3>{f[0], f[1], f[2]},
                                std::array<unsigned, 3>{f[0], f[2], f[3]}}) {
            Vec3 p[3];
            for (int k = 0; k < 3; ++k) {
                const unsigned idx = base + tri[k];
                triangles.indices.push_back(idx);
                const std::size_t at = 3 * static_cast<std::size_t>(idx);
                p[k] = Vec3(v[at], v[at + 1], v[at + 2]);
            }
            Vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
            if (!(glm::length(n) > 0.0))
                throw Error(box.where, "the box is degenerate after its transform");
            // Outward, whatever the winding (a mirroring scale flips it): refraction needs to
            // know which side is inside.
            if (glm::dot(n, (p[0] + p[1] + p[2]) / 3.0 - center) < 0.0) n = -n;
            triangles.faceNormal.push_back(glm::normalize(n));
            triangles.material.push_back(box.material);
            triangles.object.push_back(object);
        }
    }
}

}  // namespace

double sceneScale(const Vec3& objectsLo, const Vec3& objectsHi, const Vec3& eye) {
    const Vec3 lo = glm::min(objectsLo, eye);
    const Vec3 hi = glm::max(objectsHi, eye);
    // Ray offsets scale with the scene: its size, or the size of its coordinates where those
    // are larger (float positions far from the origin are coarser), never a fixed epsilon.
    const double extent =
        std::max({glm::length(hi - lo), std::abs(lo.x), std::abs(lo.y), std::abs(lo.z),
                  std::abs(hi.x), std::abs(hi.y), std::abs(hi.z)});
    return extent > 0.0 && std::isfinite(extent) ? extent : 1.0;
}

void addShape(const ObjectDescription& o, int object, ShapeSets& sets) {
    switch (o.type) {
        case ObjectType::sphere: {
            SphereSet& s = sets.spheres;
            sets.box.grow(o.center - o.radius);
            sets.box.grow(o.center + o.radius);
            s.centerX.push_back(static_cast<float>(o.center.x));
            s.centerY.push_back(static_cast<float>(o.center.y));
            s.centerZ.push_back(static_cast<float>(o.center.z));
            s.radius.push_back(static_cast<float>(o.radius));
            s.center.push_back(o.center);
            s.radiusD.push_back(o.radius);
            s.material.push_back(o.material);
            s.object.push_back(object);
            sets.bounds.emplace_back(o.center, o.radius);
            break;
        }
        case ObjectType::plane:
            sets.box.grow(o.point);
            sets.planes->point.push_back(o.point);
            sets.planes->normal.push_back(o.normal);
            sets.planes->material.push_back(o.material);
            sets.planes->object.push_back(object);
            *sets.unbounded = true;
            break;
        case ObjectType::box: {
            TriangleSet& t = sets.triangles;
            const std::size_t first = t.vertices.size();
            addBox(o, object, t);
            BoxBounds one;
            for (std::size_t i = first; i < t.vertices.size(); i += 3) {
                const Vec3 v(t.vertices[i], t.vertices[i + 1], t.vertices[i + 2]);
                one.grow(v);
                sets.box.grow(v);
            }
            sets.bounds.emplace_back(0.5 * (one.lo + one.hi), 0.5 * glm::length(one.hi - one.lo));
            break;
        }
        case ObjectType::mesh:
            break;
    }
}

void addPointsAndLines(const ObjectDescription& o, int object, ShapeSets& sets) {
    const TriangleMesh& mesh = *o.mesh;
    if (mesh.points.empty() && mesh.segments.empty()) return;
    const auto world = [&](std::uint32_t v) {
        const std::size_t at = 3 * static_cast<std::size_t>(v);
        const glm::dvec4 w = o.transform * glm::dvec4(mesh.positions[at], mesh.positions[at + 1],
                                                      mesh.positions[at + 2], 1.0);
        return Vec3(w.x, w.y, w.z);
    };
    BoxBounds used;
    for (const std::uint32_t v : mesh.points) used.grow(world(v));
    for (const std::uint32_t v : mesh.segments) used.grow(world(v));
    const double diagonal = glm::length(used.hi - used.lo);
    // At least 10⁻⁶ of the coordinates' size and 10⁻¹² (a float sphere smaller than that is
    // below the precision of its own intersection: its radius squared underflows).
    const double magnitude =
        std::max({std::abs(used.lo.x), std::abs(used.lo.y), std::abs(used.lo.z),
                  std::abs(used.hi.x), std::abs(used.hi.y), std::abs(used.hi.z), diagonal});
    const bool sized = diagonal > 0.0 && std::isfinite(diagonal);
    const double wanted = o.pointRadius > 0.0 ? o.pointRadius
                          : sized             ? kDefaultPointRadius * diagonal
                                              : kDefaultPointRadius;
    const double radius =
        std::isfinite(magnitude) ? std::max({wanted, 1e-6 * magnitude, 1e-12}) : wanted;
    const auto materialOf = [&](const std::vector<std::uint32_t>& groups, std::size_t i) {
        if (o.groupMaterials.empty()) return o.material;
        const std::uint32_t g = groups.empty() ? 0u : groups[i];
        return g < o.groupMaterials.size() ? o.groupMaterials[g] : o.material;
    };
    const bool colored = !mesh.colors.empty();
    const auto push = [&](std::vector<float>& xyzr, std::vector<float>& colors, std::uint32_t v) {
        const Vec3 p = world(v);
        xyzr.insert(xyzr.end(), {static_cast<float>(p.x), static_cast<float>(p.y),
                                 static_cast<float>(p.z), static_cast<float>(radius)});
        if (colored) {
            const std::size_t at = 3 * static_cast<std::size_t>(v);
            colors.insert(colors.end(), &mesh.colors[at], &mesh.colors[at] + 3);
        }
        sets.box.grow(p - radius);
        sets.box.grow(p + radius);
    };
    for (std::size_t i = 0; i < mesh.points.size(); ++i) {
        push(sets.points.xyzr, sets.points.colors, mesh.points[i]);
        sets.points.material.push_back(materialOf(mesh.pointGroup, i));
        sets.points.object.push_back(object);
    }
    for (std::size_t s = 0; s < mesh.segmentCount(); ++s) {
        sets.lines.first.push_back(static_cast<unsigned>(sets.lines.xyzr.size() / 4));
        push(sets.lines.xyzr, sets.lines.colors, mesh.segments[2 * s]);
        push(sets.lines.xyzr, sets.lines.colors, mesh.segments[2 * s + 1]);
        sets.lines.material.push_back(materialOf(mesh.segmentGroup, s));
        sets.lines.object.push_back(object);
    }
    sets.bounds.emplace_back(0.5 * (used.lo + used.hi), 0.5 * diagonal + radius);
}

bool hasTriangles(const ObjectDescription& o) { return o.mesh && o.mesh->triangleCount() > 0; }

MeshSet meshSetOf(const SceneDescription& description, const ObjectDescription& o, int object) {
    if (!o.mesh) throw Error(o.where, "the mesh has no triangles");
    MeshSet m;
    m.source = o.mesh;
    m.object = object;
    m.mode = o.shading.value_or(description.shading);
    m.groupMaterials = o.groupMaterials;
    if (m.groupMaterials.empty()) m.groupMaterials.push_back(o.material);
    m.mirrored = glm::determinant(glm::dmat3(o.transform)) < 0.0;
    m.vertexCount = o.mesh->vertexCount();
    m.triangleCount = o.mesh->triangleCount();
    m.indices = o.mesh->indices.data();
    m.uvs = o.mesh->uvs.empty() ? nullptr : o.mesh->uvs.data();
    for (int g : m.groupMaterials)
        m.textured = m.textured || (static_cast<std::size_t>(g) < description.materialMaps.size() &&
                                    description.materialMaps[g].any());
    return m;
}

void worldSpace(const ObjectDescription& o, float* positions, MeshArrays& arrays, MeshSet& m) {
    const std::vector<float>& src = o.mesh->positions;
    const bool identity = o.transform == glm::dmat4(1.0);
    if (!positions) {
        m.positions = src.data();
    } else {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m.vertexCount, 4096),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                              for (std::size_t at = 3 * r.begin(); at < 3 * r.end(); at += 3) {
                                  if (identity) {
                                      for (int c = 0; c < 3; ++c) positions[at + c] = src[at + c];
                                      continue;
                                  }
                                  const glm::dvec4 w =
                                      o.transform *
                                      glm::dvec4(src[at], src[at + 1], src[at + 2], 1.0);
                                  for (int c = 0; c < 3; ++c)
                                      positions[at + c] = static_cast<float>(w[c]);
                              }
                          });
        m.positions = positions;
    }
    if (identity) {
        m.normals = o.mesh->normals.data();
    } else {
        const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(o.transform)));
        const std::vector<float>& n = o.mesh->normals;
        arrays.normals.resize(n.size());
        float* out = arrays.normals.data();
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, n.size() / 3, 4096),
            [&](const tbb::blocked_range<std::size_t>& r) {
                for (std::size_t at = 3 * r.begin(); at < 3 * r.end(); at += 3) {
                    const Vec3 w = safeNormalize(normalMatrix * Vec3(n[at], n[at + 1], n[at + 2]));
                    for (int c = 0; c < 3; ++c) out[at + c] = static_cast<float>(w[c]);
                }
            });
        m.normals = out;
    }
    if (m.mode == ShadingMode::gouraud && m.groupMaterials.size() > 1) {
        // A vertex shared by faces of two materials is lit with the first one's.
        arrays.vertexMaterial.assign(m.vertexCount, -1);
        for (std::size_t t = 0; t < m.triangleCount; ++t)
            for (int k = 0; k < 3; ++k) {
                int& vm = arrays.vertexMaterial[m.indices[3 * t + k]];
                if (vm < 0) vm = m.materialOf(t);
            }
    }
}

void addMeshBounds(const MeshSet& m, std::vector<std::pair<Vec3, double>>& bounds, BoxBounds& box) {
    BoxBounds one;
    for (std::size_t v = 0; v < m.vertexCount; ++v)
        one.grow(m.position(static_cast<std::uint32_t>(v)));
    box.grow(one.lo);
    box.grow(one.hi);
    bounds.emplace_back(0.5 * (one.lo + one.hi), 0.5 * glm::length(one.hi - one.lo));
}

void addWorldObjects(const SceneDescription& description, bool (*select)(const ObjectDescription&),
                     ShapeSets& sets, std::vector<MeshSet>& meshes) {
    for (std::size_t index = 0; index < description.objects.size(); ++index) {
        const ObjectDescription& o = description.objects[index];
        if (!select(o)) continue;
        const auto object = static_cast<int>(index);
        if (o.type == ObjectType::mesh) {
            if (hasTriangles(o)) meshes.push_back(meshSetOf(description, o, object));
            addPointsAndLines(o, object, sets);
        } else {
            addShape(o, object, sets);
        }
    }
}

}  // namespace illum::detail
