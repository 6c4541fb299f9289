// SPDX-License-Identifier: Apache-2.0
// shadePacket in 16 float lanes (Float16), compiled with -mavx512f -mavx512dq
// -mavx512bw -mavx512vl (sources.cmake) and called only where the CPU has them (math/isa.h).
#include "illum/render/shade_lanes.h"

namespace illum {

template void ShadingContext::shadePacketLanes<Float16>(const RTCRayHit16&, const int*,
                                                        PacketOutput&, std::uint64_t&) const;

}  // namespace illum
