#include "illum/scene/camera.h"

#include <cmath>

#include "illum/shading/lanes.h"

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
      invHeight_(1.0 / height) {}

Ray Camera::ray(double px, double py) const {
    Ray r;
    rawRay(px, py, r.origin, r.direction);
    r.direction = glm::normalize(r.direction);
    return r;
}

void Camera::rawRays4(const float px[4], double py, float originX[4], float originY[4],
                      float originZ[4], float directionX[4], float directionY[4],
                      float directionZ[4]) const {
    // Float lanes: Embree traces in float anyway; hits are redone in double by rawRay().
    const auto sy = static_cast<float>((1.0 - 2.0 * py * invHeight_) * halfHeight_);
    Float4 sx;
    for (int i = 0; i < 4; ++i) sx[i] = px[i];
    sx = (sx * static_cast<float>(2.0 * invWidth_) - 1.0f) * static_cast<float>(halfWidth_);
    const Vec3 base = orthographic_ ? eye_ + static_cast<double>(sy) * up_
                                    : forward_ + static_cast<double>(sy) * up_;
    const Float4 bx = Float4{} + static_cast<float>(base.x);
    const Float4 by = Float4{} + static_cast<float>(base.y);
    const Float4 bz = Float4{} + static_cast<float>(base.z);
    const Float4 x = bx + sx * static_cast<float>(right_.x);
    const Float4 y = by + sx * static_cast<float>(right_.y);
    const Float4 z = bz + sx * static_cast<float>(right_.z);
    const Vec3& fixed = orthographic_ ? forward_ : eye_;
    for (int i = 0; i < 4; ++i) {
        if (orthographic_) {
            originX[i] = x[i];
            originY[i] = y[i];
            originZ[i] = z[i];
            directionX[i] = static_cast<float>(fixed.x);
            directionY[i] = static_cast<float>(fixed.y);
            directionZ[i] = static_cast<float>(fixed.z);
        } else {
            originX[i] = static_cast<float>(fixed.x);
            originY[i] = static_cast<float>(fixed.y);
            originZ[i] = static_cast<float>(fixed.z);
            directionX[i] = x[i];
            directionY[i] = y[i];
            directionZ[i] = z[i];
        }
    }
}

}  // namespace illum
