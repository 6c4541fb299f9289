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
#include "illum/util/huge_pages.h"

namespace illum {

namespace detail {

Geometry::~Geometry() {
    if (scene) rtcReleaseScene(scene);
    if (frameChild) rtcReleaseScene(frameChild);
    if (device) rtcReleaseDevice(device);  // the parts retain it for themselves
}

GeometryPart::~GeometryPart() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
}

}  // namespace detail

namespace {

using detail::Geometry;
using detail::GeometryKind;
using detail::GeometryPart;
using detail::GeometrySlot;
using detail::SceneData;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr std::size_t kBigMesh = 200000;  // triangles: above, a faster build than HIGH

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
           a->indices == b->indices && a->faceGroup == b->faceGroup && a->colors == b->colors &&
           a->points == b->points && a->segments == b->segments && a->pointGroup == b->pointGroup &&
           a->segmentGroup == b->segmentGroup;
}

// True when `y` (of `b`) builds the same geometry as `x` (of `a`): the same shape, material,
// mesh, shading mode, textured flag and dynamic flag.
bool sameObject(const SceneDescription& a, const ObjectDescription& x, const SceneDescription& b,
                const ObjectDescription& y) {
    if (x.type != y.type || x.dynamic != y.dynamic || x.material != y.material ||
        x.center != y.center || x.radius != y.radius || x.point != y.point ||
        x.normal != y.normal || x.min != y.min || x.max != y.max || x.transform != y.transform ||
        x.pointRadius != y.pointRadius || !sameMesh(x.mesh, y.mesh) ||
        x.groupMaterials != y.groupMaterials)
        return false;
    return x.type != ObjectType::mesh ||
           (x.shading.value_or(a.shading) == y.shading.value_or(b.shading) &&
            texturedGroups(a, x.groupMaterials, x.material) ==
                texturedGroups(b, y.groupMaterials, y.material));
}

// True when `b`'s objects build the same geometry as `a`'s.
bool sameObjects(const SceneDescription& a, const SceneDescription& b) {
    if (a.objects.size() != b.objects.size()) return false;
    for (std::size_t i = 0; i < a.objects.size(); ++i)
        if (!sameObject(a, a.objects[i], b, b.objects[i])) return false;
    return true;
}

// In a two-level build, the static child holds the objects that are neither dynamic nor
// planes (a plane's extent follows the whole frame's scale, which moving objects change).
bool inStaticChild(const ObjectDescription& o) { return !o.dynamic && o.type != ObjectType::plane; }

bool anyDynamic(const SceneDescription& s) {
    return std::any_of(s.objects.begin(), s.objects.end(),
                       [](const ObjectDescription& o) { return o.dynamic; });
}

// True when `a` and `b` have the same static child: its objects at the same indices (the
// child records them), each the same.
bool sameStaticObjects(const SceneDescription& a, const SceneDescription& b) {
    std::size_t i = 0, j = 0;
    for (;; ++i, ++j) {
        while (i < a.objects.size() && !inStaticChild(a.objects[i])) ++i;
        while (j < b.objects.size() && !inStaticChild(b.objects[j])) ++j;
        if (i == a.objects.size() || j == b.objects.size())
            return i == a.objects.size() && j == b.objects.size();
        if (i != j || !sameObject(a, a.objects[i], b, b.objects[j])) return false;
    }
}

