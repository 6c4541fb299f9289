#include "illum/scene/camera.h"

#include <cmath>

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
    const double sy = (1.0 - 2.0 * py * invHeight_) * halfHeight_;
    for (int i = 0; i < 4; ++i) {
        const double sx = (2.0 * px[i] * invWidth_ - 1.0) * halfWidth_;
        Vec3 origin = eye_;
        Vec3 direction = forward_;
        if (orthographic_) {
            origin += sx * right_ + sy * up_;
        } else {
            direction += sx * right_ + sy * up_;
        }
        originX[i] = static_cast<float>(origin.x);
        originY[i] = static_cast<float>(origin.y);
        originZ[i] = static_cast<float>(origin.z);
        directionX[i] = static_cast<float>(direction.x);
        directionY[i] = static_cast<float>(direction.y);
        directionZ[i] = static_cast<float>(direction.z);
    }
}

}  // namespace illum
