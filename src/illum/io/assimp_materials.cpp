// SPDX-License-Identifier: Apache-2.0
// The materials of a model read through assimp, mapped onto the lecture's model by the rules of
// docs/formats.md, "Materials", and the model's own images they use (assimp_parts.h).

#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "illum/io/assimp_parts.h"
#include "illum/io/load_limits.h"
#include "illum/util/file_text.h"

namespace illum::assimp_io {

namespace {

// Colours are kept in [0, 10⁶] (a file's absurd value would otherwise fail the generated
// scene's own range checks, far from the file), exponents in [0, 10⁴].
constexpr double kMaxColor = 1e6;
constexpr double kMaxShininess = 10000.0;

Rgb colorOf(const aiColor4D& c) { return glm::clamp(Rgb(c.r, c.g, c.b), Rgb(0.0), Rgb(kMaxColor)); }

bool getColor(const aiMaterial& m, const char* key, unsigned type, unsigned index, Rgb& out) {
    aiColor4D c;
    if (m.Get(key, type, index, c) != AI_SUCCESS) return false;
    out = colorOf(c);
    return std::isfinite(out.r) && std::isfinite(out.g) && std::isfinite(out.b);
}

bool getFloat(const aiMaterial& m, const char* key, unsigned type, unsigned index, double& out) {
    ai_real f = 0;
    if (m.Get(key, type, index, f) != AI_SUCCESS || !std::isfinite(f)) return false;
    out = f;
    return true;
}

// A material's texture `type` (its first): a file beside the model, or one of the model's
// own images.
struct TextureFile {
    std::string path;   ///< as the file names it; empty: none, or embedded
    int embedded = -1;  ///< the index of the model's own image; -1: none
};

TextureFile textureOf(const aiMaterial& m, aiTextureType type, const aiScene& scene) {
    TextureFile out;
    aiString file;
    if (m.GetTextureCount(type) == 0 || m.GetTexture(type, 0, &file) != AI_SUCCESS) return out;
    const std::string name = file.C_Str();
    if (name.empty()) return out;
    // "*3" (glTF, and assimp's convention) or the image's own file name (FBX).
    if (const aiTexture* image = scene.GetEmbeddedTexture(file.C_Str())) {
        for (unsigned i = 0; i < scene.mNumTextures; ++i)
            if (scene.mTextures[i] == image) out.embedded = static_cast<int>(i);
        return out;
    }
    if (name[0] != '*') out.path = name;  // "*" naming no image: none
    return out;
}

// The texture a material's colour comes from: glTF's base colour, else the diffuse one.
TextureFile colourTextureOf(const aiMaterial& m, const aiScene& scene) {
    TextureFile color = textureOf(m, aiTextureType_BASE_COLOR, scene);
    if (color.path.empty() && color.embedded < 0)
        color = textureOf(m, aiTextureType_DIFFUSE, scene);
    return color;
}

// The model's image `image` as a texture named "<file>#<index>": compressed bytes (PNG, JPEG;
// mHeight 0, mWidth bytes) through decodeTexture, else mWidth × mHeight BGRA texels.
std::shared_ptr<const Texture> embeddedImage(const aiTexture& image, unsigned index,
                                             const std::string& file) {
    const std::string name = fmt::format("{}#{}", file, index);
    if (image.mHeight == 0) return decodeTexture(image.pcData, image.mWidth, name);
    if (image.mWidth > 65536 || image.mHeight > 65536)
        throw Error(SourceLocation{name, 0, 0},
                    fmt::format("the image is {}x{} texels, more than 65536 a side", image.mWidth,
                                image.mHeight));
    const std::uint64_t texels = static_cast<std::uint64_t>(image.mWidth) * image.mHeight;
    checkLoadMemory(loadLimits(), name, 4 * texels, 4 * texels);
    auto texture = std::make_shared<Texture>();
    texture->width = static_cast<int>(image.mWidth);
    texture->height = static_cast<int>(image.mHeight);
    texture->path = name;
    texture->texels.resize(4 * texels);
    for (std::uint64_t i = 0; i < texels; ++i) {
        const aiTexel& t = image.pcData[i];
        std::uint8_t* rgba = &texture->texels[4 * i];
        rgba[0] = t.r;
        rgba[1] = t.g;
        rgba[2] = t.b;
        rgba[3] = t.a;
        texture->hasAlpha = texture->hasAlpha || t.a != 255;
    }
    return texture;
}

// glTF's metallic-roughness (docs/formats.md, "glTF 2.0"): kd·Od = base·(1 − metallic),
// ks·Os = F0 = mix(0.04, base, metallic), n = 2/α² − 2 with α = roughness² (Blinn-Phong's
// exponent of the Beckmann width α), at most 10,000.
void metallicRoughness(const aiMaterial& a, Material& m) {
    Rgb base(1.0);
    if (!getColor(a, AI_MATKEY_BASE_COLOR, base)) getColor(a, AI_MATKEY_COLOR_DIFFUSE, base);
    base = glm::max(base, Rgb(0.0));
    double metallic = 1.0, roughness = 1.0;  // glTF's defaults
    getFloat(a, AI_MATKEY_METALLIC_FACTOR, metallic);
    getFloat(a, AI_MATKEY_ROUGHNESS_FACTOR, roughness);
    metallic = std::clamp(metallic, 0.0, 1.0);
    roughness = std::clamp(roughness, 0.0, 1.0);
    m.ambient = Rgb(1.0);
    m.diffuse = Rgb(1.0);
    m.diffuseColor = base * (1.0 - metallic);
    m.specular = Rgb(1.0);
    m.specularColor = Rgb(0.04) * (1.0 - metallic) + base * metallic;
    const double alpha = roughness * roughness;
    // α² ≤ 2/(kMax + 2) would give n ≥ kMax (and α = 0 infinity): the cap.
    const double n =
        alpha * alpha <= 2.0 / (kMaxShininess + 2.0) ? kMaxShininess : 2.0 / (alpha * alpha) - 2.0;
    m.shininess = Rgb(n);
}

// Phong-style properties (docs/formats.md, "Phong-style materials"), as the MTL reader maps
// Ka, Kd, Ks: the colours in Od and Os with kd = ks = 1, ka = Ka/Kd per channel.
void phongStyle(const aiMaterial& a, Material& m) {
    Rgb kd(0.8);
    getColor(a, AI_MATKEY_COLOR_DIFFUSE, kd);
    kd = glm::max(kd, Rgb(0.0));
    Rgb ka = kd;
    const bool hasAmbient = getColor(a, AI_MATKEY_COLOR_AMBIENT, ka);
    ka = glm::max(ka, Rgb(0.0));
    // Many exporters write an ambient of 0 meaning "none": the lecture's ka = kd then.
    if (!hasAmbient || ka == Rgb(0.0)) ka = kd;
    Rgb ks(0.0);
    getColor(a, AI_MATKEY_COLOR_SPECULAR, ks);
    ks = glm::max(ks, Rgb(0.0));
    double strength = 1.0;
    if (getFloat(a, AI_MATKEY_SHININESS_STRENGTH, strength))
        ks = glm::min(ks * std::clamp(strength, 0.0, kMaxColor), Rgb(kMaxColor));
    m.diffuse = Rgb(1.0);
    m.diffuseColor = kd;
    for (int c = 0; c < 3; ++c)
        m.ambient[c] = kd[c] > 0.0 ? std::min(ka[c] / kd[c], kMaxColor) : 0.0;
    m.specular = Rgb(1.0);
    m.specularColor = ks;
    double n = 10.0;  // the MTL reader's default Ns
    getFloat(a, AI_MATKEY_SHININESS, n);
    m.shininess = Rgb(std::clamp(n, 0.0, kMaxShininess));
}

}  // namespace

std::vector<std::shared_ptr<const Texture>> colourImages(const aiScene& scene,
                                                         const std::string& file,
                                                         std::vector<Warning>& warnings) {
    std::vector<std::shared_ptr<const Texture>> images(scene.mNumTextures);
    for (unsigned m = 0; m < scene.mNumMaterials; ++m) {
        const int i = colourTextureOf(*scene.mMaterials[m], scene).embedded;
        if (i < 0 || images[static_cast<std::size_t>(i)]) continue;
        try {
            images[static_cast<std::size_t>(i)] =
                embeddedImage(*scene.mTextures[i], static_cast<unsigned>(i), file);
        } catch (const Error& e) {
            warnings.push_back({SourceLocation{file, 0, 0},
                                fmt::format("image {} of the file cannot be read ({}); "
                                            "its materials are drawn without it",
                                            i, e.message())});
        }
    }
    return images;
}

std::string nameOfMaterial(const aiMaterial& m, unsigned index) {
    aiString name;
    if (m.Get(AI_MATKEY_NAME, name) == AI_SUCCESS && name.length > 0) return name.C_Str();
    return fmt::format("material-{}", index);
}

ObjMaterial assimpMaterial(const aiMaterial& a, const aiScene& scene,
                           const std::vector<std::shared_ptr<const Texture>>& images,
                           const std::string& name, const std::string& folder,
                           std::vector<Warning>& warnings) {
    ObjMaterial out;
    out.name = name;
    out.where = {name, 0, 0};
    Material& m = out.material;
    double ignored = 0.0;
    const bool pbr = getFloat(a, AI_MATKEY_METALLIC_FACTOR, ignored);
    if (pbr)
        metallicRoughness(a, m);
    else
        phongStyle(a, m);
    Rgb ke(0.0);
    if (getColor(a, AI_MATKEY_COLOR_EMISSIVE, ke)) m.emission = glm::max(ke, Rgb(0.0));
    double opacity = 1.0;
    if (getFloat(a, AI_MATKEY_OPACITY, opacity)) m.opacity = std::clamp(opacity, 0.0, 1.0);
    double ior = 0.0;
    if (getFloat(a, AI_MATKEY_REFRACTI, ior) && ior > 0.0) m.ior = std::min(ior, 100.0);
    int shading = 0;
    if (a.Get(AI_MATKEY_SHADING_MODEL, shading) == AI_SUCCESS &&
        (shading == aiShadingMode_NoShading)) {
        // Unlit (glTF's KHR_materials_unlit, "no shading"): the colour as it is.
        m.emission = m.diffuseColor;
        m.ambient = m.diffuse = m.specular = Rgb(0.0);
    }
    // The colour texture: glTF's base colour, else the diffuse one; multiplies kd·Od (and
    // ka·Od, as MTL's map_Kd without map_Ka).
    const TextureFile color = colourTextureOf(a, scene);
    if (color.embedded >= 0) {
        out.maps.diffuse.texture = images[static_cast<std::size_t>(color.embedded)];
        if (out.maps.diffuse.texture) out.mapPaths[1] = out.maps.diffuse.texture->path;
    } else if (!color.path.empty()) {
        const std::string path = resolveFilePath(folder, color.path);
        try {
            out.maps.diffuse.texture = loadTexture(path);
            out.mapPaths[1] = path;
        } catch (const Error& e) {
            warnings.push_back({SourceLocation{name, 0, 0},
                                fmt::format("material '{}': the texture '{}' cannot be read "
                                            "({}); ignored",
                                            out.name, path, e.message())});
        }
    }
    return out;
}

ObjMaterial vertexColorMaterial(const std::string& file) {
    ObjMaterial out;
    out.name = "vertex-colors";
    out.where = {file, 0, 0};
    out.material.ambient = Rgb(1.0);
    out.material.diffuse = Rgb(0.72);
    out.material.specular = Rgb(0.25);
    out.material.shininess = Rgb(40.0);
    return out;
}

}  // namespace illum::assimp_io
