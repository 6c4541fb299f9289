// SPDX-License-Identifier: Apache-2.0
#pragma once

// The film: where a pass's values become pixels of the image and of the per-term (AOV)
// images. A block's colour is written row by row in the float lanes; the AOVs pixel by pixel.
// Internal to render.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "illum/image/aov.h"
#include "illum/image/image.h"
#include "illum/math/lanes.h"
#include "illum/render/frame.h"
#include "illum/render/packet.h"

namespace illum {

/// aovChannel's answer for the samples AOV, which is no channel of the packets.
inline constexpr int kSamplesChannel = -2;

/// The first of PacketOutput's channels holding `aov`, and whether it is a scalar; −1 for the
/// AOVs that are always zero so far, kSamplesChannel for the samples count.
int aovChannel(Aov aov, bool& scalar);

class Film {
  public:
    /// `aovImages` receives one image per frame.options.aovs where frame.aovs holds.
    Film(const Frame& frame, Image& image, std::vector<Image>* aovImages)
        : image_(image), aovImages_(aovImages), aovs_(frame.options.aovs), withAovs_(frame.aovs) {}

    /// The colour of pixel (x, y) (3 floats), as written.
    const float* colour(int x, int y) const { return image_.at(x, y); }

    /// Writes channel sums (values[c·stride + index], scaled) to the image and the AOV images;
    /// `count` is the samples AOV's value.
    void writePixel(int x, int y, const float* values, int stride, int index, float scale,
                    int count) const {
        float* p = image_.at(x, y);
        for (int c = 0; c < 3; ++c)
            p[c] = values[(PacketOutput::kColor + c) * stride + index] * scale;
        if (withAovs_) writeAovs(x, y, values, stride, index, scale, count);
    }

    /// Adds pixel (x, y)'s values as written (the colour, and each AOV's channels) to the sums
    /// at sums[c·stride + index].
    void addPixel(int x, int y, float* sums, int stride, int index) const;

    /// Writes a block's lanes (all lane 0's value where `one`), clipped to [0, x1) × [0, y1):
    /// the colour row by row, then the AOVs pixel by pixel (`count`: the samples AOV's value).
    void writeBlock(const float (*values)[kLanes], int bx, int by, int x1, int y1, float scale,
                    bool one, int count) const {
        const int w = std::min(kBlock, x1 - bx);
        const int h = std::min(kBlock, y1 - by);
        // (A sum plus +0 is itself: it is never −0. Lanes shaded once, the values of one
        // sample, take the +0 here that the sum would have added.)
        const Float4 zero = splat<Float4>(0.0f);
        const Float4 times = splat<Float4>(scale);
        const float* r = values[PacketOutput::kColor];
        const float* g = values[PacketOutput::kColor + 1];
        const float* b = values[PacketOutput::kColor + 2];
        for (int row = 0; row < h; ++row) {
            float* p = image_.at(bx, by + row);
            if (w == kBlock && one) {
                storeRgb4(p, splat<Float4>(r[0] * scale), splat<Float4>(g[0] * scale),
                          splat<Float4>(b[0] * scale));
                continue;
            }
            if (w == kBlock) {
                const auto at = static_cast<std::size_t>(row) * kBlock;
                const auto lanes = [&](const float* c) {
                    return (loadLanes<Float4>(c + at) + zero) * times;
                };
                storeRgb4(p, lanes(r), lanes(g), lanes(b));
                continue;
            }
            for (int i = 0; i < w; ++i) {
                const int lane = one ? 0 : row * kBlock + i;
                for (int c = 0; c < 3; ++c) {
                    const float v = values[PacketOutput::kColor + c][lane];
                    p[3 * i + c] = (one ? v : v + 0.0f) * scale;
                }
            }
        }
        if (!withAovs_) return;
        // (The colour again, unscaled by the +0: with the AOVs it is as writePixel writes it.)
        for (int row = 0; row < h; ++row)
            for (int i = 0; i < w; ++i)
                writePixel(bx + i, by + row, &values[0][0], kLanes, one ? 0 : row * kBlock + i,
                           scale, count);
    }

  private:
    void writeAovs(int x, int y, const float* values, int stride, int index, float scale,
                   int count) const;
    /// f(channel, scalar, pixel) for each AOV image's pixel (x, y), in order (aovChannel).
    template <typename F>
    void forEachAov(int x, int y, const F& f) const {
        for (std::size_t a = 0; a < aovs_.size(); ++a) {
            bool scalar = false;
            const int channel = aovChannel(aovs_[a], scalar);
            f(channel, scalar, (*aovImages_)[a].at(x, y));
        }
    }

    Image& image_;
    std::vector<Image>* aovImages_;
    const std::vector<Aov>& aovs_;
    bool withAovs_;
};

}  // namespace illum
