// SPDX-License-Identifier: Apache-2.0
#pragma once

// An image of linear float RGB, row-major from the top-left pixel.

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <utility>
#include <vector>

#include "illum/math/vec.h"

namespace illum {

/// Memory for `bytes` of image data, released with std::free; throws std::bad_alloc.
void* allocateImageMemory(std::size_t bytes);

/// The allocator of image buffers: leaves floats uninitialised (a renderer writes every pixel,
/// and zero-filling a 1080p image first is a pass over 25 MB) and, for large buffers, asks
/// Linux for transparent huge pages, so that first touching the buffer costs a dozen page
/// faults instead of thousands.
template <typename T>
struct ImageAllocator {
    using value_type = T;  // NOLINT(readability-identifier-naming): the allocator interface
    ImageAllocator() = default;
    template <typename U>
    ImageAllocator(const ImageAllocator<U>& /*other*/) {}  // NOLINT: allocator conversion

    T* allocate(std::size_t n) { return static_cast<T*>(allocateImageMemory(n * sizeof(T))); }
    void deallocate(T* p, std::size_t /*n*/) { std::free(p); }
    template <typename U>
    void construct(U* p) {
        ::new (static_cast<void*>(p)) U;  // default-, not value-initialised
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
    friend bool operator==(const ImageAllocator&, const ImageAllocator&) { return true; }
};

struct Image {
    int width = 0;
    int height = 0;
    std::vector<float, ImageAllocator<float>> pixels;  ///< 3 floats (R, G, B) per pixel

    Image() = default;
    /// An image of w × h pixels whose values are unspecified until written.
    Image(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 3) {}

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
