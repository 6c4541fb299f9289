// SPDX-License-Identifier: Apache-2.0
#pragma once

// The integrator's context: everything per frame that shading a hit needs, hoisted out of the
// pixel loop, and the pieces of shading, each in its own file:
//   geometry.cpp    the hit's geometry from Embree's ids (geometry.h)
//   integrator.cpp  this context, the maps, the local terms in double
//   shadows.cpp     shadow rays: light visibility through glass and dissolve, their origins
//   gouraud.cpp     the per-frame vertex terms of Gouraud meshes (gouraud.h)
//   shade_lanes.h   hits of one material at once in float lanes (the renderer's path), and
//                   packets of 16 primary rays grouped into lanes; compiled for 4, 8 and 16
//                   lanes in shade_lanes_{sse,avx2,avx512}.cpp
//   whitted.cpp     mirror and glass rays, traced in double to model.max_depth
//   packet.cpp      packets of 16 primary rays: set-up, and the lane width's shading called
// Internal to render.

#include <embree3/rtcore.h>

#include <cstdint>
#include <memory>
#include <span>

#include "illum/math/isa.h"
#include "illum/math/lanes.h"
#include "illum/render/geometry.h"
#include "illum/render/gouraud.h"
#include "illum/render/packet.h"
#include "illum/scene/camera.h"
#include "illum/scene/scene_data.h"
#include "illum/shading/optics.h"
#include "illum/shading/terms.h"

namespace illum {

template <typename Real>
struct SumsT;  // shading/terms_core.h

/// What a material's maps make of the terms at a hit: factors on ka·Od, kd·Od and ks·Os
/// (1 without maps) and the opacity d (the material's, times map_d).
struct SurfaceFactors {
    Rgb ambient{1.0};
    Rgb diffuse{1.0};
    Rgb specular{1.0};
    Rgb emission{1.0};
    double opacity = 1.0;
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

    /// What `g`'s material maps give at the hit (all 1 without maps).
    SurfaceFactors factorsAt(const LaneGeometry& g) const;

    /// The local terms at `hit` seen along V = `toViewer`, in double: the model through the
    /// shading module (per-light terms into `perLight` where given), or the Gouraud
    /// interpolation of the vertex colours; maps applied.
    Breakdown localTerms(const SurfaceHit& hit, const Vec3& toViewer,
                         std::span<const Rgb> visibility, std::span<LightTerms> perLight) const;

    /// Writes into `out` the shaded colour (shadows and depth cueing applied), and the AOV
    /// channels if asked, of every lane of `packet` that is valid and hit something; leaves
    /// other lanes alone.
    void shadePacket(const RTCRayHit16& packet, const int* valid, PacketOutput& out,
                     std::uint64_t& shadowRays) const;

    /// V at a point `p` seen by the camera: towards the eye (local viewer), or against the view
    /// direction (infinite viewer, orthographic camera).
    Vec3 viewerDirectionFrom(const Vec3& p) const {
        return infiniteViewer_ ? -forward_ : safeNormalize(eye_ - p);
    }

    /// V at a hit along unit direction `direction`: back to the eye (local viewer), or against
    /// the view direction (infinite viewer, orthographic camera).
    template <typename Real>
    V3<Real> toViewer(const V3<Real>& direction) const {
        return infiniteViewer_ ? broadcast3<Real>(-forward_) : -direction;
    }

    /// Where kLaneCount<Real> hits take their normals from: a sphere (centre, radius) per lane
    /// where `sphere` holds, else a fixed normal; `lanes` has the rest (flat, Gouraud, maps).
    template <typename Real>
    struct LanesGeometry {
        MaskOf<Real> sphere;
        V3<Real> center;
        Real radius;
        V3<Real> normal;
        V3<Real> geometric;
        const LaneGeometry* lanes[kLaneCount<Real>] = {};
        bool flat = false;      ///< some lane is flat-shaded
        bool gouraud = false;   ///< every lane is Gouraud-shaded
        bool textured = false;  ///< some lane has maps
    };

    /// What shadeLanes computes for kLaneCount<Real> hits.
    template <typename Real>
    struct LanesResult {
        V3<Real> color, ambient, diffuse, specular, normal, reflected, transmitted;
        Real depth, s0, nDotL;
    };

    /// The instruction set (so the lane width) this context shades with: activeIsa() when it
    /// was made.
    Isa isa() const { return isa_; }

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
    /// shadePacket in kLaneCount<Real> lanes (shade_lanes.h; instantiated for Float4, Float8
    /// and Float16 in the files built for their instruction sets).
    template <typename Real>
    void shadePacketLanes(const RTCRayHit16& packet, const int* valid, PacketOutput& out,
                          std::uint64_t& shadowRays) const;

    /// shadePacketLanes where every lane that hit, hit one smooth (Phong) mesh of one material
    /// with neither vertex colours nor maps, the hit lanes' first being of instance `inst0`,
    /// geometry `geom0`: shades them and says true, or says false and writes nothing.
    template <typename Real>
    bool shadeSmoothMeshPacket(const RTCRayHit16& packet, const int* valid, PacketOutput& out,
                               std::uint64_t& shadowRays, unsigned inst0, unsigned geom0) const;
    /// shadePacketLanes where every lane that hit, hit one primitive (inst0, geom0, prim0).
    template <typename Real>
    void shadeUniformPacket(const RTCRayHit16& packet, const int* valid, PacketOutput& out,
                            std::uint64_t& shadowRays, unsigned inst0, unsigned geom0,
                            unsigned prim0) const;
    /// shadePacketLanes in general: the hits grouped by material and shading.
    template <typename Real>
    void shadeGroupedPacket(const RTCRayHit16& packet, const int* valid, PacketOutput& out,
                            std::uint64_t& shadowRays) const;

    /// The channels of kLaneCount<Real> hits of one material at distances `t` along rays
    /// o + t·dir; lanes from `active` on are padding (no shadow rays).
    template <typename Real>
    LanesResult<Real> shadeLanes(const V3<Real>& o, const V3<Real>& dir, Real t,
                                 const LanesGeometry<Real>& g, int material, int active, bool aovs,
                                 std::uint64_t& shadowRays) const;

    /// shadeLanes' local terms by the model: shadows, then shadeT (shade_lanes.h).
    template <typename Real>
    SumsT<Real> directSums(const V3<Real>& p, const V3<Real>& n, const V3<Real>& v,
                           const Material& m, const LanesGeometry<Real>& g, int active, Real& nDotL,
                           std::uint64_t& shadowRays) const;

    /// Room for `count` visibilities, the calling thread's own (grows, never shrinks).
    static Rgb* visibilityBuffer(std::size_t count);

    const detail::SceneData& data_;
    bool infiniteViewer_;
    Vec3 eye_;
    Vec3 forward_;
    Rgb miss_;
    double offset_;                                ///< ray offset off surfaces, scaled to the scene
    std::unique_ptr<const GouraudCache> gouraud_;  ///< built once per frame, after the rest
    Isa isa_;
};

// The lane widths of shadePacket, each compiled in its own file for its
// instruction set.
extern template void ShadingContext::shadePacketLanes<Float4>(const RTCRayHit16&, const int*,
                                                              PacketOutput&, std::uint64_t&) const;
extern template void ShadingContext::shadePacketLanes<Float8>(const RTCRayHit16&, const int*,
                                                              PacketOutput&, std::uint64_t&) const;
extern template void ShadingContext::shadePacketLanes<Float16>(const RTCRayHit16&, const int*,
                                                               PacketOutput&, std::uint64_t&) const;

}  // namespace illum
