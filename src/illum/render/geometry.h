// SPDX-License-Identifier: Apache-2.0
#pragma once

// Where rays meet surfaces: the geometry of a hit read from the built scene's flat arrays by
// Embree's ids, in the float the renderer's lanes use, and the hit in double precision that
// secondary rays and `illum explain` shade. Internal to render.

#include <cstdint>

#include "illum/math/lanes.h"
#include "illum/math/vec.h"
#include "illum/scene/scene_data.h"

namespace illum {

/// Where a ray o + t·dir hit, with the unit normal facing the ray: a sphere (where `sphere`
/// holds) gives hers as normalize(P − c), and P is moved back onto it (Embree's float t puts
/// P off the surface by about 1e-6 of the ray's length, enough to bend a highlight of n = 200
/// visibly); other surfaces carry a fixed shading normal, turned to the ray's side by their
/// geometric normal (an interpolated mesh normal may lean past the silhouette). Written once
/// for the renderer's four float lanes and for the double precision of `illum explain`.
template <typename Real>
struct HitGeometryT {
    V3<Real> position;
    V3<Real> normal;
    V3<Real> direction;  ///< the ray's direction, unit length
};

template <typename Real, typename Mask>
inline HitGeometryT<Real> hitGeometryT(const V3<Real>& o, const V3<Real>& dir, Real t, Mask sphere,
                                       const V3<Real>& center, Real radius,
                                       const V3<Real>& fixedNormal,
                                       const V3<Real>& fixedGeometric) {
    HitGeometryT<Real> h;
    const V3<Real> p = o + t * dir;
    h.direction = dir / sqrtOf(dot(dir, dir));
    const V3<Real> fromCenter = p - center;
    const Real length = sqrtOf(dot(fromCenter, fromCenter));
    const V3<Real> radial = fromCenter / select(sphere, length, broadcast<Real>(1.0));
    h.position = select3(sphere, center + radius * radial, p);
    const V3<Real> n = select3(sphere, radial, fixedNormal);
    const V3<Real> ng = select3(sphere, radial, fixedGeometric);
    h.normal = select3(dot(ng, h.direction) > broadcast<Real>(0.0), -n, n);  // two-sided
    return h;
}

/// What a hit lane needs before shading: its material, object, and either a sphere to take
/// the normal from or a fixed normal; for meshes also the flat, Gouraud and texture data.
struct LaneGeometry {
    int material = 0;
    int object = 0;  ///< index into SceneDescription::objects
    bool sphere = false;
    float cx = 0, cy = 0, cz = 0, radius = 0;  // sphere
    float nx = 0, ny = 0, nz = 0;              ///< shading normal, outward (plane, box face, mesh)
    float gx = 0, gy = 0, gz = 0;  ///< geometric normal, outward: which side a ray is on
    bool flat = false;             ///< flat shading: shaded at the face centroid
    float px = 0, py = 0, pz = 0;  // the centroid
    int mesh = -1;                 ///< index into SceneData::meshes, or −1
    unsigned primitive = 0;
    float b1 = 0, b2 = 0;  ///< barycentrics of corners 1 and 2 (Embree's u, v)
    bool gouraud = false;  ///< colours interpolated from the vertices
    bool textured = false;
    float u = 0, v = 0;  ///< texture coordinates (textured meshes)
    /// The model's vertex colours at the hit, multiplying Od (`textured` is then set, so that
    /// the factors are taken): docs/formats.md, "Vertex colours".
    bool colored = false;
    float cr = 1, cg = 1, cb = 1;
};

/// The object (index into SceneDescription::objects) and material of primitive `primID` of
/// the geometry in `slot`.
struct ObjectMaterial {
    int object = 0;
    int material = 0;
};
inline ObjectMaterial objectMaterialOf(const detail::Geometry& geometry,
                                       const detail::GeometrySlot& slot, unsigned primID) {
    switch (slot.kind) {
        case detail::GeometryKind::spheres:
            return {slot.spheres->object[primID], slot.spheres->material[primID]};
        case detail::GeometryKind::planes:
            return {slot.planes->object[primID], slot.planes->material[primID]};
        case detail::GeometryKind::triangles:
            return {slot.triangles->object[primID], slot.triangles->material[primID]};
        case detail::GeometryKind::mesh: {
            const detail::MeshSet& m = geometry.meshes[static_cast<std::size_t>(slot.mesh)];
            return {m.object, m.materialOf(primID)};
        }
        case detail::GeometryKind::points:
            return {slot.points->object[primID], slot.points->material[primID]};
        case detail::GeometryKind::lines:
            return {slot.lines->object[primID], slot.lines->material[primID]};
    }
    return {};
}

/// The hit of primitive `primID` of geometry `geomID` (of the child that top-level instance
/// `instID` instances, or of the scene itself where instID is RTC_INVALID_GEOMETRY_ID) at
/// barycentrics (u, v); `ng` is Embree's geometric normal of the hit where the caller has it
/// (saves reading the corners; ignored for an instanced mesh, whose Ng is in object space;
/// a line's tube takes its normal from it, and without it has none worth shading: callers
/// that shade pass it).
LaneGeometry geometryOf(const detail::SceneData& data, unsigned instID, unsigned geomID,
                        unsigned primID, float u = 0.0f, float v = 0.0f, const float* ng = nullptr);

/// `ng` where the hit is a line's tube (which takes its normal from it), else null: the
/// paths that trace one ray at a time read a mesh's face normal from its corners, as before.
inline const float* lineNg(const detail::SceneData& data, unsigned instID, unsigned geomID,
                           const float* ng) {
    return data.geometry->slot(instID, geomID).kind == detail::GeometryKind::lines ? ng : nullptr;
}

/// The outward geometric normal at `position` on the surface `g` describes (for refraction:
/// which side is inside).
inline Vec3 outwardNormal(const LaneGeometry& g, const Vec3& position) {
    return g.sphere ? glm::normalize(position - Vec3(g.cx, g.cy, g.cz)) : Vec3(g.gx, g.gy, g.gz);
}

/// The outward shading normal there (a mesh's interpolated normal).
inline Vec3 outwardShadingNormal(const LaneGeometry& g, const Vec3& position) {
    return g.sphere ? glm::normalize(position - Vec3(g.cx, g.cy, g.cz)) : Vec3(g.nx, g.ny, g.nz);
}

/// The unit direction from `origin` to the centroid of flat-shaded `g`: SPEC §8, a flat face
/// is shaded at its centroid, L and V taken from there. Shared by both shading paths.
inline Vec3 towardsCentroid(const LaneGeometry& g, const Vec3& origin) {
    return safeNormalize(Vec3(g.px, g.py, g.pz) - origin);
}

/// A hit in double precision (secondary rays and `illum explain`).
struct SurfaceHit {
    LaneGeometry geometry;
    Vec3 position{0.0};   ///< where it is shaded: the hit point, or the centroid (flat)
    Vec3 hitPoint{0.0};   ///< where the ray met the surface
    Vec3 normal{0.0};     ///< the shading normal, facing the ray's side
    Vec3 direction{0.0};  ///< the ray's unit direction (towards the centroid, flat)
};

/// The hit of a ray o + t·dir (unit `dir`) on the surface `g`, in double (at the centroid for
/// flat shading).
SurfaceHit surfaceHitOf(const Vec3& origin, const Vec3& direction, double t, const LaneGeometry& g);

}  // namespace illum
