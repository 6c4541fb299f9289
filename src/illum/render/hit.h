#pragma once

// Turning Embree hits into shaded colours through the shading module. Internal to render.

#include <embree3/rtcore.h>

#include <cstdint>
#include <limits>
#include <span>

#include "illum/scene/camera.h"
#include "illum/scene/scene_data.h"
#include "illum/shading/terms.h"

namespace illum {

struct Hit {
    unsigned geomID = RTC_INVALID_GEOMETRY_ID;
    unsigned primID = 0;
    double t = 0.0;  ///< distance along the unit ray direction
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
    /// The most hits shadeBatch takes at once (one packet).
    static constexpr int kMaxBatch = 16;

    ShadingContext(const detail::SceneData& data, const Camera& camera);

    /// The colour of a ray that hits nothing: the background, or Idc under depth cueing.
    Rgb missColor() const { return miss_; }

    /// Position, normal (facing the ray) and material of `hit` along `ray`.
    HitSurface surfaceAt(const Ray& ray, const Hit& hit) const;

    /// V at a hit of a primary ray: back along the ray to the eye (local viewer), or against
    /// the view direction (infinite viewer, orthographic camera).
    Vec3 toViewer(const Ray& ray) const { return viewer_.infinite ? -forward_ : -ray.direction; }

    /// Light `light`'s visibility from `surface` (1, or 0 behind an occluder); counts the
    /// shadow rays it traces in `shadowRays`.
    double lightVisibility(const SurfacePoint& surface, const Light& light,
                           std::uint64_t& shadowRays) const;

    /// The shading module's totals for up to kMaxBatch primary-ray hits, shadows and depth
    /// cueing applied, four hits of one material at a time.
    void shadeBatch(std::span<const Ray> rays, std::span<const Hit> hits, std::span<Rgb> colors,
                    std::uint64_t& shadowRays) const;

    /// Applies depth cueing (if on) to the colour of a hit at `position`.
    Rgb depthCued(const Rgb& color, const Vec3& position) const;

  private:
    const detail::SceneData& data_;
    Viewer viewer_;
    Vec3 eye_;
    Vec3 forward_;
    Rgb miss_;
    double offset_;  ///< ray offset off surfaces, scaled to the scene
};

}  // namespace illum
