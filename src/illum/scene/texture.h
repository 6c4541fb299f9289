// SPDX-License-Identifier: Apache-2.0
#pragma once

// Image textures for OBJ/MTL maps (map_Ka, map_Kd, map_Ks, map_d): 8-bit RGBA texels, decoded
// from sRGB to linear intensity when sampled, bilinear with wrapping (repeat).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

namespace illum {

struct Texture {
    int width = 0;
    int height = 0;
    bool hasAlpha = false;             ///< the file had an alpha channel
    std::vector<std::uint8_t> texels;  ///< RGBA, row 0 at the top of the image
    std::string path;

    /// The bilinear sample at texture coordinates (u, v), v pointing up (OBJ's convention:
    /// v = 0 is the bottom row), wrapping outside [0, 1). RGB decoded from sRGB to linear;
    /// alpha as stored (0–1).
    glm::vec4 sample(float u, float v) const;
    /// A map_d value at (u, v): the alpha channel where the image has one, else its red
    /// channel (a grey mask), as stored, not decoded.
    float sampleScalar(float u, float v) const;
};

/// A texture as a material uses it: MTL's -s (scale) and -o (offset) of the coordinates,
/// and -clamp (clamp to the edge instead of wrapping).
struct TextureMap {
    std::shared_ptr<const Texture> texture;
    float scale[2] = {1.0f, 1.0f};
    float offset[2] = {0.0f, 0.0f};
    bool clamp = false;

    explicit operator bool() const { return texture != nullptr; }
    /// The coordinates the texture is sampled at for a surface's (u, v).
    void transform(float& u, float& v) const;
    glm::vec4 sample(float u, float v) const {
        transform(u, v);
        return texture->sample(u, v);
    }
    float sampleScalar(float u, float v) const {
        transform(u, v);
        return texture->sampleScalar(u, v);
    }
};

/// The maps a material may carry; empty for the ones it lacks.
struct MaterialMaps {
    TextureMap ambient;   ///< multiplies ka·Od (map_Ka)
    TextureMap diffuse;   ///< multiplies kd·Od (map_Kd)
    TextureMap specular;  ///< multiplies ks·Os (map_Ks)
    TextureMap opacity;   ///< multiplies d (map_d)
    TextureMap emission;  ///< multiplies Ke (MTL illum 0: the colour is Kd·map_Kd, unlit)
    bool any() const {
        return static_cast<bool>(ambient) || static_cast<bool>(diffuse) ||
               static_cast<bool>(specular) || static_cast<bool>(opacity) ||
               static_cast<bool>(emission);
    }
};

}  // namespace illum
