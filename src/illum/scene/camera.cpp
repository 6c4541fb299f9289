// SPDX-License-Identifier: Apache-2.0
#include "illum/scene/camera.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <utility>

#include "illum/math/lanes.h"

namespace illum {

Camera::Camera(const CameraDescription& d, int width, int height)
    : orthographic_(d.orthographic),
      eye_(d.eye),
      forward_(glm::normalize(d.lookAt - d.eye)),
      right_(glm::normalize(glm::cross(forward_, d.up))),
      up_(glm::cross(right_, forward_)),
      halfHeight_(d.orthographic ? d.height / 2.0 : std::tan(d.fovY * M_PI / 360.0)),
      halfWidth_(halfHeight_ * width / height),
      invWidth_(1.0 / width),
      invHeight_(1.0 / height) {
    const auto f = [](const Vec3& v) {
        return V3<float>{static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
    };
    forwardF_ = f(forward_);
    rightF_ = f(right_);
    upF_ = f(up_);
    eyeF_ = f(eye_);
}

Ray Camera::ray(double px, double py) const {
    Ray r;
    rawRay(px, py, r.origin, r.direction);
    r.direction = glm::normalize(r.direction);
    return r;
}

void Camera::rawRays4(const float px[4], double py, float originX[4], float originY[4],
                      float originZ[4], float directionX[4], float directionY[4],
                      float directionZ[4]) const {
    // Float lanes: Embree traces in float anyway.
    const auto sy = static_cast<float>((1.0 - 2.0 * py * invHeight_) * halfHeight_);
    Float4 sx;
    std::memcpy(&sx, px, sizeof sx);
    sx = (sx * static_cast<float>(2.0 * invWidth_) - 1.0f) * static_cast<float>(halfWidth_);
    const V3<float>& base = orthographic_ ? eyeF_ : forwardF_;
    const Float4 x = (base.x + sy * upF_.x) + sx * rightF_.x;
    const Float4 y = (base.y + sy * upF_.y) + sx * rightF_.y;
    const Float4 z = (base.z + sy * upF_.z) + sx * rightF_.z;
    const V3<float>& fixed = orthographic_ ? forwardF_ : eyeF_;
    float* varying[3] = {directionX, directionY, directionZ};
    float* constant[3] = {originX, originY, originZ};
    if (orthographic_) std::swap(varying, constant);
    std::memcpy(varying[0], &x, sizeof x);
    std::memcpy(varying[1], &y, sizeof y);
    std::memcpy(varying[2], &z, sizeof z);
    for (int i = 0; i < 4; ++i) {
        constant[0][i] = fixed.x;
        constant[1][i] = fixed.y;
        constant[2][i] = fixed.z;
    }
}

void Camera::rawRays16(const Float4& px, const double py[4], float originX[16], float originY[16],
                       float originZ[16], float directionX[16], float directionY[16],
                       float directionZ[16]) const {
    // rawRays4's operations, sx·r shared by the rows: each lane is rounded as there.
    const Float4 sx =
        (px * static_cast<float>(2.0 * invWidth_) - 1.0f) * static_cast<float>(halfWidth_);
    const Float4 acrossX = sx * rightF_.x;
    const Float4 acrossY = sx * rightF_.y;
    const Float4 acrossZ = sx * rightF_.z;
    const V3<float>& base = orthographic_ ? eyeF_ : forwardF_;
    const V3<float>& fixed = orthographic_ ? forwardF_ : eyeF_;
    float* varying[3] = {directionX, directionY, directionZ};
    float* constant[3] = {originX, originY, originZ};
    if (orthographic_) std::swap(varying, constant);
    Float4 fixedX, fixedY, fixedZ;
    for (int i = 0; i < 4; ++i) {
        fixedX[i] = fixed.x;
        fixedY[i] = fixed.y;
        fixedZ[i] = fixed.z;
    }
    for (std::ptrdiff_t row = 0; row < 4; ++row) {
        const auto sy = static_cast<float>((1.0 - 2.0 * py[row] * invHeight_) * halfHeight_);
        const Float4 x = (base.x + sy * upF_.x) + acrossX;
        const Float4 y = (base.y + sy * upF_.y) + acrossY;
        const Float4 z = (base.z + sy * upF_.z) + acrossZ;
        std::memcpy(varying[0] + 4 * row, &x, sizeof x);
        std::memcpy(varying[1] + 4 * row, &y, sizeof y);
        std::memcpy(varying[2] + 4 * row, &z, sizeof z);
        std::memcpy(constant[0] + 4 * row, &fixedX, sizeof fixedX);
        std::memcpy(constant[1] + 4 * row, &fixedY, sizeof fixedY);
        std::memcpy(constant[2] + 4 * row, &fixedZ, sizeof fixedZ);
    }
}

void Camera::rawRaysAt(int count, const float* px, const double* py, float* originX, float* originY,
                       float* originZ, float* directionX, float* directionY,
                       float* directionZ) const {
    // rawRays4's operations lane by lane (float operations round alike in a lane or alone).
    const auto scale = static_cast<float>(2.0 * invWidth_);
    const auto half = static_cast<float>(halfWidth_);
    const V3<float>& base = orthographic_ ? eyeF_ : forwardF_;
    const V3<float>& fixed = orthographic_ ? forwardF_ : eyeF_;
    float* varying[3] = {directionX, directionY, directionZ};
    float* constant[3] = {originX, originY, originZ};
    if (orthographic_) std::swap(varying, constant);
    // Sixteen at a time into local arrays, which the compiler vectorises (the outputs may alias).
    for (int at = 0; at < count; at += 16) {
        const int n = std::min(count - at, 16);
        float x[16], y[16], z[16];
        const float* const pxs = px + at;
        const double* const pys = py + at;
        for (int i = 0; i < n; ++i) {
            const auto sy = static_cast<float>((1.0 - 2.0 * pys[i] * invHeight_) * halfHeight_);
            const float sx = (pxs[i] * scale - 1.0f) * half;
            x[i] = (base.x + sy * upF_.x) + sx * rightF_.x;
            y[i] = (base.y + sy * upF_.y) + sx * rightF_.y;
            z[i] = (base.z + sy * upF_.z) + sx * rightF_.z;
        }
        const auto bytes = sizeof(float) * static_cast<std::size_t>(n);
        std::memcpy(varying[0] + at, x, bytes);
        std::memcpy(varying[1] + at, y, bytes);
        std::memcpy(varying[2] + at, z, bytes);
        for (int i = at; i < at + n; ++i) {
            constant[0][i] = fixed.x;
            constant[1][i] = fixed.y;
            constant[2][i] = fixed.z;
        }
    }
}

}  // namespace illum
