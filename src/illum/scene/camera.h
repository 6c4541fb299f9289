// SPDX-License-Identifier: Apache-2.0
#pragma once

// The pinhole (perspective) and orthographic cameras of docs/model.md §9.

#include "illum/math/lanes.h"
#include "illum/math/vec.h"
#include "illum/scene/scene_description.h"

namespace illum {

struct Ray {
    Vec3 origin{0.0};
    Vec3 direction{0.0, 0.0, -1.0};  ///< unit length
};

/// A camera for one image size. Pixel (x, y) counts x from the left and y from the top;
/// (x + 0.5, y + 0.5) is the centre of pixel (x, y).
class Camera {
  public:
    Camera(const CameraDescription& description, int width, int height);

    /// The ray through the image position (px, py), in pixels from the top-left corner:
    /// direction normalize(f + (2px/W − 1)·w·r + (1 − 2py/H)·h·u) for a perspective camera.
    Ray ray(double px, double py) const;

    /// ray()'s origin and its direction before normalisation, f + sx·r + sy·u (orthographic:
    /// f, with the origin moved by sx·r + sy·u), for loops that normalise only what they need.
    void rawRay(double px, double py, Vec3& origin, Vec3& direction) const {
        const double sx = (2.0 * px * invWidth_ - 1.0) * halfWidth_;
        const double sy = (1.0 - 2.0 * py * invHeight_) * halfHeight_;
        if (orthographic_) {
            origin = eye_ + sx * right_ + sy * up_;
            direction = forward_;
        } else {
            origin = eye_;
            direction = forward_ + sx * right_ + sy * up_;
        }
    }

    /// rawRay() for a row of four image positions (px[i], py) at once, in float, as Embree
    /// packets take them: directions (and, orthographic, origins) into the output arrays.
    void rawRays4(const float px[4], double py, float originX[4], float originY[4],
                  float originZ[4], float directionX[4], float directionY[4],
                  float directionZ[4]) const;

    /// rawRays4 for the four rows of a 4×4 packet at once: row r at py[r], across at px[i],
    /// into lane 4r + i of each 16-float output (the same floats as rawRays4 row by row).
    /// `px` comes as one vector: from an array of four floats, each stored alone just before,
    /// the 16-byte load waited for the stores (no store forwarding from narrower stores), 60 %
    /// of this function's samples in S2's render profile.
    void rawRays16(const Float4& px, const double py[4], float originX[16], float originY[16],
                   float originZ[16], float directionX[16], float directionY[16],
                   float directionZ[16]) const;

    /// rawRays16 for the block of image positions (x + i + ox, y + r + oy), i and r in 0–3
    /// (the px and py the renderer gives rawRays16, the same floats out), in lanes of `Real`:
    /// Float8 (two rows a vector) or Float16 (all four), each output stored a vector at a time,
    /// so that the 32- or 64-byte loads of the intersection and shading that follow take them
    /// from one store each (no forwarding from narrower stores). Defined in
    /// scene/camera_lanes.h, for the files built for those instruction sets only.
    template <typename Real>
    void rawRaysBlockLanes(int x, int y, double ox, double oy, float originX[16], float originY[16],
                           float originZ[16], float directionX[16], float directionY[16],
                           float directionZ[16]) const;

    /// rawRays4 for `count` image positions each of its own, (px[i], py[i]) into lane i (the
    /// same floats as rawRays4 computes for that position): the rays of scattered samples.
    void rawRaysAt(int count, const float* px, const double* py, float* originX, float* originY,
                   float* originZ, float* directionX, float* directionY, float* directionZ) const;
    /// rawRaysAt for `count` ≤ 16 positions in the 16 lanes of `Real` (Float16), computed
    /// together and stored under a mask (lanes from `count` on left as they were), the same
    /// floats. Defined in scene/camera_lanes.h, for the files built for AVX-512 only.
    template <typename Real>
    void rawRaysAtLanes(int count, const float* px, const double* py, float originX[16],
                        float originY[16], float originZ[16], float directionX[16],
                        float directionY[16], float directionZ[16]) const;

    const Vec3& eye() const { return eye_; }
    const Vec3& right() const { return right_; }
    const Vec3& up() const { return up_; }
    double halfWidth() const { return halfWidth_; }
    double halfHeight() const { return halfHeight_; }
    const Vec3& forward() const { return forward_; }
    bool orthographic() const { return orthographic_; }

  private:
    bool orthographic_;
    Vec3 eye_;
    Vec3 forward_;       ///< f
    Vec3 right_;         ///< r = normalize(f × up)
    Vec3 up_;            ///< u = r × f
    double halfHeight_;  ///< h: tan(fov_y/2), or height/2 when orthographic
    double halfWidth_;   ///< w = h·W/H
    double invWidth_;
    double invHeight_;
    // Float copies for rawRays4.
    V3<float> forwardF_, rightF_, upF_, eyeF_;
};

}  // namespace illum
