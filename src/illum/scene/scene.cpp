// SPDX-License-Identifier: Apache-2.0
#include "illum/scene/scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "illum/scene/analytic_shapes.h"
#include "illum/scene/scene_data.h"

namespace illum {

namespace detail {

Geometry::~Geometry() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
}

}  // namespace detail

namespace {

using detail::Geometry;
using detail::GeometryKind;
using detail::SceneData;

void addBox(const ObjectDescription& box, int object, detail::TriangleSet& triangles) {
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

// Embree reports errors through a C callback; we must not throw through Embree's frames, so
// the message is kept and checked after each call that can fail.
thread_local std::string embreeMessage;

void errorCallback(void* /*user*/, RTCError /*code*/, const char* message) {
    embreeMessage = message ? message : "unknown error";
}

void checkEmbree(RTCDevice device, const char* what) {
    const RTCError code = rtcGetDeviceError(device);
    if (code != RTC_ERROR_NONE)
        throw Error(fmt::format("Embree failed to {}: {}", what, embreeMessage));
}

}  // namespace

namespace {

// The size of the finite objects and of their coordinates, the eye included.
double sceneScale(const Geometry& g, const Vec3& eye) {
    const Vec3 lo = glm::min(g.lo, eye);
    const Vec3 hi = glm::max(g.hi, eye);
    // Ray offsets scale with the scene: its size, or the size of its coordinates where those
    // are larger (float positions far from the origin are coarser), never a fixed epsilon.
    const double extent =
        std::max({glm::length(hi - lo), std::abs(lo.x), std::abs(lo.y), std::abs(lo.z),
                  std::abs(hi.x), std::abs(hi.y), std::abs(hi.z)});
    return extent > 0.0 && std::isfinite(extent) ? extent : 1.0;
}

bool texturedGroups(const SceneDescription& s, const std::vector<int>& groups, int material) {
    const auto textured = [&](int g) {
        return static_cast<std::size_t>(g) < s.materialMaps.size() && s.materialMaps[g].any();
    };
    if (groups.empty()) return textured(material);
    return std::any_of(groups.begin(), groups.end(), textured);
}

// The same triangles: one mesh (an OBJ read once), or equal data (a procedural shape or an
// inline mesh generated again; comparing costs far less than building its BVH).
bool sameMesh(const std::shared_ptr<const TriangleMesh>& a,
              const std::shared_ptr<const TriangleMesh>& b) {
    if (a == b) return true;
    if (!a || !b) return false;
    return a->positions == b->positions && a->normals == b->normals && a->uvs == b->uvs &&
           a->indices == b->indices && a->faceGroup == b->faceGroup;
}

// True when `b`'s objects build the same geometry as `a`'s: the same shapes, materials,
// meshes, shading modes and textured flags.
bool sameObjects(const SceneDescription& a, const SceneDescription& b) {
    if (a.objects.size() != b.objects.size()) return false;
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
        const ObjectDescription& x = a.objects[i];
        const ObjectDescription& y = b.objects[i];
        if (x.type != y.type || x.material != y.material || x.center != y.center ||
            x.radius != y.radius || x.point != y.point || x.normal != y.normal || x.min != y.min ||
            x.max != y.max || x.transform != y.transform || !sameMesh(x.mesh, y.mesh) ||
            x.groupMaterials != y.groupMaterials)
            return false;
        if (x.type == ObjectType::mesh &&
            (x.shading.value_or(a.shading) != y.shading.value_or(b.shading) ||
             texturedGroups(a, x.groupMaterials, x.material) !=
                 texturedGroups(b, y.groupMaterials, y.material)))
            return false;
    }
    return true;
}

std::shared_ptr<const Geometry> buildGeometry(const SceneDescription& description) {
    auto built = std::make_shared<Geometry>();
    Geometry& d = *built;
    d.device = rtcNewDevice("verbose=0");
    if (!d.device) throw Error("cannot create the Embree device");
    rtcSetDeviceErrorFunction(d.device, errorCallback, nullptr);
    d.scene = rtcNewScene(d.device);
    rtcSetSceneBuildQuality(d.scene, RTC_BUILD_QUALITY_HIGH);

    // The finite part's size sets the ray offset scale and the planes' extent.
    Vec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    const auto grow = [&](const Vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    };
    for (std::size_t index = 0; index < description.objects.size(); ++index) {
        const ObjectDescription& o = description.objects[index];
        const auto object = static_cast<int>(index);
        switch (o.type) {
            case ObjectType::sphere:
                grow(o.center - o.radius);
                grow(o.center + o.radius);
                d.spheres.centerX.push_back(static_cast<float>(o.center.x));
                d.spheres.centerY.push_back(static_cast<float>(o.center.y));
                d.spheres.centerZ.push_back(static_cast<float>(o.center.z));
                d.spheres.radius.push_back(static_cast<float>(o.radius));
                d.spheres.center.push_back(o.center);
                d.spheres.radiusD.push_back(o.radius);
                d.spheres.material.push_back(o.material);
                d.spheres.object.push_back(object);
                d.bounds.emplace_back(o.center, o.radius);
                break;
            case ObjectType::plane:
                grow(o.point);
                d.planes.point.push_back(o.point);
                d.planes.normal.push_back(o.normal);
                d.planes.material.push_back(o.material);
                d.planes.object.push_back(object);
                d.unbounded = true;
                break;
            case ObjectType::mesh: {
                if (!o.mesh) throw Error(o.where, "the mesh has no triangles");
                detail::MeshSet m;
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
                    m.textured = m.textured ||
                                 (static_cast<std::size_t>(g) < description.materialMaps.size() &&
                                  description.materialMaps[g].any());
                d.meshes.push_back(std::move(m));
                break;
            }
            case ObjectType::box: {
                const std::size_t first = d.triangles.vertices.size();
                addBox(o, object, d.triangles);
                Vec3 boxLo(std::numeric_limits<double>::infinity());
                Vec3 boxHi(-std::numeric_limits<double>::infinity());
                for (std::size_t i = first; i < d.triangles.vertices.size(); i += 3) {
                    const Vec3 v(d.triangles.vertices[i], d.triangles.vertices[i + 1],
                                 d.triangles.vertices[i + 2]);
                    boxLo = glm::min(boxLo, v);
                    boxHi = glm::max(boxHi, v);
                }
                d.bounds.emplace_back(0.5 * (boxLo + boxHi), 0.5 * glm::length(boxHi - boxLo));
                break;
            }
        }
    }
    for (std::size_t i = 0; i + 2 < d.triangles.vertices.size(); i += 3)
        grow(Vec3(d.triangles.vertices[i], d.triangles.vertices[i + 1],
                  d.triangles.vertices[i + 2]));
    const auto attach = [&](RTCGeometry g, GeometryKind kind) {
        rtcCommitGeometry(g);
        const unsigned id = rtcAttachGeometry(d.scene, g);
        rtcReleaseGeometry(g);
        if (d.kindOfGeometry.size() <= id) d.kindOfGeometry.resize(id + 1);
        d.kindOfGeometry[id] = kind;
    };
    if (!d.spheres.radius.empty())
        attach(newSphereGeometry(d.device, d.spheres), GeometryKind::spheres);
    if (!d.planes.point.empty()) attach(newPlaneGeometry(d.device, d.planes), GeometryKind::planes);
    if (!d.triangles.indices.empty()) {
        const std::size_t vertexCount = d.triangles.vertices.size() / 3;
        d.triangles.vertices.push_back(0.0f);  // Embree reads 16 bytes at the last vertex
        RTCGeometry g = rtcNewGeometry(d.device, RTC_GEOMETRY_TYPE_TRIANGLE);
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                   d.triangles.vertices.data(), 0, 3 * sizeof(float), vertexCount);
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                   d.triangles.indices.data(), 0, 3 * sizeof(unsigned),
                                   d.triangles.indices.size() / 3);
        attach(g, GeometryKind::triangles);
    }
    std::size_t meshTriangles = 0;
    for (std::size_t i = 0; i < d.meshes.size(); ++i) {
        detail::MeshSet& m = d.meshes[i];
        const ObjectDescription& o = description.objects[m.object];
        meshTriangles += m.triangleCount;
        RTCGeometry g = rtcNewGeometry(d.device, RTC_GEOMETRY_TYPE_TRIANGLE);
        // Embree's own vertex buffer (it pads it), filled in world space.
        auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.vertexCount));
        checkEmbree(d.device, "allocate a mesh");
        const std::vector<float>& src = o.mesh->positions;
        const bool identity = o.transform == glm::dmat4(1.0);
        const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(o.transform)));
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m.vertexCount, 4096),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                              for (std::size_t at = 3 * r.begin(); at < 3 * r.end(); at += 3) {
                                  if (identity) {
                                      for (int c = 0; c < 3; ++c) vertices[at + c] = src[at + c];
                                      continue;
                                  }
                                  const glm::dvec4 w =
                                      o.transform *
                                      glm::dvec4(src[at], src[at + 1], src[at + 2], 1.0);
                                  for (int c = 0; c < 3; ++c)
                                      vertices[at + c] = static_cast<float>(w[c]);
                              }
                          });
        m.positions = vertices;
        if (identity) {
            m.normals = o.mesh->normals.data();
        } else {
            m.ownedNormals.resize(o.mesh->normals.size());
            const std::vector<float>& n = o.mesh->normals;
            for (std::size_t at = 0; at + 2 < n.size(); at += 3) {
                const Vec3 w = safeNormalize(normalMatrix * Vec3(n[at], n[at + 1], n[at + 2]));
                for (int c = 0; c < 3; ++c) m.ownedNormals[at + c] = static_cast<float>(w[c]);
            }
            m.normals = m.ownedNormals.data();
        }
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, m.indices, 0,
                                   3 * sizeof(std::uint32_t), m.triangleCount);
        if (m.mode == ShadingMode::gouraud && m.groupMaterials.size() > 1) {
            // A vertex shared by faces of two materials is lit with the first one's.
            m.vertexMaterial.assign(m.vertexCount, -1);
            for (std::size_t t = 0; t < m.triangleCount; ++t)
                for (int k = 0; k < 3; ++k) {
                    int& vm = m.vertexMaterial[m.indices[3 * t + k]];
                    if (vm < 0) vm = m.materialOf(t);
                }
        }
        // Bounds for culling and the scene's size.
        Vec3 meshLo(std::numeric_limits<double>::infinity());
        Vec3 meshHi(-std::numeric_limits<double>::infinity());
        for (std::size_t v = 0; v < m.vertexCount; ++v) {
            const Vec3 p = m.position(static_cast<std::uint32_t>(v));
            meshLo = glm::min(meshLo, p);
            meshHi = glm::max(meshHi, p);
        }
        grow(meshLo);
        grow(meshHi);
        d.bounds.emplace_back(0.5 * (meshLo + meshHi), 0.5 * glm::length(meshHi - meshLo));
        rtcCommitGeometry(g);
        const unsigned id = rtcAttachGeometry(d.scene, g);
        rtcReleaseGeometry(g);
        if (d.kindOfGeometry.size() <= id) d.kindOfGeometry.resize(id + 1);
        d.kindOfGeometry[id] = GeometryKind::mesh;
        if (d.meshOfGeometry.size() <= id) d.meshOfGeometry.resize(id + 1, -1);
        d.meshOfGeometry[id] = static_cast<int>(i);
    }
    d.lo = lo;
    d.hi = hi;
    d.builtScale = sceneScale(d, description.camera.eye);
    d.planes.extent = static_cast<float>(1e4 * d.builtScale);
    // Big meshes: the faster build (HIGH's spatial splits cost seconds for 10⁶ triangles and
    // gain little for primary rays).
    if (meshTriangles > 200000) rtcSetSceneBuildQuality(d.scene, RTC_BUILD_QUALITY_MEDIUM);
    rtcCommitScene(d.scene);
    checkEmbree(d.device, "build the scene");
    return built;
}

}  // namespace

Scene::Scene(SceneDescription description, const Scene* reuse)
    : data_(std::make_unique<SceneData>()) {
    SceneData& d = *data_;
    d.description = std::move(description);
    if (reuse && sameObjects(reuse->description(), d.description)) {
        const std::shared_ptr<const Geometry>& shared = reuse->data().geometry;
        // Planes were cut at the extent of the scale they were built for: an eye that changes
        // the scale changes them, so they are built again.
        if (shared->planes.point.empty() ||
            sceneScale(*shared, d.description.camera.eye) == shared->builtScale)
            d.geometry = shared;
    }
    if (!d.geometry) d.geometry = buildGeometry(d.description);
    d.scale = sceneScale(*d.geometry, d.description.camera.eye);
    for (const Material& m : d.description.materials)
        d.anyTransparent = d.anyTransparent || m.transmission != Rgb(0.0) || m.opacity < 1.0;
}

Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

const SceneDescription& Scene::description() const { return data_->description; }

bool Scene::sharesGeometryWith(const Scene& other) const {
    return data_->geometry == other.data_->geometry;
}

}  // namespace illum
