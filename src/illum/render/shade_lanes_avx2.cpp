// SPDX-License-Identifier: Apache-2.0
// shadePacket in 8 float lanes (Float8), compiled with -mavx2 -mfma (sources.cmake)
// and called only where the CPU has AVX2 and FMA (math/isa.h). FMA instructions are allowed, not
// used: -ffp-contract=off keeps every product and sum rounded as in the 4-lane code.
#include "illum/render/shade_lanes.h"

namespace illum {

template void ShadingContext::shadePacketLanes<Float8>(const RTCRayHit16&, const int*,
                                                       PacketOutput&, std::uint64_t&) const;

}  // namespace illum
