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
    const double sx = (2.0 * px * invWidth_ - 1.0) * halfWidth_;
    const double sy = (1.0 - 2.0 * py * invHeight_) * halfHeight_;
    if (orthographic_) return {eye_ + sx * right_ + sy * up_, forward_};
    return {eye_, glm::normalize(forward_ + sx * right_ + sy * up_)};
}

}  // namespace illum
