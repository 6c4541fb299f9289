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

/// Where a ray o + t·dir hit, with the unit normal facing the ray: a sphere (where `sphere`
/// holds) gives hers as normalize(P − c), and P is moved back onto it (Embree's float t puts
/// P off the surface by about 1e-6 of the ray's length, enough to bend a highlight of n = 200
/// visibly); other surfaces carry a fixed normal. Written once for the renderer's four float
/// lanes and for the double precision of `illum explain`.
template <typename Real>
struct HitGeometryT {
    V3<Real> position;
    V3<Real> normal;
    V3<Real> direction;  ///< the ray's direction, unit length
};

template <typename Real, typename Mask>
inline HitGeometryT<Real> hitGeometryT(const V3<Real>& o, const V3<Real>& dir, Real t, Mask sphere,
                                       const V3<Real>& center, Real radius,
                                       const V3<Real>& fixedNormal) {
    HitGeometryT<Real> h;
    const V3<Real> p = o + t * dir;
    h.direction = dir / sqrtOf(dot(dir, dir));
    const V3<Real> fromCenter = p - center;
    const Real length = sqrtOf(dot(fromCenter, fromCenter));
    const V3<Real> radial = fromCenter / select(sphere, length, broadcast<Real>(1.0));
    h.position = select3(sphere, center + radius * radial, p);
    const V3<Real> n = select3(sphere, radial, fixedNormal);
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
    float cx = 0, cy = 0, cz = 0, radius = 0;  // sphere
    float nx = 0, ny = 0, nz = 0;              // plane or triangle
};

LaneGeometry geometryOf(const detail::SceneData& data, unsigned geomID, unsigned primID);

/// The outward normal at `position` on the surface `g` describes (for refraction: which side is
/// inside).
inline Vec3 outwardNormal(const LaneGeometry& g, const Vec3& position) {
    return g.sphere ? glm::normalize(position - Vec3(g.cx, g.cy, g.cz)) : Vec3(g.nx, g.ny, g.nz);
}

/// What shading a packet produces, per lane, as planes: the colour and, when `aovs` is set,
/// the terms and quantities the per-term images show.
struct PacketOutput {
    enum Channel : int {
        kColor = 0,         ///< R, G, B: the final colour
        kAmbient = 3,       ///< R, G, B
        kDiffuse = 6,       ///< R, G, B, summed over the lights
        kSpecular = 9,      ///< R, G, B, summed over the lights
        kNormal = 12,       ///< x, y, z: N facing the viewer
        kDepth = 15,        ///< depth along the view axis (or radial under depth cueing)
        kS0 = 16,           ///< the depth-cue scale s0 (1 without depth cueing)
        kNDotL = 17,        ///< N·L of the first light, unclamped
        kReflected = 18,    ///< R, G, B: kr·I(reflected ray)
        kTransmitted = 21,  ///< R, G, B: kt·Tc·I(transmitted ray)
        kCount = 24
    };
    bool aovs = false;
    float value[kCount][16];

    /// Sets lane `lane` to a miss: the miss colour, and zero terms (s0 = 0 under depth cueing,
    /// as the miss colour is then Idc, else 1).
    void setMiss(int lane, const Rgb& miss, bool depthCue) {
        for (int c = 0; c < (aovs ? kCount : 3); ++c) value[c][lane] = 0.0f;
        value[kColor][lane] = static_cast<float>(miss.r);
        value[kColor + 1][lane] = static_cast<float>(miss.g);
        value[kColor + 2][lane] = static_cast<float>(miss.b);
        if (aovs) value[kS0][lane] = depthCue ? 0.0f : 1.0f;
    }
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

    /// Writes into `out` the shaded colour (shadows and depth cueing applied), and the AOV
    /// channels if asked, of every lane of `packet` that is valid and hit something; leaves
    /// other lanes alone.
    void shadePacket(const RTCRayHit16& packet, const int* valid, PacketOutput& out,
                     std::uint64_t& shadowRays) const;

    /// V at a hit along unit direction `direction`: back to the eye (local viewer), or against
    /// the view direction (infinite viewer, orthographic camera).
    template <typename Real>
    V3<Real> toViewer(const V3<Real>& direction) const {
        return infiniteViewer_ ? broadcast3<Real>(-forward_) : -direction;
    }

    /// Where four hits take their normals from: a sphere (centre, radius) per lane where
    /// `sphere` holds, else a fixed normal.
    struct FourGeometry {
        Mask4 sphere;
        V3<Float4> center;
        Float4 radius;
        V3<Float4> normal;
    };

    /// What shadeFour computes for four hits.
    struct FourResult {
        V3<Float4> color, ambient, diffuse, specular, normal, reflected, transmitted;
        Float4 depth, s0, nDotL;
    };

    /// The mirror and glass part of a hit: kr·I(reflected) and kt·Tc·I(transmitted), traced
    /// to model.max_depth (Whitted). On total internal reflection the transmitted weight goes
    /// to the reflected ray.
    struct SecondaryTerms {
        Rgb reflected{0.0};
        Rgb transmitted{0.0};
        Vec3 reflectedDirection{0.0};
        Vec3 transmittedDirection{0.0};
        double eta = 1.0;  ///< ηi/ηr used for the refracted ray
        bool entering = true;
        bool totalInternalReflection = false;
    };

    /// SecondaryTerms of a hit at `position` of a material with kr or kt, reached by a ray
    /// along unit `direction`; `outward` is the surface's outward normal. `depth` is the depth
    /// of the rays it traces (1 for a primary hit's).
    SecondaryTerms secondaryTerms(const Vec3& position, const Vec3& outward, const Vec3& direction,
                                  const Material& material, int depth, std::uint64_t& rays) const;

  private:
    /// The channels of four hits of one material at distances `t` along rays o + t·dir;
    /// lanes from `active` on are padding (no shadow rays).
    FourResult shadeFour(const V3<Float4>& o, const V3<Float4>& dir, Float4 t,
                         const FourGeometry& g, int material, int active, bool aovs,
                         std::uint64_t& shadowRays) const;

    /// The colour seen along a reflected or refracted ray at recursion `depth`.
    Rgb traceSecondary(const Vec3& origin, const Vec3& direction, int depth,
                       std::uint64_t& rays) const;

    const detail::SceneData& data_;
    bool infiniteViewer_;
    Vec3 eye_;
    Vec3 forward_;
    Rgb miss_;
    double offset_;  ///< ray offset off surfaces, scaled to the scene
};

}  // namespace illum
