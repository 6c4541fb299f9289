// SPDX-License-Identifier: Apache-2.0
#include "illum/image/srgb.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "illum/math/lanes.h"

namespace illum {

namespace {

// Linear values where the 8-bit sRGB code steps from v − 1 to v, for v = 1..255.
const std::array<double, 255>& srgbThresholds() {
    static const std::array<double, 255> thresholds = [] {
        std::array<double, 255> t{};
        for (int v = 1; v <= 255; ++v)
            t[v - 1] = srgbDecode((v - 0.5) / 255.0);  // the sRGB value halfway between codes
        return t;
    }();
    return thresholds;
}

std::uint8_t encodeChannel(float value, Encoding encoding, const std::array<double, 255>& t) {
    if (!(value > 0.0f)) return 0;  // also NaN
    if (value >= 1.0f) return 255;
    if (encoding == Encoding::linear) {
        // value is in (0, 1): adding 0.5 and truncating rounds half up, without lround's call.
        const float scaled = value * 255.0f + 0.5f;
        return static_cast<std::uint8_t>(scaled);
    }
    return static_cast<std::uint8_t>(std::upper_bound(t.begin(), t.end(), value) - t.begin());
}

// The sRGB code of every float in (0, 1) by its top bits: floats sharing their bits above the
// 15 lowest get one code, unless a threshold falls among them (−1: search). The same codes as
// encodeChannel, without its search for all but 1 in 128 buckets.
constexpr int kBucketShift = 15;
constexpr std::uint32_t kOneBits = 0x3F800000u;  // 1.0f

const std::vector<std::int16_t>& srgbBuckets() {
    static const std::vector<std::int16_t> buckets = [] {
        const auto& t = srgbThresholds();
        std::vector<std::int16_t> b(kOneBits >> kBucketShift);
        for (std::uint32_t i = 0; i < b.size(); ++i) {
            const auto lo = std::bit_cast<float>(i << kBucketShift);
            const auto hi = std::bit_cast<float>(((i + 1) << kBucketShift) - 1);
            const std::uint8_t a = encodeChannel(lo, Encoding::srgb, t);
            b[i] = a == encodeChannel(hi, Encoding::srgb, t) ? static_cast<std::int16_t>(a)
                                                             : std::int16_t{-1};
        }
        return b;
    }();
    return buckets;
}

std::uint8_t encodeChannelFast(float value, Encoding encoding, const std::array<double, 255>& t,
                               const std::vector<std::int16_t>& buckets) {
    if (encoding == Encoding::srgb && value > 0.0f && value < 1.0f) {
        const std::int16_t code = buckets[std::bit_cast<std::uint32_t>(value) >> kBucketShift];
        if (code >= 0) return static_cast<std::uint8_t>(code);
    }
    return encodeChannel(value, encoding, t);
}

}  // namespace

double srgbEncode(double c) {
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

double srgbDecode(double s) {
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}

const std::array<float, 256>& srgbDecodeTable() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) t[i] = static_cast<float>(srgbDecode(i / 255.0));
        return t;
    }();
    return table;
}

std::uint8_t toByte(float value, Encoding encoding) {
    return encodeChannelFast(value, encoding, srgbThresholds(), srgbBuckets());
}

void toBytes(const float* in, std::size_t count, Encoding encoding, std::uint8_t* out) {
    if (encoding == Encoding::linear) {
        // encodeChannel's linear codes, 16 at a time (the viewer's frames of the lecture's
        // linear scenes). The lanes' maximum gives its second operand where the first is NaN: NaN →
        // 0.
        std::size_t i = 0;
        const Float4 zero = splat<Float4>(0.0f), one = splat<Float4>(1.0f);
        const Float4 scale = splat<Float4>(255.0f), half = splat<Float4>(0.5f);
        const auto codes = [&](const float* p) {
            return truncateToInt(minOf(maxOf(loadLanes<Float4>(p), zero), one) * scale + half);
        };
        for (; i + 16 <= count; i += 16)
            storeBytes16(out + i, packBytes(codes(in + i), codes(in + i + 4), codes(in + i + 8),
                                            codes(in + i + 12)));
        for (; i < count; ++i) out[i] = encodeChannel(in[i], encoding, srgbThresholds());
        return;
    }
    const auto& t = srgbThresholds();
    const auto& buckets = srgbBuckets();
    for (std::size_t i = 0; i < count; ++i) out[i] = encodeChannelFast(in[i], encoding, t, buckets);
}

std::vector<std::uint8_t> toRgb8(const Image& image, Encoding encoding) {
    std::vector<std::uint8_t> out(image.pixels.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, image.pixels.size(), 1 << 16),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          toBytes(image.pixels.data() + r.begin(), r.size(), encoding,
                                  out.data() + r.begin());
                      });
    return out;
}

}  // namespace illum
