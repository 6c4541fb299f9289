// SPDX-License-Identifier: Apache-2.0
#include "illum/render/first_pass_planes.h"

#include <algorithm>

#include "illum/image/image.h"
#include "illum/image/srgb.h"
#include "illum/render/srgb_codes.h"

namespace illum {

int planesFor(const detail::SceneData& data) {
    const std::uint64_t materials = std::max<std::uint64_t>(data.description.materials.size(), 1);
    const std::uint64_t largest = (data.description.objects.size() + 1) * materials;
    int bytes = 1;
    while (bytes < 4 && (largest >> (8 * bytes)) != 0) ++bytes;
    return kColorPlanes + bytes;
}

SrgbCodes::SrgbCodes() {
    for (int i = 0; i <= kSteps; ++i)
        table_[static_cast<std::size_t>(i)] =
            toByte(static_cast<float>((i + 0.5) / kSteps), Encoding::srgb);
}

void SrgbCodes::ofLanes(Isa isa, const float (*linear)[kLanes], int rows,
                        std::uint8_t (*out)[kLanes]) const {
    if (isa == Isa::avx512)
        return detail::srgbCodesAvx512(linear[0], rows, table_.data(), float{kSteps}, out[0]);
    if (isa == Isa::avx2)
        return detail::srgbCodesAvx2(linear[0], rows, table_.data(), float{kSteps}, out[0]);
    const Float4 steps = splat<Float4>(static_cast<float>(kSteps));  // the scale and the last
    const Float4 zero = splat<Float4>(0.0f);
    for (int row = 0; row < rows; ++row) {
        alignas(16) std::int32_t index[kLanes];
        for (int q = 0; q < kLanes; q += 4) {
            const Float4 scaled = loadLanes<Float4>(linear[row] + q) * steps;
            const Int4 at = truncateToInt(minOf(maxOf(scaled, zero), steps));
            std::memcpy(index + q, &at, sizeof at);
        }
        for (int i = 0; i < kLanes; ++i) out[row][i] = table_[static_cast<std::size_t>(index[i])];
    }
}

FirstPassMemory::FirstPassMemory(std::size_t blocks, int planes)
    : blocks_(blocks),
      planes_(planes),
      words_((static_cast<std::size_t>(planes) + 1) * blocks * (kLanes / 4)) {
    {
        Kept& k = kept();
        const std::lock_guard lock(k.mutex);
        if (k.words >= words_) {
            buffer_ = std::move(k.buffer);
            words_ = k.words;
            k.words = 0;
        }
    }
    // Not zeroed: the first pass writes every pixel before the second reads it. On huge pages
    // as images are: a large image's planes faulted in 4 KiB at a time in a fresh process
    // would cost the first pass more than its rays.
    if (!buffer_) buffer_.reset(static_cast<std::uint32_t*>(allocateImageMemory(words_ * 4)));
}

FirstPassMemory::~FirstPassMemory() {
    if (words_ > kKeptWords) return;
    Kept& k = kept();
    const std::lock_guard lock(k.mutex);
    if (words_ > k.words) {
        k.buffer = std::move(buffer_);
        k.words = words_;
    }
}

FirstPassMemory::Kept& FirstPassMemory::kept() {
    static Kept k;
    return k;
}

FirstPassView FirstPassMemory::view(int blocksX) const {
    FirstPassView v;
    auto* bytes = reinterpret_cast<std::uint8_t*>(buffer_.get());
    for (int c = 0; c < planes_; ++c) v.plane[c] = bytes + static_cast<std::size_t>(c) * kLanes;
    v.blockStride = static_cast<std::size_t>(planes_) * kLanes;
    v.summary = reinterpret_cast<Bytes16*>(bytes + v.blockStride * blocks_);
    v.blocksX = blocksX;
    return v;
}

}  // namespace illum
