// SPDX-License-Identifier: Apache-2.0
#include "illum/testing/png.h"

#include <spng.h>

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "illum/output/image_io.h"

namespace illum::testing {

Rgb8Image readPng(const std::string& path) {
    std::unique_ptr<std::FILE, decltype(&std::fclose)> file(std::fopen(path.c_str(), "rb"),
                                                            std::fclose);
    if (!file) throw std::runtime_error("cannot open " + path);
    std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)> ctx(spng_ctx_new(0), spng_ctx_free);
    spng_set_png_file(ctx.get(), file.get());
    spng_ihdr ihdr{};
    if (spng_get_ihdr(ctx.get(), &ihdr)) throw std::runtime_error("not a PNG: " + path);
    std::size_t size = 0;
    spng_decoded_image_size(ctx.get(), SPNG_FMT_RGB8, &size);
    Rgb8Image image;
    image.width = static_cast<int>(ihdr.width);
    image.height = static_cast<int>(ihdr.height);
    image.rgb.resize(size);
    if (spng_decode_image(ctx.get(), image.rgb.data(), size, SPNG_FMT_RGB8, 0))
        throw std::runtime_error("cannot decode " + path);
    return image;
}

void writePng(const Rgb8Image& image, const std::string& path) {
    writePng8(image.rgb, image.width, image.height, path, false);
}

}  // namespace illum::testing
