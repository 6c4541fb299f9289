// SPDX-License-Identifier: Apache-2.0
#pragma once

// Spheres and infinite planes as Embree user geometry: their bounds and exact ray
// intersections (four lanes at a time where the packet allows), so that a sphere is a sphere
// and not a tessellation. Internal to scene, and to the renderer's primary rays of a small
// scene of spheres (render/coverage.h), which call the spheres' callback themselves.

#include <embree3/rtcore.h>

#include "illum/scene/scene_data.h"

namespace illum::detail {

/// A user geometry of `spheres` (which must outlive it), not yet committed or attached.
RTCGeometry newSphereGeometry(RTCDevice device, SphereSet& spheres);
/// The spheres' intersect callback newSphereGeometry installs: in the lanes of the instruction
/// set math/isa.h chose (its geometryUserPtr is the SphereSet).
RTCIntersectFunctionN sphereIntersectFunction();
/// A user geometry of `planes` (which must outlive it), not yet committed or attached.
RTCGeometry newPlaneGeometry(RTCDevice device, PlaneSet& planes);

}  // namespace illum::detail
