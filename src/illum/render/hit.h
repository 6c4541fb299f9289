#pragma once

// Shading the hits of a traced packet of primary rays through the shading module, four hits
// of one material at a time. Internal to render.

#include <embree3/rtcore.h>

#include <cstdint>
#include <span>
#include <vector>

#include "illum/scene/camera.h"
#include "illum/scene/scene_data.h"
#include "illum/math/lanes.h"
#include "illum/shading/terms.h"

namespace illum {

/// Where a ray o + t·dir hit, with the unit normal facing the ray: a sphere (where `sphere`
/// holds) gives hers as normalize(P − c), and P is moved back onto it (Embree's float t puts
/// P off the surface by about 1e-6 of the ray's length, enough to bend a highlight of n = 200
/// visibly); other surfaces carry a fixed shading normal, turned to the ray's side by their
/// geometric normal (an interpolated mesh normal may lean past the silhouette). Written once
/// for the renderer's four float lanes and for the double precision of `illum explain`.
template <typename Real>
struct HitGeometryT {
    V3<Real> position;
    V3<Real> normal;
    V3<Real> direction;  ///< the ray's direction, unit length
};

template <typename Real, typename Mask>
inline HitGeometryT<Real> hitGeometryT(const V3<Real>& o, const V3<Real>& dir, Real t, Mask sphere,
                                       const V3<Real>& center, Real radius,
                                       const V3<Real>& fixedNormal,
                                       const V3<Real>& fixedGeometric) {
    HitGeometryT<Real> h;
    const V3<Real> p = o + t * dir;
    h.direction = dir / sqrtOf(dot(dir, dir));
    const V3<Real> fromCenter = p - center;
    const Real length = sqrtOf(dot(fromCenter, fromCenter));
    const V3<Real> radial = fromCenter / select(sphere, length, broadcast<Real>(1.0));
    h.position = select3(sphere, center + radius * radial, p);
    const V3<Real> n = select3(sphere, radial, fixedNormal);
    const V3<Real> ng = select3(sphere, radial, fixedGeometric);
    h.normal = select3(dot(ng, h.direction) > broadcast<Real>(0.0), -n, n);  // two-sided
    return h;
}

/// Initialises the per-ray constants of a primary packet (time, mask, id, flags).
void initPacket(RTCRayHit16& packet);
/// Readies a packet whose origins and directions are set for tracing: tnear 0, tfar ∞, no hit.
void resetPacketHits(RTCRayHit16& packet);

/// What a hit lane needs before shading: its material, object, and either a sphere to take
/// the normal from or a fixed normal; for meshes also the flat, Gouraud and texture data.
struct LaneGeometry {
    int material = 0;
    int object = 0;  ///< index into SceneDescription::objects
    bool sphere = false;
    float cx = 0, cy = 0, cz = 0, radius = 0;  // sphere
    float nx = 0, ny = 0, nz = 0;              ///< shading normal, outward (plane, box face, mesh)
    float gx = 0, gy = 0, gz = 0;  ///< geometric normal, outward: which side a ray is on
    bool flat = false;             ///< flat shading: shaded at the face centroid
    float px = 0, py = 0, pz = 0;  // the centroid
    int mesh = -1;                 ///< index into SceneData::meshes, or −1
    unsigned primitive = 0;
    float b1 = 0, b2 = 0;  ///< barycentrics of corners 1 and 2 (Embree's u, v)
    bool gouraud = false;  ///< colours interpolated from the vertices
    bool textured = false;
    float u = 0, v = 0;  ///< texture coordinates (textured meshes)
};

/// The hit of primitive `primID` of geometry `geomID` at barycentrics (u, v); `ng` is
/// Embree's geometric normal of the hit where the caller has it (saves reading the corners).
LaneGeometry geometryOf(const detail::SceneData& data, unsigned geomID, unsigned primID,
                        float u = 0.0f, float v = 0.0f, const float* ng = nullptr);

/// The outward geometric normal at `position` on the surface `g` describes (for refraction:
/// which side is inside).
inline Vec3 outwardNormal(const LaneGeometry& g, const Vec3& position) {
    return g.sphere ? glm::normalize(position - Vec3(g.cx, g.cy, g.cz)) : Vec3(g.gx, g.gy, g.gz);
}

/// The outward shading normal there (a mesh's interpolated normal).
inline Vec3 outwardShadingNormal(const LaneGeometry& g, const Vec3& position) {
    return g.sphere ? glm::normalize(position - Vec3(g.cx, g.cy, g.cz)) : Vec3(g.nx, g.ny, g.nz);
}

/// What a material's maps make of the terms at a hit: factors on ka·Od, kd·Od and ks·Os
/// (1 without maps) and the opacity d (the material's, times map_d).
struct SurfaceFactors {
    Rgb ambient{1.0};
    Rgb diffuse{1.0};
    Rgb specular{1.0};
    Rgb emission{1.0};
    double opacity = 1.0;
};

/// A hit in double precision (secondary rays and `illum explain`).
struct SurfaceHit {
    LaneGeometry geometry;
    Vec3 position{0.0};   ///< where it is shaded: the hit point, or the centroid (flat)
    Vec3 hitPoint{0.0};   ///< where the ray met the surface
    Vec3 normal{0.0};     ///< the shading normal, facing the ray's side
    Vec3 direction{0.0};  ///< the ray's unit direction (towards the centroid, flat)
};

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
    /// (facing the viewer): 1, 0 behind an opaque occluder, kt·Tc behind glass (and 1 − d
    /// behind a dissolved surface), multiplied along the way. Counts traced rays.
    Rgb lightVisibility(const Vec3& position, const Vec3& normal, const Light& light,
                        std::uint64_t& shadowRays) const;

