// SPDX-License-Identifier: Apache-2.0
// Textures from image files and from the images model files hold (loadTexture,
// decodeTexture, obj_reader.h), through stb_image, shared while held (file_cache.h).

#include <stb_image.h>

#include <charconv>
#include <climits>
#include <cstdint>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "illum/io/file_cache.h"
#include "illum/io/load_limits.h"
#include "illum/io/model_reader.h"
#include "illum/io/obj_reader.h"

namespace illum {

namespace {

// An image `width` × `height` (from its header) may be decoded: its RGBA texels (and stb's
// own copy while it converts) within the thread's memory limit.
void checkTextureSize(int width, int height, std::uint64_t fileBytes, const std::string& name) {
    const std::uint64_t texels =
        static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
    checkLoadMemory(loadLimits(), name, fileBytes, 8 * texels);
}

std::shared_ptr<const Texture> textureOf(stbi_uc* pixels, int width, int height, int channels,
                                         const std::string& name) {
    if (!pixels)
        throw Error(SourceLocation{name, 0, 0},
                    fmt::format("cannot read the texture: {}", stbi_failure_reason()));
    auto texture = std::make_shared<Texture>();
    texture->width = width;
    texture->height = height;
    texture->hasAlpha = channels == 2 || channels == 4;
    texture->path = name;
    texture->texels.assign(pixels, pixels + 4 * static_cast<std::size_t>(width) * height);
    stbi_image_free(pixels);
    return texture;
}

std::shared_ptr<const Texture> readTexture(const std::string& path) {
    int width = 0, height = 0, channels = 0;
    if (stbi_info(path.c_str(), &width, &height, &channels) != 0) {
        std::error_code ec;
        checkTextureSize(width, height, std::filesystem::file_size(path, ec), path);
    }
    stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
    return textureOf(pixels, width, height, channels, path);
}

// "<model>#<index>" where <model> is a model file: the model and the index; false else.
bool splitEmbedded(const std::string& path, std::string& model, std::size_t& index) {
    const std::size_t hash = path.rfind('#');
    if (hash == std::string::npos || hash + 1 >= path.size()) return false;
    const char* first = path.data() + hash + 1;
    const char* last = path.data() + path.size();
    const auto [end, ec] = std::from_chars(first, last, index);
    if (ec != std::errc() || end != last) return false;
    model = path.substr(0, hash);
    return isAssimpPath(model);
}

}  // namespace

std::shared_ptr<const Texture> decodeTexture(const void* bytes, std::size_t size,
                                             const std::string& name) {
    if (size > static_cast<std::size_t>(INT_MAX))
        throw Error(SourceLocation{name, 0, 0}, "cannot read the texture: larger than 2 GiB");
    const auto* data = static_cast<const stbi_uc*>(bytes);
    const int length = static_cast<int>(size);
    int width = 0, height = 0, channels = 0;
    if (stbi_info_from_memory(data, length, &width, &height, &channels) != 0)
        checkTextureSize(width, height, size, name);
    stbi_uc* pixels = stbi_load_from_memory(data, length, &width, &height, &channels, 4);
    return textureOf(pixels, width, height, channels, name);
}

std::shared_ptr<const Texture> loadTexture(const std::string& path) {
    std::string modelPath;
    std::size_t index = 0;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec) && splitEmbedded(path, modelPath, index)) {
        const std::shared_ptr<const ObjModel> model = loadModelCached(modelPath);  // checked there
        if (index < model->embeddedTextures.size() && model->embeddedTextures[index])
            return model->embeddedTextures[index];
        throw Error(SourceLocation{path, 0, 0},
                    fmt::format("the model has no image {} that a material's colour map uses "
                                "({} images in all)",
                                index, model->embeddedTextures.size()));
    }
    checkFileAccess(loadLimits(), path);
    return cachedLoad<Texture>(path, [&] { return readTexture(path); });
}

}  // namespace illum
