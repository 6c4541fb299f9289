#pragma once

// Shading the hits of a traced packet of primary rays through the shading module, four hits
// of one material at a time. Internal to render.

#include <embree3/rtcore.h>

#include <cstdint>

#include "illum/scene/camera.h"
#include "illum/scene/scene_data.h"
#include "illum/shading/lanes.h"
#include "illum/shading/terms.h"

namespace illum {

/// A packet's colours, one float triple per lane, as planes.
struct PacketColors {
    float r[16];
    float g[16];
    float b[16];
};

/// Everything per frame that shading a hit needs, hoisted out of the pixel loop.
class ShadingContext {
  public:
    ShadingContext(const detail::SceneData& data, const Camera& camera);

    /// The colour of a ray that hits nothing: the background, or Idc under depth cueing.
    Rgb missColor() const { return miss_; }

    /// Light `light`'s visibility from `position` on a surface with unit normal `normal`
    /// (facing the viewer): 1, or 0 behind an occluder. Counts traced rays in `shadowRays`.
    float lightVisibility(const Vec3& position, const Vec3& normal, const Light& light,
                          std::uint64_t& shadowRays) const;

    /// Writes into `colors` the shaded colour (shadows and depth cueing applied) of every
    /// lane of `packet` that is valid and hit something; leaves other lanes alone.
    void shadePacket(const RTCRayHit16& packet, const int* valid, PacketColors& colors,
                     std::uint64_t& shadowRays) const;

    /// Where four hits take their normals from: a sphere (centre, 1/radius) per lane where
    /// `sphere` holds, else a fixed normal.
    struct FourGeometry {
        Mask4 sphere;
        V3<Float4> center;
        Float4 invRadius;
        V3<Float4> normal;
    };

  private:
    /// Colours of four hits of one material at distances `t` along rays o + t·dir; lanes from
    /// `active` on are padding (no shadow rays).
    V3<Float4> shadeFour(const V3<Float4>& o, const V3<Float4>& dir, Float4 t,
                         const FourGeometry& g, int material, int active,
                         std::uint64_t& shadowRays) const;

    const detail::SceneData& data_;
    bool infiniteViewer_;
    Vec3 eye_;
    Vec3 forward_;
    Rgb miss_;
    double offset_;  ///< ray offset off surfaces, scaled to the scene
};

}  // namespace illum
