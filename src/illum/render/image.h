#pragma once

// An image of linear float RGB, row-major from the top-left pixel.

#include <cstdint>
#include <vector>

#include "illum/math/vec.h"

namespace illum {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<float> pixels;  ///< 3 floats (R, G, B) per pixel

    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 3, 0.0f) {}

    float* at(int x, int y) { return &pixels[(static_cast<std::size_t>(y) * width + x) * 3]; }
    const float* at(int x, int y) const {
        return &pixels[(static_cast<std::size_t>(y) * width + x) * 3];
    }
    Rgb rgb(int x, int y) const {
        const float* p = at(x, y);
        return {p[0], p[1], p[2]};
    }
};

}  // namespace illum