// The finite objects' box, grown point by point.
struct BoxBounds {
    Vec3 lo{kInfinity};
    Vec3 hi{-kInfinity};
    void grow(const Vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
};

// Where sphere, plane and box objects and meshes' points and lines go: the arrays of one
// Embree scene.
struct ShapeSets {
    detail::SphereSet& spheres;
    detail::PlaneSet* planes;  ///< null where planes go elsewhere (a static child)
    detail::TriangleSet& triangles;
    detail::PointSet& points;
    detail::LineSet& lines;
    std::vector<std::pair<Vec3, double>>& bounds;
    BoxBounds& box;
    bool* unbounded;
};

// Adds a sphere, plane or box object to `sets`: its arrays, culling bounds and box.
void addShape(const ObjectDescription& o, int object, ShapeSets& sets) {
    switch (o.type) {
        case ObjectType::sphere: {
            detail::SphereSet& s = sets.spheres;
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
            detail::TriangleSet& t = sets.triangles;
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

// A mesh object's points and line segments, in world space, into `sets`: radii from
// point_radius or its default (kDefaultPointRadius of the world-space bounding box of the
// vertices they use), the material of each one's group.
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

// True when mesh object `o` has triangles (a MeshSet of its own); its points and lines go
// with the shapes.
bool hasTriangles(const ObjectDescription& o) { return o.mesh && o.mesh->triangleCount() > 0; }

// A mesh object's MeshSet, without its positions and normals.
detail::MeshSet meshSetOf(const SceneDescription& description, const ObjectDescription& o,
                          int object) {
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
        m.textured = m.textured || (static_cast<std::size_t>(g) < description.materialMaps.size() &&
                                    description.materialMaps[g].any());
    return m;
}

// The world-space arrays of mesh object `o`: positions into `positions` (3 floats per vertex;
// null: the source's own, where the transform is the identity), the normals and Gouraud's
// vertex materials into `arrays` where they are not the source's. One computation for every
// build, so that a dynamic mesh's world positions are the floats a static one would have.
void worldSpace(const ObjectDescription& o, float* positions, detail::MeshArrays& arrays,
                detail::MeshSet& m) {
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

// A world-space mesh's bounds, for culling and the scene's size.
void addMeshBounds(const detail::MeshSet& m, std::vector<std::pair<Vec3, double>>& bounds,
                   BoxBounds& box) {
    BoxBounds one;
    for (std::size_t v = 0; v < m.vertexCount; ++v)
        one.grow(m.position(static_cast<std::uint32_t>(v)));
    box.grow(one.lo);
    box.grow(one.hi);
    bounds.emplace_back(0.5 * (one.lo + one.hi), 0.5 * glm::length(one.hi - one.lo));
}

RTCDevice newDevice() {
    // Huge pages for Embree's BVH and vertex copies where the system grants them: S2's build
    // 110 -> 80 ms and its render 71 -> 60 ms in a fresh process (fewer page faults and TLB
    // misses; bench/README.md, "S2: the whole process"). Not in a process that stopped asking
    // for them, where fresh ones cost more than they save (util/huge_pages.h).
    RTCDevice device = rtcNewDevice(askingForHugePages() ? "verbose=0,hugepages=1" : "verbose=0");
    if (!device) throw Error("cannot create the Embree device");
    rtcSetDeviceErrorFunction(device, errorCallback, nullptr);
    return device;
}

// Embree's memory monitor: adds what its device allocates and frees to the counter `user`.
bool countBytes(void* user, ssize_t bytes, bool /*post*/) {
    static_cast<std::atomic<std::int64_t>*>(user)->fetch_add(bytes, std::memory_order_relaxed);
    return true;
}

// Commits `g`, attaches it to `scene` and records what it is in `slots`, by its geomID.
void attach(RTCScene scene, RTCGeometry g, const GeometrySlot& what,
            std::vector<GeometrySlot>& slots) {
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    if (slots.size() <= id) slots.resize(id + 1);
    slots[id] = what;
}

// The spheres, planes (where given) and boxes' triangles as Embree geometries of `scene`.
void attachShapes(RTCDevice device, RTCScene scene, detail::SphereSet& spheres,
                  detail::PlaneSet* planes, detail::TriangleSet& triangles,
                  std::vector<GeometrySlot>& slots, detail::PointSet& points,
                  detail::LineSet& lines) {
    if (!points.material.empty()) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                   points.xyzr.data(), 0, 4 * sizeof(float),
                                   points.material.size());
        checkEmbree(device, "make the points");
        GeometrySlot what;
        what.kind = GeometryKind::points;
        what.points = &points;
        attach(scene, g, what, slots);
    }
    if (!lines.material.empty()) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                   lines.xyzr.data(), 0, 4 * sizeof(float), lines.xyzr.size() / 4);
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, lines.first.data(),
                                   0, sizeof(unsigned), lines.first.size());
        checkEmbree(device, "make the lines");
        GeometrySlot what;
        what.kind = GeometryKind::lines;
        what.lines = &lines;
        attach(scene, g, what, slots);
    }
    if (!spheres.radius.empty()) {
        GeometrySlot what;
        what.kind = GeometryKind::spheres;
        what.spheres = &spheres;
        attach(scene, newSphereGeometry(device, spheres), what, slots);
    }
    if (planes && !planes->point.empty()) {
        GeometrySlot what;
        what.kind = GeometryKind::planes;
        what.planes = planes;
        attach(scene, newPlaneGeometry(device, *planes), what, slots);
    }
    if (!triangles.indices.empty()) {
        const std::size_t vertexCount = triangles.vertices.size() / 3;
        triangles.vertices.push_back(0.0f);  // Embree reads 16 bytes at the last vertex
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                   triangles.vertices.data(), 0, 3 * sizeof(float), vertexCount);
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                   triangles.indices.data(), 0, 3 * sizeof(unsigned),
                                   triangles.indices.size() / 3);
        GeometrySlot what;
        what.kind = GeometryKind::triangles;
        what.triangles = &triangles;
        attach(scene, g, what, slots);
    }
}