    /// Where shadow rays leave a mesh point `p` on `g`: p moved onto the curved surface its
    /// vertex normals describe (Hanika, "Hacking the shadow terminator", 2021), so that a
    /// coarse mesh under Phong shading does not shadow itself in facets; p elsewhere, and on
    /// the back of a face (`facing`, the normal turned to the ray, against the outward one).
    Vec3 shadowOrigin(const LaneGeometry& g, const Vec3& p, const Vec3& facing) const;

    /// The hit of a ray o + t·dir (unit `dir`) on the surface `g`, in double.
    SurfaceHit surfaceHit(const Vec3& origin, const Vec3& direction, double t,
                          const LaneGeometry& g) const;

    /// What `g`'s material maps give at the hit (all 1 without maps).
    SurfaceFactors factorsAt(const LaneGeometry& g) const;

    /// The local terms at `hit` seen along V = `toViewer`, in double: the model through the
    /// shading module (per-light terms into `perLight` where given), or the Gouraud
    /// interpolation of the vertex colours; maps applied.
    Breakdown localTerms(const SurfaceHit& hit, const Vec3& toViewer,
                         std::span<const Rgb> visibility, std::span<LightTerms> perLight) const;

    /// The Gouraud vertex terms of mesh `mesh`'s vertex `vertex`, lit from the front (the side
    /// its normal points to) or the back: ambient, diffuse, specular, 3 floats each.
    const float* gouraudTerms(int mesh, std::uint32_t vertex, bool front) const;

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
    /// `sphere` holds, else a fixed normal; `lanes` has the rest (flat, Gouraud, maps).
    struct FourGeometry {
        Mask4 sphere;
        V3<Float4> center;
        Float4 radius;
        V3<Float4> normal;
        V3<Float4> geometric;
        const LaneGeometry* lanes[kLanes4] = {};
        bool flat = false;      ///< some lane is flat-shaded
        bool gouraud = false;   ///< every lane is Gouraud-shaded
        bool textured = false;  ///< some lane has maps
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
                                  const Material& material, int depth, std::uint64_t& rays,
                                  const Vec3& shadingOutward) const;

    /// The colour seen along a reflected, refracted or see-through ray at recursion `depth`.
    Rgb traceSecondary(const Vec3& origin, const Vec3& direction, int depth,
                       std::uint64_t& rays) const;

    /// The ray offset off surfaces, scaled to the scene.
    double offset() const { return offset_; }

  private:
    /// The channels of four hits of one material at distances `t` along rays o + t·dir;
    /// lanes from `active` on are padding (no shadow rays).
    FourResult shadeFour(const V3<Float4>& o, const V3<Float4>& dir, Float4 t,
                         const FourGeometry& g, int material, int active, bool aovs,
                         std::uint64_t& shadowRays) const;

    const detail::SceneData& data_;
    bool infiniteViewer_;
    Vec3 eye_;
    Vec3 forward_;
    Rgb miss_;
    double offset_;  ///< ray offset off surfaces, scaled to the scene
    /// Per mesh (empty unless Gouraud-shaded): 18 floats per vertex, the front and back
    /// ambient, diffuse and specular terms, computed once per frame.
    std::vector<std::vector<float>> gouraud_;
};

}  // namespace illum
