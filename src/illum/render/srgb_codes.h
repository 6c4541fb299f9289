// SPDX-License-Identifier: Apache-2.0
// Adaptive sampling's 8-bit sRGB codes of a block's 16 lanes in the wider instruction sets
// (math/isa.h): each lane's index into a table of the codes of `steps` steps of the linear
// value (its value × steps, NaN and negatives 0, clamped to steps), then the table's byte
// there, gathered. The same indices and bytes as the baseline's SrgbCodes::ofLanes
// (render/renderer.cpp) lane by lane.
#pragma once

#include <cstdint>

namespace illum::detail {

/// The codes of linear[0..15] into out[0..15]; `table` holds steps + 1 codes and 3 bytes more
/// (each lane's gather reads 4 bytes from its index).
void srgbCodesAvx2(const float* linear, const std::uint8_t* table, float steps, std::uint8_t* out);
void srgbCodesAvx512(const float* linear, const std::uint8_t* table, float steps,
                     std::uint8_t* out);

}  // namespace illum::detail
