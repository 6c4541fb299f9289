// SPDX-License-Identifier: Apache-2.0
#include "illum/render/film.h"

namespace illum {

int aovChannel(Aov aov, bool& scalar) {
    scalar = false;
    switch (aov) {
        case Aov::ambient:
            return PacketOutput::kAmbient;
        case Aov::diffuse:
            return PacketOutput::kDiffuse;
        case Aov::specular:
            return PacketOutput::kSpecular;
        case Aov::normal:
            return PacketOutput::kNormal;
        case Aov::depth:
            scalar = true;
            return PacketOutput::kDepth;
        case Aov::s0:
            scalar = true;
            return PacketOutput::kS0;
        case Aov::nDotL:
            scalar = true;
            return PacketOutput::kNDotL;
        case Aov::reflected:
            return PacketOutput::kReflected;
        case Aov::transmitted:
            return PacketOutput::kTransmitted;
        case Aov::samples:
            scalar = true;
            return kSamplesChannel;
    }
    return -1;
}

void Film::writeAovs(int x, int y, const float* values, int stride, int index, float scale,
                     int count) const {
    forEachAov(x, y, [&](int channel, bool scalar, float* q) {
        for (int c = 0; c < 3; ++c) {
            if (channel == kSamplesChannel)
                q[c] = static_cast<float>(count);
            else
                q[c] = channel < 0 ? 0.0f
                                   : values[(channel + (scalar ? 0 : c)) * stride + index] * scale;
        }
    });
}

void Film::addPixel(int x, int y, float* sums, int stride, int index) const {
    const float* p = image_.at(x, y);
    for (int c = 0; c < 3; ++c) sums[(PacketOutput::kColor + c) * stride + index] += p[c];
    if (!withAovs_) return;
    forEachAov(x, y, [&](int channel, bool scalar, const float* q) {
        if (channel < 0) return;
        for (int c = 0; c < (scalar ? 1 : 3); ++c) sums[(channel + c) * stride + index] += q[c];
    });
}

}  // namespace illum
