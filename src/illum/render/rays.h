// SPDX-License-Identifier: Apache-2.0
#pragma once

// Single rays for Embree (shadow, secondary and see-through rays). Internal to render.

#include <embree3/rtcore.h>

#include "illum/math/vec.h"

namespace illum {

// One ray from `origin` along `direction` to `tfar`, for rtcOccluded1 or rtcIntersect1.
inline void setRay(RTCRay& ray, const Vec3& origin, const Vec3& direction, float tfar) {
    ray.org_x = static_cast<float>(origin.x);
    ray.org_y = static_cast<float>(origin.y);
    ray.org_z = static_cast<float>(origin.z);
    ray.dir_x = static_cast<float>(direction.x);
    ray.dir_y = static_cast<float>(direction.y);
    ray.dir_z = static_cast<float>(direction.z);
    ray.tnear = 0.0f;
    ray.tfar = tfar;
    ray.time = 0.0f;
    ray.mask = 0xFFFFFFFFu;
    ray.id = 0;
    ray.flags = 0;
}

inline RTCRayHit rayHit(const Vec3& origin, const Vec3& direction, float tfar) {
    RTCRayHit rh;
    setRay(rh.ray, origin, direction, tfar);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return rh;
}

}  // namespace illum
