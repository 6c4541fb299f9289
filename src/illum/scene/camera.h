// SPDX-License-Identifier: Apache-2.0
#pragma once

// The pinhole (perspective) and orthographic cameras of docs/model.md §9.

#include <utility>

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

    /// rawRays4 for a packet of four rows at once: row r at py[r], across at px[i], into lane
    /// 4r + i of each 16-float output, computed kLaneCount<Real> lanes at a time (Float4,
    /// Float8 or Float16) with the same float operations, so the same floats as rawRays4.
    template <typename Real>
    void rawRays16(const float px[4], const double py[4], float* originX, float* originY,
                   float* originZ, float* directionX, float* directionY, float* directionZ) const {
        constexpr int kW = kLaneCount<Real>;
        const V3<float>& base = orthographic_ ? eyeF_ : forwardF_;
        const V3<float>& fixed = orthographic_ ? forwardF_ : eyeF_;
        float rowX[4], rowY[4], rowZ[4];
        for (int row = 0; row < 4; ++row) {
            const auto sy = static_cast<float>((1.0 - 2.0 * py[row] * invHeight_) * halfHeight_);
            rowX[row] = base.x + sy * upF_.x;
            rowY[row] = base.y + sy * upF_.y;
            rowZ[row] = base.z + sy * upF_.z;
        }
        float* varying[3] = {directionX, directionY, directionZ};
        float* constant[3] = {originX, originY, originZ};
        if (orthographic_) std::swap(varying, constant);
        for (int first = 0; first < 16; first += kW) {
            Real sx, x, y, z;
            for (int k = 0; k < kW; ++k) {
                sx[k] = px[(first + k) % 4];
                x[k] = rowX[(first + k) / 4];
                y[k] = rowY[(first + k) / 4];
                z[k] = rowZ[(first + k) / 4];
            }
            sx = (sx * static_cast<float>(2.0 * invWidth_) - 1.0f) * static_cast<float>(halfWidth_);
            storeLanes(varying[0] + first, x + sx * rightF_.x);
            storeLanes(varying[1] + first, y + sx * rightF_.y);
            storeLanes(varying[2] + first, z + sx * rightF_.z);
            storeLanes(constant[0] + first, splat<Real>(fixed.x));
            storeLanes(constant[1] + first, splat<Real>(fixed.y));
            storeLanes(constant[2] + first, splat<Real>(fixed.z));
        }
    }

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
