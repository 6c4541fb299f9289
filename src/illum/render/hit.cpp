#include "illum/render/hit.h"

#include <algorithm>
#include <array>
#include <vector>

#include "illum/shading/depth_cue.h"
#include "illum/shading/terms_core.h"

namespace illum {

namespace {
constexpr double kRelativeOffset = 2e-5;  // of the scene's size
}  // namespace

ShadingContext::ShadingContext(const detail::SceneData& data, const Camera& camera)
    : data_(data),
      eye_(camera.eye()),
      forward_(camera.forward()),
      offset_(kRelativeOffset * data.scale) {
    const SceneDescription& d = data.description;
    // An orthographic camera has no single eye: its viewer is at infinity.
    viewer_.infinite = d.infiniteViewer || camera.orthographic();
    viewer_.position = camera.eye();
    viewer_.direction = camera.forward();
    miss_ = d.depthCue ? d.depthCue->color : d.background;
}

HitSurface ShadingContext::surfaceAt(const Ray& ray, const Hit& hit) const {
    HitSurface out;
    Vec3 p = ray.origin + hit.t * ray.direction;
    Vec3 n;
    switch (data_.kindOfGeometry[hit.geomID]) {
        case detail::GeometryKind::spheres: {
            const Vec3& c = data_.spheres.center[hit.primID];
            n = safeNormalize(p - c);
            p = c + data_.spheres.radiusD[hit.primID] * n;  // back onto the sphere, in double
            out.material = data_.spheres.material[hit.primID];
            break;
        }
        case detail::GeometryKind::planes: {
            n = data_.planes.normal[hit.primID];
            p -= glm::dot(p - data_.planes.point[hit.primID], n) * n;  // onto the plane
            out.material = data_.planes.material[hit.primID];
            break;
        }
        case detail::GeometryKind::triangles:
            n = data_.triangles.faceNormal[hit.primID];
            out.material = data_.triangles.material[hit.primID];
            break;
    }
    if (glm::dot(n, ray.direction) > 0.0) n = -n;  // two-sided: face the incoming ray
    out.surface = {p, n};
    return out;
}

double ShadingContext::lightVisibility(const SurfacePoint& surface, const Light& light,
                                       std::uint64_t& shadowRays) const {
    const Vec3 origin = surface.position + offset_ * surface.normal;
    Vec3 toLight;
    double distance = std::numeric_limits<double>::infinity();
    if (light.type == LightType::directional) {
        toLight = -light.direction;
    } else {
        toLight = light.position - origin;
        distance = glm::length(toLight);
        if (!(distance > offset_)) return 1.0;
        toLight /= distance;
    }
    if (glm::dot(toLight, surface.normal) <= 0.0) return 1.0;  // unlit anyway: no ray needed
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
    return shadow.tfar < 0.0f ? 0.0 : 1.0;  // Embree sets tfar = −inf when occluded
}

Rgb ShadingContext::depthCued(const Rgb& color, const Vec3& position) const {
    const auto& cue = data_.description.depthCue;
    if (!cue) return color;
    const double depth =
        cue->radial ? glm::length(position - eye_) : glm::dot(position - eye_, forward_);
    return applyDepthCue(color, depthCueScale(*cue, depth), cue->color);
}

void ShadingContext::shadeBatch(std::span<const Ray> rays, std::span<const Hit> hits,
                                std::span<Rgb> colors, std::uint64_t& shadowRays) const {
    const SceneDescription& d = data_.description;
    const std::size_t count = hits.size();
    const std::size_t lightCount = d.lights.size();
    std::array<HitSurface, kMaxBatch> surfaces;
    std::array<Vec3, kMaxBatch> views;
    std::array<int, kMaxBatch> order;
    // Per (hit, light) visibility; grows once per thread, never per ray.
    thread_local std::vector<float> visibility;
    if (d.shadows) visibility.resize(kMaxBatch * lightCount);
    for (std::size_t i = 0; i < count; ++i) {
        surfaces[i] = surfaceAt(rays[i], hits[i]);
        views[i] = toViewer(rays[i]);
        order[i] = static_cast<int>(i);
        if (d.shadows) {
            for (std::size_t j = 0; j < lightCount; ++j)
                visibility[i * lightCount + j] = static_cast<float>(
                    lightVisibility(surfaces[i].surface, d.lights[j], shadowRays));
        }
    }
    // Group the hits by material: each group of up to four is shaded in one go.
    std::stable_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count),
                     [&](int a, int b) { return surfaces[a].material < surfaces[b].material; });
    std::size_t start = 0;
    while (start < count) {
        const int material = surfaces[order[start]].material;
        std::size_t end = start;
        while (end < count && end - start < kLanes4 && surfaces[order[end]].material == material)
            ++end;
        V3<Float4> p{}, n{}, v{};
        for (int lane = 0; lane < kLanes4; ++lane) {
            // Idle lanes repeat the first hit: harmless work, no NaN.
            const std::size_t i = order[start + std::min<std::size_t>(lane, end - start - 1)];
            const SurfacePoint& s = surfaces[i].surface;
            p.x[lane] = static_cast<float>(s.position.x);
            p.y[lane] = static_cast<float>(s.position.y);
            p.z[lane] = static_cast<float>(s.position.z);
            n.x[lane] = static_cast<float>(s.normal.x);
            n.y[lane] = static_cast<float>(s.normal.y);
            n.z[lane] = static_cast<float>(s.normal.z);
            v.x[lane] = static_cast<float>(views[i].x);
            v.y[lane] = static_cast<float>(views[i].y);
            v.z[lane] = static_cast<float>(views[i].z);
        }
        const auto visibilityOf = [&](std::size_t light) {
            if (!d.shadows) return broadcast3<Float4>(Rgb(1.0));
            Float4 f{};
            for (int lane = 0; lane < kLanes4; ++lane) {
                const std::size_t i = order[start + std::min<std::size_t>(lane, end - start - 1)];
                f[lane] = visibility[i * lightCount + light];
            }
            return V3<Float4>{f, f, f};
        };
        const SumsT<Float4> sums =
            shadeT<Float4>(p, n, v, d.materials[material], d.ambient, d.lights, d.model,
                           visibilityOf, Detail::sums, [](std::size_t, const auto&) {});
        for (std::size_t k = start; k < end; ++k) {
            const auto lane = static_cast<int>(k - start);
            const std::size_t i = order[k];
            const Rgb total(sums.total.x[lane], sums.total.y[lane], sums.total.z[lane]);
            colors[i] = depthCued(total, surfaces[i].surface.position);
        }
        start = end;
    }
}

}  // namespace illum