// Whether Embree may read `mesh`'s positions where they are: its 16-byte loads of a vertex
// read one float past the last, which the positions' vector must hold (the OBJ reader
// reserves it).
bool sharesPositions(const TriangleMesh& mesh) {
    return mesh.positions.capacity() > mesh.positions.size();
}

// A triangle geometry of `mesh`'s triangles. Its vertices: `mesh`'s own positions where
// `share` (sharesPositions, and the geometry needs them as they are; `vertices` is then null),
// else a buffer of Embree's own (it pads it), to be filled through `vertices`. Sharing leaves
// out a copy of the positions and its fresh memory: 12 MB for S2, about 15 ms of its whole
// process (bench/README.md, "S2: the whole process").
RTCGeometry newMeshGeometry(RTCDevice device, const TriangleMesh& mesh, bool share,
                            float*& vertices) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    if (share) {
        vertices = nullptr;
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                   mesh.positions.data(), 0, 3 * sizeof(float), mesh.vertexCount());
    } else {
        vertices = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               mesh.vertexCount()));
    }
    checkEmbree(device, "allocate a mesh");
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, mesh.indices.data(),
                               0, 3 * sizeof(std::uint32_t), mesh.triangleCount());
    return g;
}

// Mesh objects as world-space Embree geometries of `scene`: the positions in Embree's buffer,
// the rest in `meshes` (whose indices the slots record).
void attachWorldMeshes(RTCDevice device, RTCScene scene, const SceneDescription& description,
                       std::vector<detail::MeshSet>& meshes, std::vector<GeometrySlot>& slots,
                       std::vector<std::pair<Vec3, double>>& bounds, BoxBounds& box,
                       RTCBuildQuality bigMeshQuality) {
    // Over kBigMesh triangles in all, the scene and each mesh geometry are built at
    // `bigMeshQuality` (Embree builds a mesh's own BVH at its geometry's quality, MEDIUM unless
    // set: the scene's alone changes little).
    std::size_t meshTriangles = 0;
    for (const detail::MeshSet& m : meshes) meshTriangles += m.triangleCount;
    const bool big = meshTriangles > kBigMesh;
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        detail::MeshSet& m = meshes[i];
        const ObjectDescription& o = description.objects[static_cast<std::size_t>(m.object)];
        float* vertices = nullptr;
        const bool share = o.transform == glm::dmat4(1.0) && sharesPositions(*o.mesh);
        RTCGeometry g = newMeshGeometry(device, *o.mesh, share, vertices);
        if (big) rtcSetGeometryBuildQuality(g, bigMeshQuality);
        auto arrays = std::make_shared<detail::MeshArrays>();
        worldSpace(o, vertices, *arrays, m);
        m.owned = std::move(arrays);
        addMeshBounds(m, bounds, box);
        GeometrySlot what;
        what.kind = GeometryKind::mesh;
        what.mesh = static_cast<int>(i);
        attach(scene, g, what, slots);
    }
    // Big meshes: a faster build than HIGH, whose spatial splits cost seconds for 10⁶
    // triangles and gain little for primary rays (bench/README.md, "Embree build quality").
    if (big) rtcSetSceneBuildQuality(scene, bigMeshQuality);
}

