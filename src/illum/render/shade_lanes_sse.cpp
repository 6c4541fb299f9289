// SPDX-License-Identifier: Apache-2.0
// shadePacket in 4 float lanes (Float4): the x86-64 baseline, SSE2, no flags of its
// own.
#include "illum/render/shade_lanes.h"

namespace illum {

template void ShadingContext::shadePacketLanes<Float4>(const RTCRayHit16&, const int*,
                                                       PacketOutput&, std::uint64_t&) const;

}  // namespace illum
