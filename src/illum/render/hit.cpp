#include "illum/render/hit.h"

#include <array>
#include <cstring>
#include <limits>
#include <vector>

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

}  // namespace

LaneGeometry geometryOf(const detail::SceneData& d, unsigned geomID, unsigned primID) {
    LaneGeometry g;
    switch (d.kindOfGeometry[geomID]) {
        case detail::GeometryKind::spheres:
            g.material = d.spheres.material[primID];
            g.object = d.spheres.object[primID];
            g.sphere = true;
            g.cx = d.spheres.centerX[primID];
            g.cy = d.spheres.centerY[primID];
            g.cz = d.spheres.centerZ[primID];
            g.radius = d.spheres.radius[primID];
            break;
        case detail::GeometryKind::planes: {
            const Vec3& n = d.planes.normal[primID];
            g.material = d.planes.material[primID];
            g.object = d.planes.object[primID];
            g.nx = static_cast<float>(n.x);
            g.ny = static_cast<float>(n.y);
            g.nz = static_cast<float>(n.z);
            break;
        }
        case detail::GeometryKind::triangles: {
            const Vec3& n = d.triangles.faceNormal[primID];
            g.material = d.triangles.material[primID];
            g.object = d.triangles.object[primID];
            g.nx = static_cast<float>(n.x);
            g.ny = static_cast<float>(n.y);
            g.nz = static_cast<float>(n.z);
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
      offset_(kRelativeOffset * data.scale) {}

float ShadingContext::lightVisibility(const Vec3& position, const Vec3& normal, const Light& light,
                                      std::uint64_t& shadowRays) const {
    const Vec3 origin = position + offset_ * normal;
    Vec3 toLight;
    double distance = std::numeric_limits<double>::infinity();
    if (light.type == LightType::directional) {
        toLight = -light.direction;
    } else {
        toLight = light.position - origin;
        distance = glm::length(toLight);
        if (!(distance > offset_)) return 1.0f;
        toLight /= distance;
    }
    if (glm::dot(toLight, normal) <= 0.0) return 1.0f;  // unlit anyway: no ray needed
    RTCRay shadow;
    shadow.org_x = static_cast<float>(origin.x);
    shadow.org_y = static_cast<float>(origin.y);
    shadow.org_z = static_cast<float>(origin.z);
    shadow.dir_x = static_cast<float>(toLight.x);
    shadow.dir_y = static_cast<float>(toLight.y);
    shadow.dir_z = static_cast<float>(toLight.z);
    shadow.tnear = 0.0f;
    shadow.tfar = static_cast<float>(distance - offset_);
    shadow.time = 0.0f;
    shadow.mask = 0xFFFFFFFFu;
    shadow.id = 0;
    shadow.flags = 0;
    RTCIntersectContext ictx;
    rtcInitIntersectContext(&ictx);
    rtcOccluded1(data_.scene, &ictx, &shadow);
    ++shadowRays;
    return shadow.tfar < 0.0f ? 0.0f : 1.0f;  // Embree sets tfar = −inf when occluded
}

ShadingContext::FourResult ShadingContext::shadeFour(const V3<Float4>& o, const V3<Float4>& dir,
                                                     Float4 t, const FourGeometry& g, int material,
                                                     int active, bool aovs,
                                                     std::uint64_t& shadowRays) const {
    const SceneDescription& d = data_.description;
    const HitGeometryT<Float4> hit =
        hitGeometryT(o, dir, t, g.sphere, g.center, g.radius, g.normal);
    const V3<Float4>& p = hit.position;
    const V3<Float4>& n = hit.normal;
    const V3<Float4> v = toViewer(hit.direction);

    // Shadow rays, lane by lane; per (lane, light) visibility in a buffer that grows once
    // per thread, never per ray.
    const std::size_t lightCount = d.lights.size();
    thread_local std::vector<float> visibility;
    if (d.shadows) {
        visibility.resize(static_cast<std::size_t>(kLanes4) * lightCount);
        for (int k = 0; k < kLanes4; ++k) {
            const Vec3 position(p.x[k], p.y[k], p.z[k]);
            const Vec3 normal(n.x[k], n.y[k], n.z[k]);
            for (std::size_t j = 0; j < lightCount; ++j)
                visibility[k * lightCount + j] =
                    k < active ? lightVisibility(position, normal, d.lights[j], shadowRays) : 1.0f;
        }
    }
    const auto visibilityOf = [&](std::size_t light) {
        if (!d.shadows) return broadcast3<Float4>(Rgb(1.0));
        Float4 f{};
        for (int k = 0; k < kLanes4; ++k) f[k] = visibility[k * lightCount + light];
        return V3<Float4>{f, f, f};
    };
    FourResult r;
    r.nDotL = Float4{};
    const SumsT<Float4> sums =
        shadeT<Float4>(p, n, v, d.materials[material], d.ambient, d.lights, d.model, visibilityOf,
                       Detail::sums, [&r](std::size_t i, const LightTermsT<Float4>& terms) {
                           if (i == 0) r.nDotL = terms.nDotL;
                       });
    r.color = sums.total;
    r.s0 = broadcast<Float4>(1.0);
    if (d.depthCue || aovs) {
        // The depth along the view axis (or, under radial depth cueing, the distance to the
        // eye) for depth cueing and the depth AOV.
        const bool radial = d.depthCue && d.depthCue->radial;
        const V3<Float4> fromEye = p - broadcast3<Float4>(eye_);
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
    r.reflected = r.transmitted = V3<Float4>{Float4{}, Float4{}, Float4{}};
    const Material& m = d.materials[material];
    if (d.maxDepth >= 1 && (m.reflection != Rgb(0.0) || m.transmission != Rgb(0.0))) {
        // Mirrors and glass: the secondary rays lane by lane, in double.
        for (int k = 0; k < active; ++k) {
            const Vec3 position(p.x[k], p.y[k], p.z[k]);
            const Vec3 direction(hit.direction.x[k], hit.direction.y[k], hit.direction.z[k]);
            const Vec3 outward =
                g.sphere[k]
                    ? glm::normalize(position - Vec3(g.center.x[k], g.center.y[k], g.center.z[k]))
                    : Vec3(g.normal.x[k], g.normal.y[k], g.normal.z[k]);
            const SecondaryTerms st =
                secondaryTerms(position, outward, direction, m, 1, shadowRays);
            r.reflected.x[k] = static_cast<float>(st.reflected.r);
            r.reflected.y[k] = static_cast<float>(st.reflected.g);
            r.reflected.z[k] = static_cast<float>(st.reflected.b);
            r.transmitted.x[k] = static_cast<float>(st.transmitted.r);
            r.transmitted.y[k] = static_cast<float>(st.transmitted.g);
            r.transmitted.z[k] = static_cast<float>(st.transmitted.b);
        }
        // SPEC: local + kr·I(reflected) + kt·I(transmitted), then depth cueing of the whole.
        const V3<Float4> composite = sums.total + r.reflected + r.transmitted;
        r.color = d.depthCue ? applyDepthCueT(composite, r.s0, d.depthCue->color) : composite;
    }
    return r;
}

ShadingContext::SecondaryTerms ShadingContext::secondaryTerms(const Vec3& position,
                                                              const Vec3& outward,
                                                              const Vec3& direction,
                                                              const Material& m, int depth,
                                                              std::uint64_t& rays) const {
    SecondaryTerms st;
    st.entering = glm::dot(direction, outward) < 0.0;
    const Vec3 facing = st.entering ? outward : -outward;  // the incident side
    st.reflectedDirection = reflect(direction, facing);
    if (m.transmission != Rgb(0.0)) {
        // SPEC: a ray leaving an object swaps ηi and ηr and flips N.
        const double outside = data_.description.ior;
        st.eta = st.entering ? outside / m.ior : m.ior / outside;
        if (const auto t = refract(direction, facing, st.eta)) {
            st.transmittedDirection = glm::normalize(*t);
        } else {
            st.totalInternalReflection = true;
        }
    }
    const SecondaryWeights w = secondaryWeights(m, st.totalInternalReflection);
    if (w.transmitted != Rgb(0.0))
        st.transmitted = w.transmitted * traceSecondary(position - offset_ * facing,
                                                        st.transmittedDirection, depth, rays);
    if (w.reflected != Rgb(0.0))
        st.reflected = w.reflected * traceSecondary(position + offset_ * facing,
                                                    st.reflectedDirection, depth, rays);
    return st;
}

Rgb ShadingContext::traceSecondary(const Vec3& origin, const Vec3& direction, int depth,
                                   std::uint64_t& rays) const {
    const SceneDescription& d = data_.description;
    RTCRayHit rh;
    rh.ray.org_x = static_cast<float>(origin.x);
    rh.ray.org_y = static_cast<float>(origin.y);
    rh.ray.org_z = static_cast<float>(origin.z);
    rh.ray.dir_x = static_cast<float>(direction.x);
    rh.ray.dir_y = static_cast<float>(direction.y);
    rh.ray.dir_z = static_cast<float>(direction.z);
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = std::numeric_limits<float>::infinity();
    rh.ray.time = 0.0f;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    RTCIntersectContext ictx;
    rtcInitIntersectContext(&ictx);
    rtcIntersect1(data_.scene, &ictx, &rh);
    ++rays;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return miss_;
    const LaneGeometry g = geometryOf(data_, rh.hit.geomID, rh.hit.primID);
    const V3<double> o{origin.x, origin.y, origin.z};
    const V3<double> dir{direction.x, direction.y, direction.z};
    const V3<double> center{g.cx, g.cy, g.cz};
    const V3<double> fixed{g.nx, g.ny, g.nz};
    const HitGeometryT<double> h = hitGeometryT(o, dir, static_cast<double>(rh.ray.tfar), g.sphere,
                                                center, static_cast<double>(g.radius), fixed);
    const Vec3 p(h.position.x, h.position.y, h.position.z);
    const Vec3 n(h.normal.x, h.normal.y, h.normal.z);
    std::vector<Rgb>& visibility = secondaryVisibility();
    visibility.assign(d.lights.size(), Rgb(1.0));
    if (d.shadows)
        for (std::size_t i = 0; i < d.lights.size(); ++i)
            visibility[i] = Rgb(lightVisibility(p, n, d.lights[i], rays));
    const Material& m = d.materials[g.material];
    // The viewer of a secondary hit is where its ray came from: V = −D.
    Rgb color = shade({p, n}, -direction, m, d.ambient, d.lights, d.model,
                      d.shadows ? std::span<const Rgb>(visibility) : std::span<const Rgb>())
                    .total;
    if (depth < d.maxDepth && (m.reflection != Rgb(0.0) || m.transmission != Rgb(0.0))) {
        const SecondaryTerms st =
            secondaryTerms(p, outwardNormal(g, p), direction, m, depth + 1, rays);
        color += st.reflected + st.transmitted;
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

}  // namespace

namespace {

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
    // The common case inside an object: every lane hit the same primitive. Then each packet
    // row of four lanes is one group, loaded straight from Embree's arrays.
    const unsigned geom0 = packet.hit.geomID[0];
    const unsigned prim0 = packet.hit.primID[0];
    bool uniform = geom0 != RTC_INVALID_GEOMETRY_ID;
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
    int count = 0;
    for (int lane = 0; lane < kPacket; ++lane) {
        if (!valid[lane] || packet.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) continue;
        geometry[lane] = geometryOf(data_, packet.hit.geomID[lane], packet.hit.primID[lane]);
        // Insertion by material: the hits of one material end up side by side.
        int j = count++;
        for (; j > 0 && geometry[order[j - 1]].material > geometry[lane].material; --j)
            order[j] = order[j - 1];
        order[j] = lane;
    }
    for (int start = 0; start < count;) {
        const int material = geometry[order[start]].material;
        int end = start;
        while (end < count && end - start < kLanes4 && geometry[order[end]].material == material)
            ++end;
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
        }
        const FourResult r = shadeFour(o, dir, t, g, material, end - start, out.aovs, shadowRays);
        for (int k = 0; k < end - start; ++k) storeLane(r, k, lanes[k], out);
        start = end;
    }
}

}  // namespace illum
