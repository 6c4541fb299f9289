// SPDX-License-Identifier: Apache-2.0
#include "illum/render/geometry.h"

#include <cmath>

namespace illum {

LaneGeometry geometryOf(const detail::SceneData& d, unsigned instID, unsigned geomID,
                        unsigned primID, float u, float v, const float* ng) {
    LaneGeometry g;
    const auto setNormal = [&g](const Vec3& n) {
        g.nx = g.gx = static_cast<float>(n.x);
        g.ny = g.gy = static_cast<float>(n.y);
        g.nz = g.gz = static_cast<float>(n.z);
    };
    const detail::GeometrySlot& slot = d.geometry->slot(instID, geomID);
    const ObjectMaterial which = objectMaterialOf(*d.geometry, slot, primID);
    g.object = which.object;
    g.material = which.material;
    switch (slot.kind) {
        case detail::GeometryKind::spheres: {
            const detail::SphereSet& s = *slot.spheres;
            g.sphere = true;
            g.cx = s.centerX[primID];
            g.cy = s.centerY[primID];
            g.cz = s.centerZ[primID];
            g.radius = s.radius[primID];
            break;
        }
        case detail::GeometryKind::planes:
            setNormal(slot.planes->normal[primID]);
            break;
        case detail::GeometryKind::triangles:
            setNormal(slot.triangles->faceNormal[primID]);
            break;
        case detail::GeometryKind::points: {
            // A sphere of its own: the normal and position come from the centre, exactly, as
            // for a sphere object.
            const detail::PointSet& s = *slot.points;
            const float* c = &s.xyzr[4 * static_cast<std::size_t>(primID)];
            g.sphere = true;
            g.cx = c[0];
            g.cy = c[1];
            g.cz = c[2];
            g.radius = c[3];
            if (!s.colors.empty()) {
                const float* k = &s.colors[3 * static_cast<std::size_t>(primID)];
                g.colored = g.textured = true;
                g.cr = k[0];
                g.cg = k[1];
                g.cb = k[2];
            }
            break;
        }
        case detail::GeometryKind::lines: {
            // A round tube: Embree's Ng is the swept surface's normal at the hit.
            const detail::LineSet& s = *slot.lines;
            Vec3 n(0.0, 1.0, 0.0);
            if (ng) {
                const Vec3 raw(ng[0], ng[1], ng[2]);
                if (glm::length(raw) > 0.0) n = glm::normalize(raw);
            }
            setNormal(n);
            if (!s.colors.empty()) {
                // Along the segment by Embree's curve parameter u.
                const float* a = &s.colors[3 * static_cast<std::size_t>(s.first[primID])];
                const float* b = a + 3;
                g.colored = g.textured = true;
                g.cr = (1.0f - u) * a[0] + u * b[0];
                g.cg = (1.0f - u) * a[1] + u * b[1];
                g.cb = (1.0f - u) * a[2] + u * b[2];
            }
            break;
        }
        case detail::GeometryKind::mesh: {
            const int index = slot.mesh;
            const detail::MeshSet& m = d.geometry->meshes[static_cast<std::size_t>(index)];
            g.mesh = index;
            g.primitive = primID;
            g.b1 = u;
            g.b2 = v;
            // In float, as the lanes will use it: this runs for every mesh hit. The face normal
            // is Embree's Ng where the caller has it (cross(v1 − v0, v2 − v0), as here), unless
            // Embree saw the mesh in object space: then from the world positions.
            const std::uint32_t* t = m.indices + 3 * static_cast<std::size_t>(primID);
            const float* p0 = m.positions + 3 * static_cast<std::size_t>(t[0]);
            const float* p1 = m.positions + 3 * static_cast<std::size_t>(t[1]);
            const float* p2 = m.positions + 3 * static_cast<std::size_t>(t[2]);
            float fx = 0, fy = 0, fz = 0;
            if (ng && !m.instanced) {
                fx = ng[0];
                fy = ng[1];
                fz = ng[2];
            } else {
                const float e1[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
                const float e2[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
                fx = e1[1] * e2[2] - e1[2] * e2[1];
                fy = e1[2] * e2[0] - e1[0] * e2[2];
                fz = e1[0] * e2[1] - e1[1] * e2[0];
            }
            const float fl = std::sqrt(fx * fx + fy * fy + fz * fz);
            const float fs = fl > 0.0f ? (m.mirrored ? -1.0f : 1.0f) / fl : 0.0f;
            fx *= fs;
            fy *= fs;
            fz *= fs;
            g.nx = g.gx = fx;
            g.ny = g.gy = fy;
            g.nz = g.gz = fz;
            const float w0 = 1.0f - u - v;
            if (m.mode == ShadingMode::flat) {
                g.flat = true;
                g.px = (p0[0] + p1[0] + p2[0]) / 3.0f;
                g.py = (p0[1] + p1[1] + p2[1]) / 3.0f;
                g.pz = (p0[2] + p1[2] + p2[2]) / 3.0f;
            } else {
                // Phong (and Gouraud's per-pixel normal for the AOV): interpolated.
                const float* n0 = m.normals + 3 * static_cast<std::size_t>(t[0]);
                const float* n1 = m.normals + 3 * static_cast<std::size_t>(t[1]);
                const float* n2 = m.normals + 3 * static_cast<std::size_t>(t[2]);
                const float nx = w0 * n0[0] + u * n1[0] + v * n2[0];
                const float ny = w0 * n0[1] + u * n1[1] + v * n2[1];
                const float nz = w0 * n0[2] + u * n1[2] + v * n2[2];
                const float nl = std::sqrt(nx * nx + ny * ny + nz * nz);
                if (nl > 0.0f) {
                    g.nx = nx / nl;
                    g.ny = ny / nl;
                    g.nz = nz / nl;
                }
                g.gouraud = m.mode == ShadingMode::gouraud;
            }
            if (!m.source->colors.empty()) {
                const float* a = m.source->colors.data() + 3 * static_cast<std::size_t>(t[0]);
                const float* b = m.source->colors.data() + 3 * static_cast<std::size_t>(t[1]);
                const float* c = m.source->colors.data() + 3 * static_cast<std::size_t>(t[2]);
                g.colored = g.textured = true;
                g.cr = w0 * a[0] + u * b[0] + v * c[0];
                g.cg = w0 * a[1] + u * b[1] + v * c[1];
                g.cb = w0 * a[2] + u * b[2] + v * c[2];
            }
            if (m.textured && d.description.materialMaps[g.material].any()) {
                g.textured = true;
                if (m.uvs) {
                    const float* a = m.uvs + 2 * static_cast<std::size_t>(t[0]);
                    const float* b = m.uvs + 2 * static_cast<std::size_t>(t[1]);
                    const float* c = m.uvs + 2 * static_cast<std::size_t>(t[2]);
                    g.u = w0 * a[0] + u * b[0] + v * c[0];
                    g.v = w0 * a[1] + u * b[1] + v * c[1];
                }
            }
            break;
        }
    }
    return g;
}

SurfaceHit surfaceHitOf(const Vec3& origin, const Vec3& direction, double t,
                        const LaneGeometry& g) {
    const V3<double> o{origin.x, origin.y, origin.z};
    const V3<double> dir{direction.x, direction.y, direction.z};
    const V3<double> center{g.cx, g.cy, g.cz};
    const V3<double> fixed{g.nx, g.ny, g.nz};
    const V3<double> geometric{g.gx, g.gy, g.gz};
    const HitGeometryT<double> h =
        hitGeometryT(o, dir, t, g.sphere, center, static_cast<double>(g.radius), fixed, geometric);
    SurfaceHit s;
    s.geometry = g;
    s.hitPoint = s.position = Vec3(h.position.x, h.position.y, h.position.z);
    s.normal = Vec3(h.normal.x, h.normal.y, h.normal.z);
    s.direction = Vec3(h.direction.x, h.direction.y, h.direction.z);
    if (g.flat) {
        // SPEC §8: flat shading evaluates the face at its centroid (L and V from there too).
        s.position = Vec3(g.px, g.py, g.pz);
        s.direction = towardsCentroid(g, origin);
    }
    return s;
}

}  // namespace illum
