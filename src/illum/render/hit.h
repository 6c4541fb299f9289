#pragma once

// Turning an Embree hit into a shaded colour through the shading module. Internal to render.

#include <embree3/rtcore.h>

#include <cstdint>
#include <vector>

#include "illum/scene/camera.h"
#include "illum/scene/scene_data.h"
#include "illum/shading/terms.h"

namespace illum {

struct Hit {
    unsigned geomID = RTC_INVALID_GEOMETRY_ID;
    unsigned primID = 0;
    float t = 0.0f;
};

/// The shaded point of a hit: position, unit normal facing the ray, material.
struct HitSurface {
    SurfacePoint surface;
    int material = 0;
};

inline void setPacketRay(RTCRayHit16& packet, int lane, const Ray& ray) {
    packet.ray.org_x[lane] = static_cast<float>(ray.origin.x);
    packet.ray.org_y[lane] = static_cast<float>(ray.origin.y);
    packet.ray.org_z[lane] = static_cast<float>(ray.origin.z);
    packet.ray.dir_x[lane] = static_cast<float>(ray.direction.x);
    packet.ray.dir_y[lane] = static_cast<float>(ray.direction.y);
    packet.ray.dir_z[lane] = static_cast<float>(ray.direction.z);
    packet.ray.tnear[lane] = 0.0f;
    packet.ray.tfar[lane] = std::numeric_limits<float>::infinity();
    packet.ray.time[lane] = 0.0f;
    packet.ray.mask[lane] = 0xFFFFFFFFu;
    packet.ray.id[lane] = static_cast<unsigned>(lane);
    packet.ray.flags[lane] = 0;
    packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
    packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
}

/// Everything per frame that shading a hit needs, hoisted out of the pixel loop.
class ShadingContext {
  public:
    ShadingContext(const detail::SceneData& data, const Camera& camera);

    /// The colour of a ray that hits nothing: the background, or Idc under depth cueing.
    Rgb missColor() const { return miss_; }

    /// Position, normal (facing the ray) and material of `hit` along `ray`.
    HitSurface surfaceAt(const Ray& ray, const Hit& hit) const;

    /// The shading module's total for a primary-ray hit, shadows and depth cueing applied.
    /// `shadowRays` counts the shadow rays traced.
    Rgb shadePrimary(const Ray& ray, const Hit& hit, std::uint64_t& shadowRays) const;

  private:
    const detail::SceneData& data_;
    Viewer viewer_;
    Vec3 eye_;
    Vec3 forward_;
    Rgb miss_;
    double offset_;  ///< ray offset off surfaces, scaled to the scene
};

}  // namespace illum
