// SPDX-License-Identifier: Apache-2.0
// Adaptive sampling's 8-bit sRGB codes of a block's 16 lanes in the wider instruction sets
// (math/isa.h): each lane's index into a table of the codes of `steps` steps of the linear
// value (its value × steps, NaN and negatives 0, clamped to steps), then the table's byte
// there, gathered. The same indices and bytes as the baseline's SrgbCodes::ofLanes
// (render/first_pass_planes.cpp) lane by lane.
#pragma once

#include <cstdint>

namespace illum::detail {

/// The codes of `rows` rows of 16 values, linear[16 r .. 16 r + 15], into out[16 r ..]; `table`
/// holds steps + 1 codes and 3 bytes more (each lane's gather reads 4 bytes from its index).
/// The rows' gathers are independent, so that their latencies overlap.
void srgbCodesAvx2(const float* linear, int rows, const std::uint8_t* table, float steps,
                   std::uint8_t* out);
void srgbCodesAvx512(const float* linear, int rows, const std::uint8_t* table, float steps,
                     std::uint8_t* out);

}  // namespace illum::detail
