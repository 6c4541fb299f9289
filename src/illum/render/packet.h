// SPDX-License-Identifier: Apache-2.0
#pragma once

// Primary rays in Embree's packets of 16: their set-up, and the planes of values that shading
// a packet writes per lane. Internal to render.

#include <embree3/rtcore.h>

#include "illum/math/isa.h"
#include "illum/math/vec.h"
#include "illum/scene/camera.h"

namespace illum {

/// Initialises the per-ray constants of a primary packet (time, mask, id, flags).
void initPacket(RTCRayHit16& packet);
/// Readies a packet whose origins and directions are set for tracing: tnear 0, tfar ∞, no hit.
void resetPacketHits(RTCRayHit16& packet);

/// Sets `packet`'s 16 rays through the image positions (x + i + ox, y + r + oy) of a 4×4
/// block, lane 4r + i, ready for tracing: Camera::rawRays4 row by row, the same floats (px[i]
/// the float of x + i + ox, py[r] = y + r + oy), in the lanes of `isa` (the shading's,
/// ShadingContext::isa), whose loads then take whole stores.
void primaryRays(const Camera& camera, Isa isa, int x, int y, double ox, double oy,
                 RTCRayHit16& packet);
/// primaryRays in 8 and 16 lanes (render/rays_avx2.cpp, render/rays_avx512.cpp): call them only
/// where the CPU has those instruction sets.
void primaryRaysAvx2(const Camera& camera, int x, int y, double ox, double oy, RTCRayHit16& packet);
void primaryRaysAvx512(const Camera& camera, int x, int y, double ox, double oy,
                       RTCRayHit16& packet);
/// Sets lanes 0 to count − 1 (count ≤ 16) of `packet`'s rays through the image positions
/// (px[i], py[i]), Camera::rawRaysAt's floats, in 16 lanes at once where `isa` is AVX-512
/// (raysAtAvx512, render/rays_avx512.cpp); the other lanes and the hits are left alone.
void raysAt(const Camera& camera, Isa isa, int count, const float* px, const double* py,
            RTCRayHit16& packet);
void raysAtAvx512(const Camera& camera, int count, const float* px, const double* py,
                  RTCRayHit16& packet);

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

}  // namespace illum
