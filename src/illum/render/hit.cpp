#include "illum/render/hit.h"

#include <limits>

#include "illum/shading/depth_cue.h"

namespace illum {

namespace {
constexpr double kRelativeOffset = 2e-5;  // of the scene's size
constexpr int kStackLights = 16;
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
    Vec3 p = ray.origin + static_cast<double>(hit.t) * ray.direction;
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

Rgb ShadingContext::shadePrimary(const Ray& ray, const Hit& hit, std::uint64_t& shadowRays) const {
    const SceneDescription& d = data_.description;
    const HitSurface h = surfaceAt(ray, hit);
    const Material& material = d.materials[h.material];

    std::span<const Rgb> visibility;
    Rgb stackVisibility[kStackLights];
    thread_local std::vector<Rgb> heapVisibility;
    if (d.shadows && !d.lights.empty()) {
        Rgb* vis = stackVisibility;
        if (d.lights.size() > kStackLights) {
            heapVisibility.resize(d.lights.size());  // grows once per thread, never per ray
            vis = heapVisibility.data();
        }
        const Vec3 origin = h.surface.position + offset_ * h.surface.normal;
        for (std::size_t i = 0; i < d.lights.size(); ++i) {
            const Light& light = d.lights[i];
            Vec3 toLight;
            double distance = std::numeric_limits<double>::infinity();
            if (light.type == LightType::directional) {
                toLight = -light.direction;
            } else {
                toLight = light.position - origin;
                distance = glm::length(toLight);
                toLight /= distance;
            }
            vis[i] = Rgb(1.0);
            if (glm::dot(toLight, h.surface.normal) <= 0.0) continue;  // unlit anyway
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
            if (shadow.tfar < 0.0f) vis[i] = Rgb(0.0);
        }
        visibility = std::span<const Rgb>(vis, d.lights.size());
    }

    const Breakdown b =
        shade(h.surface, viewer_, material, d.ambient, d.lights, d.model, visibility);
    if (!d.depthCue) return b.total;
    const DepthCue& cue = *d.depthCue;
    const double depth = cue.radial ? glm::length(h.surface.position - eye_)
                                    : glm::dot(h.surface.position - eye_, forward_);
    return applyDepthCue(b.total, depthCueScale(cue, depth), cue.color);
}

}  // namespace illum
