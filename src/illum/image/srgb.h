// SPDX-License-Identifier: Apache-2.0
#pragma once

// The sRGB transfer function (IEC 61966-2-1), written once: encoding linear intensity into
// 8-bit codes for PNG, decoding 8-bit texels and viewer pixels back to linear.

#include <array>
#include <cstdint>
#include <vector>

#include "illum/image/image.h"
#include "illum/util/enum_names.h"

namespace illum {

/// How 8-bit outputs store linear intensity: sRGB-encoded (the default) or scaled linearly.
enum class Encoding { srgb, linear };

template <>
struct EnumNames<Encoding> {
    static constexpr std::array<EnumName<Encoding>, 2> kTable = {
        {{Encoding::srgb, "srgb"}, {Encoding::linear, "linear"}}};
};

/// The sRGB encoding of linear `c`: 12.92c below 0.0031308, else 1.055c^(1/2.4) − 0.055.
double srgbEncode(double linear);
/// Its inverse on an encoded value in [0, 1]: s/12.92 up to 0.04045, else ((s + 0.055)/1.055)^2.4.
double srgbDecode(double encoded);
/// srgbDecode(code/255) for the 256 8-bit codes, in float (textures, the viewer's row plot).
const std::array<float, 256>& srgbDecodeTable();

/// One channel as an 8-bit code: clamped to [0, 1] (NaN → 0), then sRGB-encoded or scaled
/// linearly, rounded to the nearest code.
std::uint8_t toByte(float value, Encoding encoding);

/// 8-bit RGB of the whole image, toByte per channel (in parallel).
std::vector<std::uint8_t> toRgb8(const Image& image, Encoding encoding);

/// toByte of `count` floats at `in` into `out` (a row of an image, for an encoder that takes
/// rows: no copy of the whole image).
void toBytes(const float* in, std::size_t count, Encoding encoding, std::uint8_t* out);

}  // namespace illum