// One level: every object in world space in one Embree scene (no dynamic object).
std::shared_ptr<const Geometry> buildGeometry(const SceneDescription& description, SceneUse use) {
    auto built = std::make_shared<Geometry>();
    Geometry& d = *built;
    d.device = newDevice();
    rtcSetDeviceMemoryMonitorFunction(d.device, countBytes, &d.embreeBytes);
    d.scene = rtcNewScene(d.device);
    rtcSetSceneBuildQuality(d.scene, RTC_BUILD_QUALITY_HIGH);

    // The finite part's size sets the ray offset scale and the planes' extent.
    BoxBounds box;
    ShapeSets sets{d.spheres, &d.planes, d.triangles, d.points,
                   d.lines,   d.bounds,  box,         &d.unbounded};
    for (std::size_t index = 0; index < description.objects.size(); ++index) {
        const ObjectDescription& o = description.objects[index];
        const auto object = static_cast<int>(index);
        if (o.type == ObjectType::mesh) {
            if (hasTriangles(o)) d.meshes.push_back(meshSetOf(description, o, object));
            addPointsAndLines(o, object, sets);
        } else {
            addShape(o, object, sets);
        }
    }
    attachShapes(d.device, d.scene, d.spheres, &d.planes, d.triangles, d.slots, d.points, d.lines);
    // Built for one frame: LOW (Embree's Morton builder) builds S2's 10⁶ triangles in about a
    // third of MEDIUM's time; for many, MEDIUM, whose BVH traces S2's rays about 10 % faster
    // (bench/README.md, "Embree build quality").
    d.builtFor = use;
    attachWorldMeshes(
        d.device, d.scene, description, d.meshes, d.slots, d.bounds, box,
        use == SceneUse::manyFrames ? RTC_BUILD_QUALITY_MEDIUM : RTC_BUILD_QUALITY_LOW);
    d.lo = box.lo;
    d.hi = box.hi;
    d.builtScale = sceneScale(d.lo, d.hi, description.camera.eye);
    d.planes.extent = static_cast<float>(1e4 * d.builtScale);
    rtcCommitScene(d.scene);
    checkEmbree(d.device, "build the scene");
    return built;
}

// The static child of a two-level build: the objects `inStaticChild` selects, in world space,
// as buildGeometry builds them.
std::shared_ptr<const GeometryPart> buildStaticPart(RTCDevice device,
                                                    const SceneDescription& description) {
    auto built = std::make_shared<GeometryPart>();
    GeometryPart& p = *built;
    rtcRetainDevice(device);
    p.device = device;
    p.scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(p.scene, RTC_BUILD_QUALITY_HIGH);
    BoxBounds box;
    bool unbounded = false;
    ShapeSets sets{p.spheres, nullptr, p.triangles, p.points, p.lines, p.bounds, box, &unbounded};
    for (std::size_t index = 0; index < description.objects.size(); ++index) {
        const ObjectDescription& o = description.objects[index];
        if (!inStaticChild(o)) continue;
        const auto object = static_cast<int>(index);
        if (o.type == ObjectType::mesh) {
            if (hasTriangles(o)) p.meshes.push_back(meshSetOf(description, o, object));
            addPointsAndLines(o, object, sets);
        } else {
            addShape(o, object, sets);
        }
    }
    attachShapes(device, p.scene, p.spheres, nullptr, p.triangles, p.slots, p.points, p.lines);
    // Shared by the frames of an animation: the better BVH pays over many renders.
    attachWorldMeshes(device, p.scene, description, p.meshes, p.slots, p.bounds, box,
                      RTC_BUILD_QUALITY_MEDIUM);
    p.lo = box.lo;
    p.hi = box.hi;
    rtcCommitScene(p.scene);
    checkEmbree(device, "build the static objects");
    return built;
}

