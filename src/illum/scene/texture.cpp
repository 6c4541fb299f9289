// SPDX-License-Identifier: Apache-2.0
#include "illum/scene/texture.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "illum/image/srgb.h"

namespace illum {

namespace {

// The four texels around (u, v) and their bilinear weights, wrapping at the edges.
struct Footprint {
    std::size_t at[4];
    float weight[4];
};

Footprint footprint(const Texture& t, float u, float v) {
    // Texel centres at (i + 0.5)/width; v up, rows down.
    const float x = (u - std::floor(u)) * static_cast<float>(t.width) - 0.5f;
    const float y = (1.0f - (v - std::floor(v))) * static_cast<float>(t.height) - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const float ax = x - fx, ay = y - fy;
    const auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
    const int x0 = wrap(static_cast<int>(fx), t.width),
              x1 = wrap(static_cast<int>(fx) + 1, t.width);
    const int y0 = wrap(static_cast<int>(fy), t.height);
    const int y1 = wrap(static_cast<int>(fy) + 1, t.height);
    const auto index = [&](int xi, int yi) {
        return 4 * (static_cast<std::size_t>(yi) * static_cast<std::size_t>(t.width) +
                    static_cast<std::size_t>(xi));
    };
    return {{index(x0, y0), index(x1, y0), index(x0, y1), index(x1, y1)},
            {(1 - ax) * (1 - ay), ax * (1 - ay), (1 - ax) * ay, ax * ay}};
}

}  // namespace

void TextureMap::transform(float& u, float& v) const {
    u = u * scale[0] + offset[0];
    v = v * scale[1] + offset[1];
    if (clamp) {
        // Just inside the last texel centre's half: clamped coordinates do not wrap around.
        const float w = texture ? 0.5f / static_cast<float>(std::max(texture->width, 1)) : 0.0f;
        const float h = texture ? 0.5f / static_cast<float>(std::max(texture->height, 1)) : 0.0f;
        u = std::clamp(u, w, 1.0f - w);
        v = std::clamp(v, h, 1.0f - h);
    }
}

glm::vec4 Texture::sample(float u, float v) const {
    if (width <= 0 || height <= 0 || !std::isfinite(u) || !std::isfinite(v)) return glm::vec4(1.0f);
    const Footprint f = footprint(*this, u, v);
    const std::array<float, 256>& lin = srgbDecodeTable();
    glm::vec4 s(0.0f);
    for (int k = 0; k < 4; ++k) {
        const std::uint8_t* p = &texels[f.at[k]];
        s += f.weight[k] *
             glm::vec4(lin[p[0]], lin[p[1]], lin[p[2]], static_cast<float>(p[3]) / 255.0f);
    }
    return s;
}

float Texture::sampleScalar(float u, float v) const {
    if (width <= 0 || height <= 0 || !std::isfinite(u) || !std::isfinite(v)) return 1.0f;
    const Footprint f = footprint(*this, u, v);
    const int channel = hasAlpha ? 3 : 0;
    float s = 0.0f;
    for (int k = 0; k < 4; ++k)
        s += f.weight[k] * (static_cast<float>(texels[f.at[k] + channel]) / 255.0f);
    return s;
}

}  // namespace illum
