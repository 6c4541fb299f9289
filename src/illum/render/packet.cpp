// SPDX-License-Identifier: Apache-2.0
#include "illum/render/packet.h"

#include <limits>

#include "illum/render/integrator.h"

namespace illum {

namespace {

constexpr int kPacket = 16;

}  // namespace

void initPacket(RTCRayHit16& packet) {
    for (int lane = 0; lane < kPacket; ++lane) {
        packet.ray.time[lane] = 0.0f;
        packet.ray.mask[lane] = 0xFFFFFFFFu;
        packet.ray.id[lane] = static_cast<unsigned>(lane);
        packet.ray.flags[lane] = 0;
    }
}

void resetPacketHits(RTCRayHit16& packet) {
    for (int lane = 0; lane < kPacket; ++lane) {
        packet.ray.tnear[lane] = 0.0f;
        packet.ray.tfar[lane] = std::numeric_limits<float>::infinity();
        packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
    }
}

void ShadingContext::shadePacket(const RTCRayHit16& packet, const int* valid, PacketOutput& out,
                                 std::uint64_t& shadowRays) const {
    // The lane width of the instruction set chosen when this context was made (math/isa.h);
    // each is compiled in its own file, shade_lanes_*.cpp.
    switch (isa_) {
        case Isa::avx512:
            return shadePacketLanes<Float16>(packet, valid, out, shadowRays);
        case Isa::avx2:
            return shadePacketLanes<Float8>(packet, valid, out, shadowRays);
        case Isa::sse:
            break;
    }
    shadePacketLanes<Float4>(packet, valid, out, shadowRays);
}

void primaryRays(const Camera& camera, Isa isa, int x, int y, double ox, double oy,
                 RTCRayHit16& packet) {
    switch (isa) {
        case Isa::avx512:
            return primaryRaysAvx512(camera, x, y, ox, oy, packet);
        case Isa::avx2:
            return primaryRaysAvx2(camera, x, y, ox, oy, packet);
        case Isa::sse:
            break;
    }
    const Float4 px = {static_cast<float>(x + ox), static_cast<float>(x + 1 + ox),
                       static_cast<float>(x + 2 + ox), static_cast<float>(x + 3 + ox)};
    const double py[4] = {y + oy, y + 1 + oy, y + 2 + oy, y + 3 + oy};
    camera.rawRays16(px, py, packet.ray.org_x, packet.ray.org_y, packet.ray.org_z, packet.ray.dir_x,
                     packet.ray.dir_y, packet.ray.dir_z);
    resetPacketHits(packet);
}

void raysAt(const Camera& camera, Isa isa, int count, const float* px, const double* py,
            RTCRayHit16& packet) {
    if (isa == Isa::avx512) return raysAtAvx512(camera, count, px, py, packet);
    camera.rawRaysAt(count, px, py, packet.ray.org_x, packet.ray.org_y, packet.ray.org_z,
                     packet.ray.dir_x, packet.ray.dir_y, packet.ray.dir_z);
}

}  // namespace illum