// A dynamic mesh's child: its triangles in object space (its own positions, or Embree's copy
// of them).
std::shared_ptr<const GeometryPart> buildMeshPart(RTCDevice device,
                                                  const std::shared_ptr<const TriangleMesh>& mesh) {
    auto built = std::make_shared<GeometryPart>();
    GeometryPart& p = *built;
    rtcRetainDevice(device);
    p.device = device;
    p.mesh = mesh;
    p.scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(p.scene, mesh->triangleCount() > kBigMesh ? RTC_BUILD_QUALITY_MEDIUM
                                                                      : RTC_BUILD_QUALITY_HIGH);
    float* vertices = nullptr;
    RTCGeometry g = newMeshGeometry(device, *mesh, sharesPositions(*mesh), vertices);
    if (vertices) std::copy(mesh->positions.begin(), mesh->positions.end(), vertices);
    rtcCommitGeometry(g);
    rtcAttachGeometry(p.scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(p.scene);
    checkEmbree(device, "build a mesh");
    return built;
}

// A top-level instance of `child` placed by `transform` (object to world).
void attachInstance(Geometry& d, RTCScene child, const glm::dmat4& transform,
                    const std::vector<GeometrySlot>& childSlots) {
    RTCGeometry g = rtcNewGeometry(d.device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(g, child);
    // Column-major 3×4: glm's columns, their first three rows.
    std::array<float, 12> xfm{};
    std::size_t at = 0;
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 3; ++row) xfm[at++] = static_cast<float>(transform[column][row]);
    rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm.data());
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(d.scene, g);
    rtcReleaseGeometry(g);
    if (d.firstSlot.size() <= id) d.firstSlot.resize(id + 1, 0);
    d.firstSlot[id] = static_cast<unsigned>(d.slots.size());
    d.slots.insert(d.slots.end(), childSlots.begin(), childSlots.end());
}

// The child a dynamic mesh object `o` (number `object`) instances: one built earlier in this
// frame or in `previous` for the same triangles, else a new one.
std::shared_ptr<const GeometryPart> meshPartFor(const Geometry& d, const ObjectDescription& o,
                                                int object, const Geometry* previous) {
    for (const auto& part : d.meshParts)
        if (part && part->mesh == o.mesh) return part;
    if (previous) {
        for (std::size_t i = 0; i < previous->meshParts.size(); ++i) {
            const auto& part = previous->meshParts[i];
            if (part && previous->meshes[i].object == object && sameMesh(part->mesh, o.mesh))
                return part;
        }
        for (const auto& part : previous->meshParts)
            if (part && part->mesh == o.mesh) return part;
    }
    return buildMeshPart(d.device, o.mesh);
}

// Two levels (some object is dynamic): the static child, shared with `previous` where its
// objects are the same; each dynamic mesh's object-space child, shared where its triangles
// are; this frame's own child; the top level of their instances.
std::shared_ptr<const Geometry> buildTwoLevel(const SceneDescription& description,
                                              const SceneData* previous) {
    auto built = std::make_shared<Geometry>();
    Geometry& d = *built;
    d.builtFor = SceneUse::manyFrames;  // the children shared from frame to frame
    // The children of one frame are instanced by the next: one device for all of them.
    const Geometry* before = previous ? previous->geometry.get() : nullptr;
    if (before) {
        rtcRetainDevice(before->device);
        d.device = before->device;
    } else {
        d.device = newDevice();
    }
    const bool anyStatic =
        std::any_of(description.objects.begin(), description.objects.end(), inStaticChild);
    if (before && before->staticPart && sameStaticObjects(previous->description, description))
        d.staticPart = before->staticPart;
    else if (anyStatic)
        d.staticPart = buildStaticPart(d.device, description);

    BoxBounds box;
    if (d.staticPart) {
        d.meshes = d.staticPart->meshes;  // the static child's slots hold these indices
        d.bounds = d.staticPart->bounds;
        box.lo = d.staticPart->lo;
        box.hi = d.staticPart->hi;
    }
    d.meshParts.assign(d.meshes.size(), nullptr);
    ShapeSets sets{d.spheres, &d.planes, d.triangles, d.points,
                   d.lines,   d.bounds,  box,         &d.unbounded};
    for (std::size_t index = 0; index < description.objects.size(); ++index) {
        const ObjectDescription& o = description.objects[index];
        if (inStaticChild(o)) continue;
        const auto object = static_cast<int>(index);
        if (o.type != ObjectType::mesh) {
            addShape(o, object, sets);
            continue;
        }
        addPointsAndLines(o, object, sets);
        if (!hasTriangles(o)) continue;
        // World-space positions and normals of our own for shading, the object-space ones
        // in the child for Embree.
        detail::MeshSet m = meshSetOf(description, o, object);
        m.instanced = true;
        auto arrays = std::make_shared<detail::MeshArrays>();
        if (o.transform != glm::dmat4(1.0)) arrays->positions.resize(3 * m.vertexCount);
        // (The identity: the source's floats, as a static mesh's copy of them would be.)
        worldSpace(o, arrays->positions.empty() ? nullptr : arrays->positions.data(), *arrays, m);
        m.owned = std::move(arrays);
        addMeshBounds(m, d.bounds, box);
        d.meshParts.push_back(meshPartFor(d, o, object, before));
        d.meshes.push_back(std::move(m));
    }
    d.lo = box.lo;
    d.hi = box.hi;
    d.builtScale = sceneScale(d.lo, d.hi, description.camera.eye);
    d.planes.extent = static_cast<float>(1e4 * d.builtScale);

    std::vector<GeometrySlot> frameSlots;
    if (!d.spheres.radius.empty() || !d.planes.point.empty() || !d.triangles.indices.empty() ||
        !d.points.material.empty() || !d.lines.material.empty()) {
        d.frameChild = rtcNewScene(d.device);
        rtcSetSceneBuildQuality(d.frameChild, RTC_BUILD_QUALITY_HIGH);
        attachShapes(d.device, d.frameChild, d.spheres, &d.planes, d.triangles, frameSlots,
                     d.points, d.lines);
        rtcCommitScene(d.frameChild);
        checkEmbree(d.device, "build the dynamic objects");
    }
    d.scene = rtcNewScene(d.device);
    const glm::dmat4 identity(1.0);
    if (d.staticPart) attachInstance(d, d.staticPart->scene, identity, d.staticPart->slots);
    if (d.frameChild) attachInstance(d, d.frameChild, identity, frameSlots);
    for (std::size_t i = 0; i < d.meshes.size(); ++i) {
        if (!d.meshParts[i]) continue;
        GeometrySlot what;
        what.kind = GeometryKind::mesh;
        what.mesh = static_cast<int>(i);
        const ObjectDescription& o =
            description.objects[static_cast<std::size_t>(d.meshes[i].object)];
        attachInstance(d, d.meshParts[i]->scene, o.transform, {what});
    }
    rtcCommitScene(d.scene);
    checkEmbree(d.device, "build the scene");
    return built;
}

