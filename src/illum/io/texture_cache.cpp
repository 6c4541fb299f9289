// SPDX-License-Identifier: Apache-2.0
// Textures from image files (loadTexture, obj_reader.h), through stb_image, shared while
// held (file_cache.h).

#include <stb_image.h>

#include <fmt/format.h>

#include "illum/io/file_cache.h"
#include "illum/io/obj_reader.h"

namespace illum {

namespace {

std::shared_ptr<const Texture> readTexture(const std::string& path) {
    int width = 0, height = 0, channels = 0;
    stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
    if (!pixels)
        throw Error(SourceLocation{path, 0, 0},
                    fmt::format("cannot read the texture: {}", stbi_failure_reason()));
    auto texture = std::make_shared<Texture>();
    texture->width = width;
    texture->height = height;
    texture->hasAlpha = channels == 2 || channels == 4;
    texture->path = path;
    texture->texels.assign(pixels, pixels + 4 * static_cast<std::size_t>(width) * height);
    stbi_image_free(pixels);
    return texture;
}

}  // namespace

std::shared_ptr<const Texture> loadTexture(const std::string& path) {
    return cachedLoad<Texture>(path, [&] { return readTexture(path); });
}

}  // namespace illum
