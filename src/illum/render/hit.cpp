#include "illum/render/hit.h"

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "illum/shading/depth_cue.h"
#include "illum/shading/optics.h"
#include "illum/shading/terms_core.h"

namespace illum {

namespace {

constexpr double kRelativeOffset = 2e-5;  // of the scene's size

// Per-light visibility of one secondary hit; one buffer per thread and recursion is not
// needed because the buffer is consumed before the next level is traced.
std::vector<Rgb>& secondaryVisibility() {
    thread_local std::vector<Rgb> buffer;
    return buffer;
}
constexpr int kPacket = 16;

// One ray from `origin` along `direction` to `tfar`, for rtcOccluded1 or rtcIntersect1.
void setRay(RTCRay& ray, const Vec3& origin, const Vec3& direction, float tfar) {
    ray.org_x = static_cast<float>(origin.x);
    ray.org_y = static_cast<float>(origin.y);
    ray.org_z = static_cast<float>(origin.z);
    ray.dir_x = static_cast<float>(direction.x);
    ray.dir_y = static_cast<float>(direction.y);
    ray.dir_z = static_cast<float>(direction.z);
    ray.tnear = 0.0f;
    ray.tfar = tfar;
    ray.time = 0.0f;
    ray.mask = 0xFFFFFFFFu;
    ray.id = 0;
    ray.flags = 0;
}

RTCRayHit rayHit(const Vec3& origin, const Vec3& direction, float tfar) {
    RTCRayHit rh;
    setRay(rh.ray, origin, direction, tfar);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return rh;
}

}  // namespace

LaneGeometry geometryOf(const detail::SceneData& d, unsigned geomID, unsigned primID, float u,
                        float v, const float* ng) {
    LaneGeometry g;
    const auto setNormal = [&g](const Vec3& n) {
        g.nx = g.gx = static_cast<float>(n.x);
        g.ny = g.gy = static_cast<float>(n.y);
        g.nz = g.gz = static_cast<float>(n.z);
    };
    switch (d.geometry->kindOfGeometry[geomID]) {
        case detail::GeometryKind::spheres:
            g.material = d.geometry->spheres.material[primID];
            g.object = d.geometry->spheres.object[primID];
            g.sphere = true;
            g.cx = d.geometry->spheres.centerX[primID];
            g.cy = d.geometry->spheres.centerY[primID];
            g.cz = d.geometry->spheres.centerZ[primID];
            g.radius = d.geometry->spheres.radius[primID];
            break;
        case detail::GeometryKind::planes:
            g.material = d.geometry->planes.material[primID];
            g.object = d.geometry->planes.object[primID];
            setNormal(d.geometry->planes.normal[primID]);
            break;
        case detail::GeometryKind::triangles:
            g.material = d.geometry->triangles.material[primID];
            g.object = d.geometry->triangles.object[primID];
            setNormal(d.geometry->triangles.faceNormal[primID]);
            break;
        case detail::GeometryKind::mesh: {
            const int index = d.geometry->meshOfGeometry[geomID];
            const detail::MeshSet& m = d.geometry->meshes[static_cast<std::size_t>(index)];
            g.mesh = index;
            g.primitive = primID;
            g.material = m.materialOf(primID);
            g.object = m.object;
            g.b1 = u;
            g.b2 = v;
            // In float, as the lanes will use it: this runs for every mesh hit. The face normal
            // is Embree's Ng where the caller has it (cross(v1 − v0, v2 − v0), as here).
            const std::uint32_t* t = m.indices + 3 * static_cast<std::size_t>(primID);
            const float* p0 = m.positions + 3 * static_cast<std::size_t>(t[0]);
            const float* p1 = m.positions + 3 * static_cast<std::size_t>(t[1]);
            const float* p2 = m.positions + 3 * static_cast<std::size_t>(t[2]);
            float fx = 0, fy = 0, fz = 0;
            if (ng) {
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

void initPacket(RTCRayHit16& packet) {
    for (int lane = 0; lane < kPacket; ++lane) {
        packet.ray.time[lane] = 0.0f;
        packet.ray.mask[lane] = 0xFFFFFFFFu;
        packet.ray.id[lane] = static_cast<unsigned>(lane);
        packet.ray.flags[lane] = 0;
    }
}

void resetPacketHits(RTCRayHit16& packet) {
    for (int lane = 0; lane < kPacket; ++lane) {
        packet.ray.tnear[lane] = 0.0f;
        packet.ray.tfar[lane] = std::numeric_limits<float>::infinity();
        packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
    }
}

ShadingContext::ShadingContext(const detail::SceneData& data, const Camera& camera)
    : data_(data),
      // An orthographic camera has no single eye: its viewer is at infinity.
      infiniteViewer_(data.description.infiniteViewer || camera.orthographic()),
      eye_(camera.eye()),
      forward_(camera.forward()),
      miss_(data.description.depthCue ? data.description.depthCue->color
                                      : data.description.background),
      offset_(kRelativeOffset * data.scale) {
    // Gouraud: the model at every vertex of such meshes, once per frame, lit from both sides.
    const SceneDescription& d = data.description;
    gouraud_.resize(data.geometry->meshes.size());
    for (std::size_t i = 0; i < data.geometry->meshes.size(); ++i) {
        const detail::MeshSet& m = data.geometry->meshes[i];
        if (m.mode != ShadingMode::gouraud) continue;
        std::vector<float>& out = gouraud_[i];
        out.assign(18 * m.vertexCount, 0.0f);
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, m.vertexCount, 1024),
            [&](const tbb::blocked_range<std::size_t>& r) {
                std::uint64_t rays = 0;
                std::vector<Rgb> visibility(d.lights.size(), Rgb(1.0));
                for (std::size_t vtx = r.begin(); vtx != r.end(); ++vtx) {
                    const auto id = static_cast<std::uint32_t>(vtx);
                    const Vec3 p = m.position(id);
                    const Vec3 outward = m.normal(id);
                    const Material& material =
                        d.materials[m.vertexMaterial.empty() ? m.groupMaterials[0]
                                                             : std::max(m.vertexMaterial[vtx], 0)];
                    const Vec3 v = infiniteViewer_ ? -forward_ : safeNormalize(eye_ - p);
                    for (int side = 0; side < 2; ++side) {
                        const Vec3 n = side == 0 ? outward : -outward;
                        if (d.shadows)
                            for (std::size_t l = 0; l < d.lights.size(); ++l)
                                visibility[l] = lightVisibility(p, n, d.lights[l], rays);
                        const Breakdown b = shade(
                            {p, n}, v, material, d.ambient, d.lights, d.model,
                            d.shadows ? std::span<const Rgb>(visibility) : std::span<const Rgb>());
                        float* o = &out[18 * vtx + 9 * static_cast<std::size_t>(side)];
                        for (int c = 0; c < 3; ++c) {
                            o[c] = static_cast<float>(b.ambient[c]);
                            o[3 + c] = static_cast<float>(b.diffuse[c]);
                            o[6 + c] = static_cast<float>(b.specular[c]);
                        }
                    }
                }
            });
    }
}

const float* ShadingContext::gouraudTerms(int mesh, std::uint32_t vertex, bool front) const {
    return &gouraud_[static_cast<std::size_t>(mesh)]
                    [18 * static_cast<std::size_t>(vertex) + (front ? 0 : 9)];
}

Vec3 ShadingContext::shadowOrigin(const LaneGeometry& g, const Vec3& p, const Vec3& facing) const {
    if (g.mesh < 0 || g.flat || glm::dot(facing, Vec3(g.gx, g.gy, g.gz)) < 0.0) return p;
    const detail::MeshSet& m = data_.geometry->meshes[static_cast<std::size_t>(g.mesh)];
    const std::uint32_t* t = m.indices + 3 * static_cast<std::size_t>(g.primitive);
    const double w[3] = {1.0 - g.b1 - g.b2, g.b1, g.b2};
    // Each vertex's tangent plane, p projected onto it, blended with the barycentrics.
    Vec3 q(0.0);
    for (int k = 0; k < 3; ++k) {
        const Vec3 v = m.position(t[k]);
        const Vec3 n = m.normal(t[k]);
        q += w[k] * (p - std::min(glm::dot(p - v, n), 0.0) * n);
    }
    return q;
}

SurfaceFactors ShadingContext::factorsAt(const LaneGeometry& g) const {
    SurfaceFactors f;
    const Material& m = data_.description.materials[g.material];
    f.opacity = m.opacity;
    if (!g.textured) return f;
    const MaterialMaps& maps = data_.description.materialMaps[g.material];
    const auto rgb = [&](const TextureMap& map) {
        const glm::vec4 s = map.sample(g.u, g.v);
        return Rgb(s.r, s.g, s.b);
    };
    if (maps.ambient) f.ambient = rgb(maps.ambient);
    if (maps.diffuse) {
        f.diffuse = rgb(maps.diffuse);
        // MTL: without map_Ka the ambient follows the diffuse texture (ka·Od with Od textured).
        if (!maps.ambient) f.ambient = f.diffuse;
    }
    if (maps.specular) f.specular = rgb(maps.specular);
    if (maps.emission) f.emission = rgb(maps.emission);
    if (maps.opacity) f.opacity *= maps.opacity.sampleScalar(g.u, g.v);
    return f;
}

SurfaceHit ShadingContext::surfaceHit(const Vec3& origin, const Vec3& direction, double t,
                                      const LaneGeometry& g) const {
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
        // SPEC: flat shading evaluates the face at its centroid (L and V from there too).
        s.position = Vec3(g.px, g.py, g.pz);
        s.direction = safeNormalize(s.position - origin);
    }
    return s;
}

Breakdown ShadingContext::localTerms(const SurfaceHit& hit, const Vec3& toViewer,
                                     std::span<const Rgb> visibility,
                                     std::span<LightTerms> perLight) const {
    const SceneDescription& d = data_.description;
    const LaneGeometry& g = hit.geometry;
    const Material& m = d.materials[g.material];
    Breakdown b;
    if (g.gouraud) {
        // Gouraud: the vertex terms, interpolated with the hit's barycentrics.
        const detail::MeshSet& mesh = data_.geometry->meshes[static_cast<std::size_t>(g.mesh)];
        const std::uint32_t* t = mesh.indices + 3 * static_cast<std::size_t>(g.primitive);
        const bool front = glm::dot(Vec3(g.gx, g.gy, g.gz), hit.direction) <= 0.0;
        const double w[3] = {1.0 - g.b1 - g.b2, g.b1, g.b2};
        b.toViewer = toViewer;
        for (int k = 0; k < 3; ++k) {
            const float* v = gouraudTerms(g.mesh, t[k], front);
            b.ambient += w[k] * Rgb(v[0], v[1], v[2]);
            b.diffuse += w[k] * Rgb(v[3], v[4], v[5]);
            b.specular += w[k] * Rgb(v[6], v[7], v[8]);
        }
        b.emission = m.emission;
        for (LightTerms& l : perLight) l = LightTerms{};
    } else {
        b = shade({hit.position, hit.normal}, toViewer, m, d.ambient, d.lights, d.model, visibility,
                  perLight);
    }
    if (g.textured) {
        const SurfaceFactors f = factorsAt(g);
        b.ambient *= f.ambient;
        b.diffuse *= f.diffuse;
        b.specular *= f.specular;
        b.emission *= f.emission;
    }
    b.total = b.ambient + b.diffuse + b.specular + b.emission;
    return b;
}

Rgb ShadingContext::lightVisibility(const Vec3& position, const Vec3& normal, const Light& light,
                                    std::uint64_t& shadowRays) const {
    Vec3 origin = position + offset_ * normal;
    Vec3 toLight;
    double distance = std::numeric_limits<double>::infinity();
    if (light.type == LightType::directional) {
        toLight = -light.direction;
    } else {
        toLight = light.position - origin;
        distance = glm::length(toLight);
        if (!(distance > offset_)) return Rgb(1.0);
        toLight /= distance;
    }
    if (glm::dot(toLight, normal) <= 0.0) return Rgb(1.0);  // unlit anyway: no ray needed
    RTCIntersectContext ictx;
    rtcInitIntersectContext(&ictx);
    if (!data_.anyTransparent) {
        RTCRay shadow;
        setRay(shadow, origin, toLight, static_cast<float>(distance - offset_));
        rtcOccluded1(data_.geometry->scene, &ictx, &shadow);
        ++shadowRays;
        return Rgb(shadow.tfar < 0.0f ? 0.0 : 1.0);  // Embree sets tfar = −inf when occluded
    }
    // Glass and dissolved surfaces let light through: kt·Tc (and 1 − d) at each one on the
    // way, no bending (no caustics); an opaque one stops it.
    Rgb through(1.0);
    double left = distance - offset_;
    constexpr int kMaxSurfaces = 64;
    for (int i = 0; i < kMaxSurfaces && left > 0.0; ++i) {
        RTCRayHit rh = rayHit(origin, toLight, static_cast<float>(std::min(left, 3.0e38)));
        rtcIntersect1(data_.geometry->scene, &ictx, &rh);
        ++shadowRays;
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return through;
        const LaneGeometry g = geometryOf(data_, rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v);
        through *=
            shadowTransmittance(data_.description.materials[g.material], factorsAt(g).opacity);
        if (through == Rgb(0.0)) return through;
        const double t = static_cast<double>(rh.ray.tfar);
        origin += (t + offset_) * toLight;
        left -= t + offset_;
    }
    return through;
}

ShadingContext::FourResult ShadingContext::shadeFour(const V3<Float4>& o, const V3<Float4>& dir,
                                                     Float4 t, const FourGeometry& g, int material,
                                                     int active, bool aovs,
                                                     std::uint64_t& shadowRays) const {
    const SceneDescription& d = data_.description;
    HitGeometryT<Float4> hit =
        hitGeometryT(o, dir, t, g.sphere, g.center, g.radius, g.normal, g.geometric);
    const V3<Float4> hitPoint = hit.position;
    if (g.flat) {
        // SPEC: flat faces are shaded at their centroids, L and V taken there.
        for (int k = 0; k < kLanes4; ++k) {
            const LaneGeometry* lane = g.lanes[k];
            if (!lane || !lane->flat) continue;
            const Vec3 c(lane->px, lane->py, lane->pz);
            const Vec3 to = safeNormalize(c - Vec3(o.x[k], o.y[k], o.z[k]));
            hit.position.x[k] = lane->px;
            hit.position.y[k] = lane->py;
            hit.position.z[k] = lane->pz;
            hit.direction.x[k] = static_cast<float>(to.x);
            hit.direction.y[k] = static_cast<float>(to.y);
            hit.direction.z[k] = static_cast<float>(to.z);
        }
    }
    const V3<Float4>& p = hit.position;
    const V3<Float4>& n = hit.normal;
    const V3<Float4> v = toViewer(hit.direction);
    const Material& m = d.materials[material];
    const V3<Float4> zero3{Float4{}, Float4{}, Float4{}};

    FourResult r;
    r.nDotL = Float4{};
    SumsT<Float4> sums{zero3, zero3, zero3, zero3, zero3};
    if (g.gouraud) {
        // Gouraud: the vertex terms of the frame, interpolated (no per-pixel model).
        for (int k = 0; k < active; ++k) {
            const LaneGeometry& lane = *g.lanes[k];
            const detail::MeshSet& mesh =
                data_.geometry->meshes[static_cast<std::size_t>(lane.mesh)];
            const std::uint32_t* tri = mesh.indices + 3 * static_cast<std::size_t>(lane.primitive);
            const bool front = lane.gx * dir.x[k] + lane.gy * dir.y[k] + lane.gz * dir.z[k] <= 0.0f;
            const float w[3] = {1.0f - lane.b1 - lane.b2, lane.b1, lane.b2};
            for (int c = 0; c < 3; ++c) {
                const float* vt = gouraudTerms(lane.mesh, tri[c], front);
                sums.ambient.x[k] += w[c] * vt[0];
                sums.ambient.y[k] += w[c] * vt[1];
                sums.ambient.z[k] += w[c] * vt[2];
                sums.diffuse.x[k] += w[c] * vt[3];
                sums.diffuse.y[k] += w[c] * vt[4];
                sums.diffuse.z[k] += w[c] * vt[5];
                sums.specular.x[k] += w[c] * vt[6];
                sums.specular.y[k] += w[c] * vt[7];
                sums.specular.z[k] += w[c] * vt[8];
            }
        }
        if (m.emission != Rgb(0.0)) sums.emission = broadcast3<Float4>(m.emission);
        sums.total = sums.ambient + sums.diffuse + sums.specular + sums.emission;
        if (aovs && !d.lights.empty()) {
            const LightTermsT<Float4> first =
                lightTermsT(p, n, v, m, d.lights[0], d.model.specularModel,
                            broadcast3<Float4>(Rgb(1.0)), Detail::sums);
            r.nDotL = first.nDotL;
        }
    } else {
        // Shadow rays, lane by lane; per (lane, light) visibility in a buffer that grows
        // once per thread, never per ray.
        const std::size_t lightCount = d.lights.size();
        thread_local std::vector<Rgb> visibility;
        if (d.shadows) {
            visibility.resize(static_cast<std::size_t>(kLanes4) * lightCount);
            for (int k = 0; k < kLanes4; ++k) {
                Vec3 position(p.x[k], p.y[k], p.z[k]);
                const Vec3 normal(n.x[k], n.y[k], n.z[k]);
                if (g.lanes[k] && k < active)
                    position = shadowOrigin(*g.lanes[k], position, normal);
                for (std::size_t j = 0; j < lightCount; ++j)
                    visibility[k * lightCount + j] =
                        k < active ? lightVisibility(position, normal, d.lights[j], shadowRays)
                                   : Rgb(1.0);
            }
        }
        const auto visibilityOf = [&](std::size_t light) {
            if (!d.shadows) return broadcast3<Float4>(Rgb(1.0));
            V3<Float4> f{};
            for (int k = 0; k < kLanes4; ++k) {
                const Rgb& c = visibility[k * lightCount + light];
                f.x[k] = static_cast<float>(c.r);
                f.y[k] = static_cast<float>(c.g);
                f.z[k] = static_cast<float>(c.b);
            }
            return f;
        };
        sums = shadeT<Float4>(p, n, v, m, d.ambient, d.lights, d.model, visibilityOf, Detail::sums,
                              [&r](std::size_t i, const LightTermsT<Float4>& terms) {
                                  if (i == 0) r.nDotL = terms.nDotL;
                              });
    }
    Float4 opacity = broadcast<Float4>(m.opacity);
    if (g.textured) {
        // The material's maps, lane by lane: factors on the terms (they are linear in ka·Od,
        // kd·Od and ks·Os) and on d.
        V3<Float4> fa = broadcast3<Float4>(Rgb(1.0)), fd = fa, fs = fa, fe = fa;
        for (int k = 0; k < active; ++k) {
            const SurfaceFactors f = factorsAt(*g.lanes[k]);
            fa.x[k] = static_cast<float>(f.ambient.r);
            fa.y[k] = static_cast<float>(f.ambient.g);
            fa.z[k] = static_cast<float>(f.ambient.b);
            fd.x[k] = static_cast<float>(f.diffuse.r);
            fd.y[k] = static_cast<float>(f.diffuse.g);
            fd.z[k] = static_cast<float>(f.diffuse.b);
            fs.x[k] = static_cast<float>(f.specular.r);
            fs.y[k] = static_cast<float>(f.specular.g);
            fs.z[k] = static_cast<float>(f.specular.b);
            fe.x[k] = static_cast<float>(f.emission.r);
            fe.y[k] = static_cast<float>(f.emission.g);
            fe.z[k] = static_cast<float>(f.emission.b);
            opacity[k] = static_cast<float>(f.opacity);
        }
        sums.ambient = sums.ambient * fa;
        sums.diffuse = sums.diffuse * fd;
        sums.specular = sums.specular * fs;
        sums.emission = sums.emission * fe;
        sums.total = sums.ambient + sums.diffuse + sums.specular + sums.emission;
    }
    r.color = sums.total;
    r.s0 = broadcast<Float4>(1.0);
    if (d.depthCue || aovs) {
        // The depth along the view axis (or, under radial depth cueing, the distance to the
        // eye) of the point the ray met, for depth cueing and the depth AOV.
        const bool radial = d.depthCue && d.depthCue->radial;
        const V3<Float4> fromEye = hitPoint - broadcast3<Float4>(eye_);
        r.depth =
            radial ? sqrtOf(dot(fromEye, fromEye)) : dot(fromEye, broadcast3<Float4>(forward_));
    }
    if (d.depthCue) {
        r.s0 = depthCueScaleT(*d.depthCue, r.depth);
        r.color = applyDepthCueT(sums.total, r.s0, d.depthCue->color);
    }
    if (aovs) {
        r.ambient = sums.ambient;
        r.diffuse = sums.diffuse;
        r.specular = sums.specular;
        r.normal = n;
    }
    r.reflected = r.transmitted = zero3;
    const bool secondary =
        d.maxDepth >= 1 && (m.reflection != Rgb(0.0) || m.transmission != Rgb(0.0));
    bool dissolved = false;
    for (int k = 0; k < active; ++k) dissolved = dissolved || opacity[k] < 1.0f;
    if (secondary || (dissolved && d.maxDepth >= 1)) {
        // Mirrors, glass and dissolved surfaces: the secondary rays lane by lane, in double.
        V3<Float4> behind = zero3;
        for (int k = 0; k < active; ++k) {
            const Vec3 position(p.x[k], p.y[k], p.z[k]);
            const Vec3 point(hitPoint.x[k], hitPoint.y[k], hitPoint.z[k]);
            const Vec3 direction(hit.direction.x[k], hit.direction.y[k], hit.direction.z[k]);
            const Vec3 sphereNormal =
                g.sphere[k]
                    ? glm::normalize(position - Vec3(g.center.x[k], g.center.y[k], g.center.z[k]))
                    : Vec3(0.0);
            const Vec3 outward = g.sphere[k]
                                     ? sphereNormal
                                     : Vec3(g.geometric.x[k], g.geometric.y[k], g.geometric.z[k]);
            const Vec3 shadingOutward = g.sphere[k]  ? sphereNormal
                                        : g.lanes[k] ? outwardShadingNormal(*g.lanes[k], position)
                                                     : outward;
            if (secondary) {
                const SecondaryTerms st =
                    secondaryTerms(position, outward, direction, m, 1, shadowRays, shadingOutward);
                r.reflected.x[k] = static_cast<float>(st.reflected.r);
                r.reflected.y[k] = static_cast<float>(st.reflected.g);
                r.reflected.z[k] = static_cast<float>(st.reflected.b);
                r.transmitted.x[k] = static_cast<float>(st.transmitted.r);
                r.transmitted.y[k] = static_cast<float>(st.transmitted.g);
                r.transmitted.z[k] = static_cast<float>(st.transmitted.b);
            }
            if (opacity[k] < 1.0f) {
                // MTL's dissolve: what lies behind, along the same ray.
                const Vec3 through = Vec3(dir.x[k], dir.y[k], dir.z[k]) /
                                     glm::length(Vec3(dir.x[k], dir.y[k], dir.z[k]));
                const Rgb c = traceSecondary(point + offset_ * through, through, 1, shadowRays);
                behind.x[k] = static_cast<float>(c.r);
                behind.y[k] = static_cast<float>(c.g);
                behind.z[k] = static_cast<float>(c.b);
            }
        }
        // SPEC: local + kr·I(reflected) + kt·I(transmitted); a dissolved surface blends that
        // with what lies behind it, d·(...) + (1 − d)·I(behind); then depth cueing.
        V3<Float4> composite = sums.total + r.reflected + r.transmitted;
        if (dissolved) composite = dissolveT(opacity, composite, behind);
        r.color = d.depthCue ? applyDepthCueT(composite, r.s0, d.depthCue->color) : composite;
    }
    return r;
}

ShadingContext::SecondaryTerms ShadingContext::secondaryTerms(
    const Vec3& position, const Vec3& outward, const Vec3& direction, const Material& m, int depth,
    std::uint64_t& rays, const Vec3& shadingOutward) const {
    SecondaryTerms st;
    // Which side the ray is on comes from the geometric normal; the bending from the
    // shading normal (a smooth mesh refracts smoothly).
    st.entering = glm::dot(direction, outward) < 0.0;
    Vec3 facing = st.entering ? shadingOutward : -shadingOutward;  // the incident side
    if (glm::dot(facing, direction) > 0.0) facing = st.entering ? outward : -outward;
    const Vec3 offsetSide = st.entering ? outward : -outward;
    st.reflectedDirection = reflect(direction, facing);
    const double outside = data_.description.ior;
    const double etaI = st.entering ? outside : m.ior;
    const double etaR = st.entering ? m.ior : outside;
    if (m.transmission != Rgb(0.0)) {
        // SPEC: a ray leaving an object swaps ηi and ηr and flips N.
        st.eta = etaI / etaR;
        if (const auto t = refract(direction, facing, st.eta)) {
            st.transmittedDirection = glm::normalize(*t);
        } else {
            st.totalInternalReflection = true;
        }
    }
    double fresnel = 0.0;
    if (m.fresnel == FresnelMode::schlick) {
        // Schlick with the angle on the denser side (the larger of θi, θt), so that the
        // factor reaches 1 at the critical angle.
        double c = -glm::dot(direction, facing);
        if (etaI > etaR && !st.totalInternalReflection && m.transmission != Rgb(0.0))
            c = -glm::dot(st.transmittedDirection, facing);
        fresnel = schlick(std::abs(c), etaI, etaR);
    }
    const SecondaryWeights w = secondaryWeights(m, st.totalInternalReflection, fresnel);
    if (w.transmitted != Rgb(0.0))
        st.transmitted = w.transmitted * traceSecondary(position - offset_ * offsetSide,
                                                        st.transmittedDirection, depth, rays);
    if (w.reflected != Rgb(0.0))
        st.reflected = w.reflected * traceSecondary(position + offset_ * offsetSide,
                                                    st.reflectedDirection, depth, rays);
    return st;
}

Rgb ShadingContext::traceSecondary(const Vec3& origin, const Vec3& direction, int depth,
                                   std::uint64_t& rays) const {
    const SceneDescription& d = data_.description;
    RTCRayHit rh = rayHit(origin, direction, std::numeric_limits<float>::infinity());
    RTCIntersectContext ictx;
    rtcInitIntersectContext(&ictx);
    rtcIntersect1(data_.geometry->scene, &ictx, &rh);
    ++rays;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return miss_;
    const LaneGeometry g = geometryOf(data_, rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v);
    const SurfaceHit h = surfaceHit(origin, direction, static_cast<double>(rh.ray.tfar), g);
    std::vector<Rgb>& visibility = secondaryVisibility();
    visibility.assign(d.lights.size(), Rgb(1.0));
    if (d.shadows && !g.gouraud) {
        const Vec3 from = shadowOrigin(g, h.position, h.normal);
        for (std::size_t i = 0; i < d.lights.size(); ++i)
            visibility[i] = lightVisibility(from, h.normal, d.lights[i], rays);
    }
    const Material& m = d.materials[g.material];
    // The viewer of a secondary hit is where its ray came from: V = −D.
    Rgb color =
        localTerms(h, -h.direction,
                   d.shadows ? std::span<const Rgb>(visibility) : std::span<const Rgb>(), {})
            .total;
    if (depth < d.maxDepth) {
        if (m.reflection != Rgb(0.0) || m.transmission != Rgb(0.0)) {
            const SecondaryTerms st =
                secondaryTerms(h.hitPoint, outwardNormal(g, h.hitPoint), direction, m, depth + 1,
                               rays, outwardShadingNormal(g, h.hitPoint));
            color += st.reflected + st.transmitted;
        }
        const double alpha = factorsAt(g).opacity;
        if (alpha < 1.0)
            color = dissolveT(
                alpha, color,
                traceSecondary(h.hitPoint + offset_ * direction, direction, depth + 1, rays));
    }
    return color;
}

namespace {

Float4 load4(const float* p) {
    Float4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

void store4(float* p, Float4 v) { std::memcpy(p, &v, sizeof v); }

// Writes lane k of `r` into lane `lane` of `out`.
void storeLane(const ShadingContext::FourResult& r, int k, int lane, PacketOutput& out) {
    using C = PacketOutput;
    const auto put3 = [&](int channel, const V3<Float4>& v) {
        out.value[channel][lane] = v.x[k];
        out.value[channel + 1][lane] = v.y[k];
        out.value[channel + 2][lane] = v.z[k];
    };
    put3(C::kColor, r.color);
    if (!out.aovs) return;
    put3(C::kAmbient, r.ambient);
    put3(C::kDiffuse, r.diffuse);
    put3(C::kSpecular, r.specular);
    put3(C::kNormal, r.normal);
    put3(C::kReflected, r.reflected);
    put3(C::kTransmitted, r.transmitted);
    out.value[C::kDepth][lane] = r.depth[k];
    out.value[C::kS0][lane] = r.s0[k];
    out.value[C::kNDotL][lane] = r.nDotL[k];
}

}  // namespace

void ShadingContext::shadePacket(const RTCRayHit16& packet, const int* valid, PacketOutput& out,
                                 std::uint64_t& shadowRays) const {
    // The common case inside an object: every lane hit the same sphere, plane or box face.
    // Then each packet row of four lanes is one group, loaded straight from Embree's arrays.
    const unsigned geom0 = packet.hit.geomID[0];
    const unsigned prim0 = packet.hit.primID[0];
    bool uniform = geom0 != RTC_INVALID_GEOMETRY_ID &&
                   data_.geometry->kindOfGeometry[geom0] != detail::GeometryKind::mesh;
    for (int lane = 0; lane < kPacket && uniform; ++lane)
        uniform =
            valid[lane] && packet.hit.geomID[lane] == geom0 && packet.hit.primID[lane] == prim0;
    if (uniform) {
        const LaneGeometry one = geometryOf(data_, geom0, prim0);
        FourGeometry g;
        g.sphere = Mask4{} + (one.sphere ? -1 : 0);
        g.center = {Float4{} + one.cx, Float4{} + one.cy, Float4{} + one.cz};
        g.radius = Float4{} + one.radius;
        g.normal = {Float4{} + one.nx, Float4{} + one.ny, Float4{} + one.nz};
        g.geometric = {Float4{} + one.gx, Float4{} + one.gy, Float4{} + one.gz};
        for (int row = 0; row < kPacket; row += kLanes4) {
            const V3<Float4> o{load4(&packet.ray.org_x[row]), load4(&packet.ray.org_y[row]),
                               load4(&packet.ray.org_z[row])};
            const V3<Float4> dir{load4(&packet.ray.dir_x[row]), load4(&packet.ray.dir_y[row]),
                                 load4(&packet.ray.dir_z[row])};
            const FourResult r = shadeFour(o, dir, load4(&packet.ray.tfar[row]), g, one.material,
                                           kLanes4, out.aovs, shadowRays);
            if (out.aovs) {
                for (int k = 0; k < kLanes4; ++k) storeLane(r, k, row + k, out);
                continue;
            }
            store4(&out.value[PacketOutput::kColor][row], r.color.x);
            store4(&out.value[PacketOutput::kColor + 1][row], r.color.y);
            store4(&out.value[PacketOutput::kColor + 2][row], r.color.z);
        }
        return;
    }

    std::array<LaneGeometry, kPacket> geometry;
    std::array<int, kPacket> order;
    // Groups are made of hits of one material shaded one way: Gouraud lanes apart.
    const auto keyOf = [](const LaneGeometry& lg) {
        return 2 * lg.material + (lg.gouraud ? 1 : 0);
    };
    int count = 0;
    for (int lane = 0; lane < kPacket; ++lane) {
        if (!valid[lane] || packet.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) continue;
        const float ng[3] = {packet.hit.Ng_x[lane], packet.hit.Ng_y[lane], packet.hit.Ng_z[lane]};
        geometry[lane] = geometryOf(data_, packet.hit.geomID[lane], packet.hit.primID[lane],
                                    packet.hit.u[lane], packet.hit.v[lane], ng);
        // Insertion by key: the hits of one group end up side by side.
        const int key = keyOf(geometry[lane]);
        int j = count++;
        for (; j > 0 && keyOf(geometry[order[j - 1]]) > key; --j) order[j] = order[j - 1];
        order[j] = lane;
    }
    for (int start = 0; start < count;) {
        const int key = keyOf(geometry[order[start]]);
        int end = start;
        while (end < count && end - start < kLanes4 && keyOf(geometry[order[end]]) == key) ++end;
        // Gather four lanes; idle ones repeat the first hit (harmless work, no NaN).
        int lanes[kLanes4];
        V3<Float4> o{}, dir{};
        Float4 t{};
        FourGeometry g{};
        for (int k = 0; k < kLanes4; ++k) {
            const int lane = order[start + std::min(k, end - start - 1)];
            lanes[k] = lane;
            const LaneGeometry& lg = geometry[lane];
            o.x[k] = packet.ray.org_x[lane];
            o.y[k] = packet.ray.org_y[lane];
            o.z[k] = packet.ray.org_z[lane];
            dir.x[k] = packet.ray.dir_x[lane];
            dir.y[k] = packet.ray.dir_y[lane];
            dir.z[k] = packet.ray.dir_z[lane];
            t[k] = packet.ray.tfar[lane];
            g.sphere[k] = lg.sphere ? -1 : 0;
            g.center.x[k] = lg.cx;
            g.center.y[k] = lg.cy;
            g.center.z[k] = lg.cz;
            g.radius[k] = lg.radius;
            g.normal.x[k] = lg.nx;
            g.normal.y[k] = lg.ny;
            g.normal.z[k] = lg.nz;
            g.geometric.x[k] = lg.gx;
            g.geometric.y[k] = lg.gy;
            g.geometric.z[k] = lg.gz;
            g.lanes[k] = &lg;
            g.flat = g.flat || lg.flat;
            g.textured = g.textured || lg.textured;
        }
        g.gouraud = (key & 1) != 0;
        const FourResult r = shadeFour(o, dir, t, g, key / 2, end - start, out.aovs, shadowRays);
        for (int k = 0; k < end - start; ++k) storeLane(r, k, lanes[k], out);
        start = end;
    }
}

}  // namespace illum
