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

/// Where a ray o + t·dir hit, with the unit normal facing the ray: spheres give theirs by
/// (P − c)/r where `sphere` holds, other surfaces a fixed normal. Written once for the
/// renderer's four float lanes and for the double precision of `illum explain`.
template <typename Real>
struct HitGeometryT {
    V3<Real> position;
    V3<Real> normal;
    V3<Real> direction;  ///< the ray's direction, unit length
};

template <typename Real, typename Mask>
inline HitGeometryT<Real> hitGeometryT(const V3<Real>& o, const V3<Real>& dir, Real t, Mask sphere,
                                       const V3<Real>& center, Real invRadius,
                                       const V3<Real>& fixedNormal) {
    HitGeometryT<Real> h;
    h.position = o + t * dir;
    h.direction = dir / sqrtOf(dot(dir, dir));
    const V3<Real> n = select3(sphere, (h.position - center) * invRadius, fixedNormal);
    h.normal = select3(dot(n, h.direction) > broadcast<Real>(0.0), -n, n);  // two-sided
    return h;
}

/// Initialises the per-ray constants of a primary packet (time, mask, id, flags).
void initPacket(RTCRayHit16& packet);
/// Readies a packet whose origins and directions are set for tracing: tnear 0, tfar ∞, no hit.
void resetPacketHits(RTCRayHit16& packet);

/// What a hit lane needs before shading: its material, object, and either a sphere to take
/// the normal from or a fixed normal.
struct LaneGeometry {
    int material = 0;
    int object = 0;  ///< index into SceneDescription::objects
    bool sphere = false;
    float cx = 0, cy = 0, cz = 0, invRadius = 0;  // sphere
    float nx = 0, ny = 0, nz = 0;                 // plane or triangle
};

LaneGeometry geometryOf(const detail::SceneData& data, unsigned geomID, unsigned primID);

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

    /// V at a hit along unit direction `direction`: back to the eye (local viewer), or against
    /// the view direction (infinite viewer, orthographic camera).
    template <typename Real>
    V3<Real> toViewer(const V3<Real>& direction) const {
        return infiniteViewer_ ? broadcast3<Real>(-forward_) : -direction;
    }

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