// The child that object `object` (a dynamic mesh) instances, or null.
const GeometryPart* meshPartOf(const Geometry& g, int object) {
    for (std::size_t i = 0; i < g.meshParts.size(); ++i)
        if (g.meshes[i].object == object) return g.meshParts[i].get();
    return nullptr;
}

}  // namespace

Scene::Scene(SceneDescription description, const Scene* reuse, SceneUse use)
    : data_(std::make_unique<SceneData>()) {
    SceneData& d = *data_;
    d.description = std::move(description);
    if (reuse && sameObjects(reuse->description(), d.description)) {
        const std::shared_ptr<const Geometry>& shared = reuse->data().geometry;
        // Planes were cut at the extent of the scale they were built for: an eye that changes
        // the scale changes them, so they are built again.
        if (shared->planes.point.empty() ||
            sceneScale(shared->lo, shared->hi, d.description.camera.eye) == shared->builtScale)
            d.geometry = shared;
    }
    if (!d.geometry)
        d.geometry = anyDynamic(d.description)
                         ? buildTwoLevel(d.description, reuse ? &reuse->data() : nullptr)
                         : buildGeometry(d.description, use);
    d.scale = sceneScale(d.geometry->lo, d.geometry->hi, d.description.camera.eye);
    for (const Material& m : d.description.materials)
        d.anyTransparent = d.anyTransparent || m.transmission != Rgb(0.0) || m.opacity < 1.0;
}

Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

const SceneDescription& Scene::description() const { return data_->description; }

SceneUse Scene::builtFor() const { return data_->geometry->builtFor; }

std::int64_t Scene::acceleratorBytes() const {
    return data_->geometry->embreeBytes.load(std::memory_order_relaxed);
}

bool Scene::sharesGeometryWith(const Scene& other) const {
    return data_->geometry == other.data_->geometry;
}

bool Scene::sharesStaticBvhWith(const Scene& other) const {
    const GeometryPart* mine = data_->geometry->staticPart.get();
    return mine && mine == other.data_->geometry->staticPart.get();
}

bool Scene::sharesMeshBvhWith(const Scene& other, int object) const {
    const GeometryPart* mine = meshPartOf(*data_->geometry, object);
    return mine && mine == meshPartOf(*other.data_->geometry, object);
}

}  // namespace illum
