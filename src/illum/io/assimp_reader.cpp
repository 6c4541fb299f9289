// SPDX-License-Identifier: Apache-2.0
// Models through assimp (model_reader.h): the import with assimp's validation on, its
// meshes flattened into one TriangleMesh (points and line segments kept), and its materials
// mapped onto the lecture's model by the rules of docs/formats.md, "Materials".

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <new>
#include <regex>
#include <set>
#include <sstream>
#include <string_view>

#include <fmt/format.h>

#include "illum/io/file_cache.h"
#include "illum/io/load_limits.h"
#include "illum/io/model_reader.h"
#include "illum/io/model_transfer.h"
#include "illum/util/child_process.h"
#include "illum/util/file_text.h"
#include "illum/util/huge_pages.h"

namespace illum {

namespace {

constexpr std::array<const char*, 8> kAssimpExtensions = {"gltf", "glb", "ply", "stl",
                                                          "dae",  "fbx", "3ds", "off"};

std::string modelExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    if (!ext.empty()) ext.erase(0, 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// The import's steps: validation first (a malformed scene is an error, never a crash
// later), triangles from polygons (points and lines stay); then the node hierarchy applied
// to the vertices (world-space meshes), unless it places each mesh once as it is. Then, only for
// meshes whose every face corner is a vertex of its own (STL, and assimp's Collada, FBX and 3DS
// readers, write them so, which would make every edge a crease), identical vertices joined: the
// step is costly on big meshes, and for nothing where the file shares its vertices (glTF, PLY,
// OFF; measured in bench/).
constexpr unsigned kImportFlags =
    aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_FindInvalidData;

// Whether the (validated) scene's nodes place every mesh once, untransformed: then
// aiProcess_PreTransformVertices, run after the others, would only copy the vertices.
bool placedAsTheyAre(const aiScene& scene) {
    std::vector<int> uses(scene.mNumMeshes, 0);
    bool identity = true;
    const std::function<void(const aiNode&)> walk = [&](const aiNode& node) {
        identity = identity && node.mTransformation.IsIdentity();
        for (unsigned i = 0; i < node.mNumMeshes; ++i)
            if (node.mMeshes[i] < scene.mNumMeshes) ++uses[node.mMeshes[i]];
        for (unsigned i = 0; i < node.mNumChildren; ++i) walk(*node.mChildren[i]);
    };
    if (!scene.mRootNode) return false;
    walk(*scene.mRootNode);
    return identity && std::all_of(uses.begin(), uses.end(), [](int n) { return n == 1; });
}

// Whether a (validated) mesh of the scene has a vertex for each corner of its faces.
bool cornersApart(const aiScene& scene) {
    for (unsigned i = 0; i < scene.mNumMeshes; ++i) {
        const aiMesh& mesh = *scene.mMeshes[i];
        if (mesh.mNumFaces < 2) continue;
        std::uint64_t corners = 0;
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) corners += mesh.mFaces[f].mNumIndices;
        if (corners == mesh.mNumVertices) return true;
    }
    return false;
}

// Where assimp's message names a line ("... line 12 ..."), that line.
int lineIn(const std::string& message) {
    static const std::regex kLine(R"(\bline[: ]+([0-9]{1,9})\b)", std::regex::icase);
    std::smatch m;
    if (!std::regex_search(message, m, kLine)) return 0;
    return std::stoi(m[1].str());
}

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

// The model's images that some material's colour comes from, decoded, by the file's index
// (null for the others: ObjModel::embeddedTextures). An image that cannot be decoded, or
// would take more memory than the limit, is a warning: its materials go without it.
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

// `images`: the model's own, decoded (colourImages).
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

// The generated scene's default material with Od = 1, for a model whose only colours are
// its vertices' (docs/formats.md, "Vertex colours").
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

void appendVertex(const aiVector3D& v, std::vector<float>& out) {
    out.push_back(v.x);
    out.push_back(v.y);
    out.push_back(v.z);
}

// `placeholders`: the format has no materials (PLY, STL, OFF), so that assimp's are its
// placeholders (unnamed, or named AI_DEFAULT_MATERIAL_NAME), whatever their names;
// `placeholder`: the index of the one material that is assimp's own (-1: none). glTF's reader
// adds, last and unnamed, the glTF default material (white metal, roughness 1: every lit
// point the same white under the table) for primitives without a material: they get the
// scene's default material, as a PLY's faces do.
ObjModel modelOf(const aiScene& scene, const std::string& name, const std::string& folder,
                 bool placeholders, int placeholder) {
    ObjModel model;
    model.embeddedTextures = colourImages(scene, name, model.warnings);
    TriangleMesh& mesh = model.mesh;
    // The groups: one per material the meshes use (assimp's placeholder material: the
    // scene's default, group ""), in first-use order.
    mesh.groups.clear();
    mesh.groupLines.clear();
    std::map<unsigned, std::uint32_t> groupOfMaterial;
    std::set<std::string> names;
    bool allNormals = true, anyUvs = false, anyColors = false;
    std::size_t vertexTotal = 0;
    for (unsigned i = 0; i < scene.mNumMeshes; ++i) {
        const aiMesh& am = *scene.mMeshes[i];
        allNormals = allNormals && am.HasNormals();
        anyUvs = anyUvs || am.HasTextureCoords(0);
        anyColors = anyColors || am.HasVertexColors(0);
        vertexTotal += am.mNumVertices;
    }
    mesh.positions.reserve(3 * vertexTotal);
    bool anyTriangle = false;
    for (unsigned i = 0; i < scene.mNumMeshes; ++i) {
        const aiMesh& am = *scene.mMeshes[i];
        const unsigned materialIndex = am.mMaterialIndex;
        auto [it, added] =
            groupOfMaterial.try_emplace(materialIndex, static_cast<std::uint32_t>(0));
        if (added) {
            it->second = static_cast<std::uint32_t>(mesh.groups.size());
            std::string group;
            const aiMaterial* am2 =
                materialIndex < scene.mNumMaterials ? scene.mMaterials[materialIndex] : nullptr;
            const std::string materialName =
                am2 ? nameOfMaterial(*am2, materialIndex) : std::string(AI_DEFAULT_MATERIAL_NAME);
            if (placeholders || materialName == AI_DEFAULT_MATERIAL_NAME || !am2 ||
                static_cast<int>(materialIndex) == placeholder) {
                group = am.HasVertexColors(0) ? "vertex-colors" : "";
                if (!group.empty() && names.insert(group).second)
                    model.materials.push_back(vertexColorMaterial(name));
            } else {
                group = materialName;
                for (int k = 2; !names.insert(group).second; ++k)
                    group = fmt::format("{}#{}", materialName, k);
                model.materials.push_back(assimpMaterial(*am2, scene, model.embeddedTextures, group,
                                                         folder, model.warnings));
                model.materials.back().where = {name, 0, 0};
            }
            mesh.groups.push_back(group);
            mesh.groupLines.push_back(0);
        }
        const std::uint32_t group = it->second;
        const auto base = static_cast<std::uint32_t>(mesh.positions.size() / 3);
        for (unsigned v = 0; v < am.mNumVertices; ++v) {
            appendVertex(am.mVertices[v], mesh.positions);
            if (allNormals) appendVertex(am.mNormals[v], mesh.normals);
            if (anyUvs) {
                const bool has = am.HasTextureCoords(0);
                mesh.uvs.push_back(has ? am.mTextureCoords[0][v].x : 0.0f);
                mesh.uvs.push_back(has ? am.mTextureCoords[0][v].y : 0.0f);
            }
            if (anyColors) {
                const aiColor4D c =
                    am.HasVertexColors(0) ? am.mColors[0][v] : aiColor4D(1.0f, 1.0f, 1.0f, 1.0f);
                for (const float x : {c.r, c.g, c.b})
                    mesh.colors.push_back(std::isfinite(x) ? std::max(x, 0.0f) : 0.0f);
            }
        }
        for (unsigned f = 0; f < am.mNumFaces; ++f) {
            const aiFace& face = am.mFaces[f];
            switch (face.mNumIndices) {
                case 1:
                    mesh.points.push_back(base + face.mIndices[0]);
                    mesh.pointGroup.push_back(group);
                    break;
                case 2:
                    mesh.segments.push_back(base + face.mIndices[0]);
                    mesh.segments.push_back(base + face.mIndices[1]);
                    mesh.segmentGroup.push_back(group);
                    break;
                case 3:
                    for (int k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
                    mesh.faceGroup.push_back(group);
                    anyTriangle = true;
                    break;
                default:
                    break;  // aiProcess_Triangulate leaves none
            }
        }
    }
    (void)anyTriangle;
    if (mesh.groups.empty()) {
        mesh.groups.emplace_back();
        mesh.groupLines.push_back(0);
    }
    // One group: no per-primitive groups needed.
    if (mesh.groups.size() == 1) {
        mesh.faceGroup.clear();
        mesh.pointGroup.clear();
        mesh.segmentGroup.clear();
    }
    // Normals: unit length; a zero or non-finite one drops them all (computed instead).
    for (std::size_t v = 0; v < mesh.normals.size(); v += 3) {
        float* n = &mesh.normals[v];
        const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (!(length > 0.0f) || !std::isfinite(length)) {
            model.warnings.push_back(
                {SourceLocation{name, 0, 0},
                 "some normals are zero or not finite: all normals are computed instead"});
            mesh.normals.clear();
            break;
        }
        for (int k = 0; k < 3; ++k) n[k] /= length;
    }
    removeDegenerate(mesh);
    if (mesh.skippedDegenerate > 0)
        model.warnings.push_back(
            {SourceLocation{name, 0, 0},
             fmt::format("{} degenerate triangles (zero area) skipped", mesh.skippedDegenerate)});
    // Coordinates as a scene file bounds its numbers: finite and within ±10¹⁵ (beyond, the
    // model's size and the rays' offsets overflow).
    constexpr float kMaxCoordinate = 1e15f;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        if (!(std::abs(mesh.positions[i]) <= kMaxCoordinate))
            throw Error(SourceLocation{name, 0, 0},
                        fmt::format("vertex {} is not finite or beyond ±1e15", i / 3 + 1));
    if (!mesh.drawsAnything())
        throw Error(SourceLocation{name, 0, 0}, "the model has no faces, points or lines");
    return model;
}

// A mesh of vertices without faces (a PLY point cloud, which assimp 5.2 reads so and its
// validation then rejects) gets a point per vertex. Runs before validation: it reads only
// the counts and pointers it checks.
void pointCloudFaces(const aiScene& scene) {
    if (!scene.mMeshes) return;
    for (unsigned i = 0; i < scene.mNumMeshes; ++i) {
        aiMesh* mesh = scene.mMeshes[i];
        if (!mesh || mesh->mNumFaces != 0 || mesh->mFaces || mesh->mNumVertices == 0 ||
            !mesh->mVertices)
            continue;
        mesh->mFaces = new aiFace[mesh->mNumVertices];
        mesh->mNumFaces = mesh->mNumVertices;
        for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
            mesh->mFaces[v].mNumIndices = 1;
            mesh->mFaces[v].mIndices = new unsigned[1]{v};
        }
        mesh->mPrimitiveTypes = aiPrimitiveType_POINT;
    }
}

// The post-processing steps on what the reader imported (assimp's own validation first).
const aiScene* postProcess(Assimp::Importer& importer, const aiScene* scene) {
    if (!scene) return nullptr;
    pointCloudFaces(*scene);
    scene = importer.ApplyPostProcessing(kImportFlags | aiProcess_RemoveComponent);
    if (scene && !placedAsTheyAre(*scene))
        scene = importer.ApplyPostProcessing(aiProcess_PreTransformVertices);
    if (scene && cornersApart(*scene))
        scene = importer.ApplyPostProcessing(aiProcess_JoinIdenticalVertices);
    return scene;
}

ObjModel importWith(Assimp::Importer& importer, const aiScene* scene, const std::string& name,
                    const std::string& folder, const std::string& ext) {
    if (!scene) {
        const std::string message = importer.GetErrorString();
        throw Error(SourceLocation{name, lineIn(message), 0},
                    fmt::format("cannot import the model: {}",
                                message.empty() ? "assimp gave no reason" : message));
    }
    if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
        throw Error(SourceLocation{name, 0, 0}, "cannot import the model: it is incomplete");
    int placeholder = -1;
    if ((ext == "gltf" || ext == "glb") && scene->mNumMaterials > 0) {
        aiString last;
        const aiMaterial& m = *scene->mMaterials[scene->mNumMaterials - 1];
        if (m.Get(AI_MATKEY_NAME, last) != AI_SUCCESS || last.length == 0)
            placeholder = static_cast<int>(scene->mNumMaterials) - 1;
    }
    return modelOf(*scene, name, folder, ext == "ply" || ext == "stl" || ext == "off", placeholder);
}

// PLY and OFF headers declare their element counts, which assimp's readers loop over (and
// allocate for) before they find the file shorter: a count beyond what the rest of the file
// could hold (one byte an element at the least) is an error at its line, before assimp runs.
// `head` is the file's start (its header), `size` the whole file's size.
void checkDeclaredCounts(std::string_view head, std::uint64_t size, const std::string& ext,
                         const std::string& name) {
    std::uint64_t declared = 0;  // elements (PLY), vertices + faces (OFF)
    std::uint64_t largest = 0;
    constexpr std::uint64_t kMaxCount = std::numeric_limits<std::uint64_t>::max();
    const auto add = [](std::uint64_t a, std::uint64_t b) {
        return b > kMaxCount - a ? kMaxCount : a + b;
    };
    // Binary PLY: each element's properties' smallest size (a list: its count's), so that
    // the bytes needed are Σ count × size; ASCII and OFF: a byte an element.
    bool binary = false;
    std::vector<std::pair<std::uint64_t, std::uint64_t>> elements;  // (count, bytes each)
    const auto sizeOf = [](const std::string& type) -> std::uint64_t {
        if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
        if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
        if (type == "double" || type == "float64") return 8;
        return 4;  // int, uint, float and their sized names
    };
    int declaredLine = 0;
    std::uint64_t headerEnd = 0;  // the offset after the header's last line
    bool sawOff = false;
    std::vector<std::uint64_t> offCounts;
    std::size_t at = 0;
    for (int line = 1; at < head.size() && headerEnd == 0; ++line) {
        const std::size_t end = std::min(head.find('\n', at), head.size());
        std::istringstream words{std::string(head.substr(at, end - at))};
        at = end + 1;
        std::string first;
        if (!(words >> first) || first[0] == '#') continue;
        if (ext == "ply") {
            std::string kind;
            std::uint64_t count = 0;
            if (first == "end_header") headerEnd = std::min(at, head.size());
            if (first == "format" && words >> kind) binary = kind.rfind("binary", 0) == 0;
            if (first == "property" && !elements.empty() && words >> kind) {
                std::string countType;
                elements.back().second +=
                    sizeOf(kind == "list" && words >> countType ? countType : kind);
            }
            if (first == "element" && words >> kind >> count) {
                elements.emplace_back(count, 0);
                declared = add(declared, count);
                if (count >= largest) {  // the error names the largest count's line
                    largest = count;
                    declaredLine = line;
                }
            }
            continue;
        }
        // OFF: "[ST][C][N][4][n]OFF", then "vertices faces edges" on that line or the next
        // ones (assimp reads them across line ends too).
        if (!sawOff) {
            if (first.find("OFF") == std::string::npos) return;  // assimp will say
            sawOff = true;
            if (!(words >> first)) continue;
        }
        do {
            std::istringstream number(first);
            std::uint64_t n = 0;
            if (!(number >> n)) return;
            offCounts.push_back(n);
            if (offCounts.size() == 1) declaredLine = line;
        } while (offCounts.size() < 2 && words >> first);
        if (offCounts.size() == 2) {
            declared = add(offCounts[0], offCounts[1]);
            headerEnd = std::min(at, head.size());
        }
    }
    // assimp 5.2's PLY reader runs past the end of a header without end_header (a crash
    // fuzz_model found: fuzz/README.md, "Findings").
    if (ext == "ply" && headerEnd == 0)
        throw Error(SourceLocation{name, 0, 0},
                    "the PLY header has no end_header line (in its first 64 KiB)");
    if (declaredLine == 0 || headerEnd == 0 || headerEnd > size) return;
    const std::uint64_t left = size - headerEnd;
    std::uint64_t needed = declared;
    if (binary) {
        needed = 0;
        for (const auto& [count, bytes] : elements) {
            const std::uint64_t each = std::max<std::uint64_t>(bytes, 1);
            needed = add(needed, count > kMaxCount / each ? kMaxCount : count * each);
        }
    }
    if (needed > left)
        throw Error(SourceLocation{name, declaredLine, 0},
                    fmt::format("the header declares {} elements, at least {} bytes, but {} "
                                "follow it",
                                declared, needed, left));
}

void configure(Assimp::Importer& importer) {
    // Cameras, lights, animations and bones are not used: dropped before validation.
    importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_CAMERAS | aiComponent_LIGHTS |
                                                            aiComponent_ANIMATIONS |
                                                            aiComponent_BONEWEIGHTS);
}

// assimp 5.2's readers crash on some malformed files (fuzz/findings/: OFF face lines, a
// Collada file, a .glb), and one corrupted the heap of the process it ran in without
// crashing (a PLY file: an ASan check failed later, in memory assimp had written over). Such
// a file must get an error, never a crash or a corrupted illum. So assimp runs only in a child
// process (fork: the file's bytes as they are, nothing copied), which imports, makes the
// ObjModel (materials, the file's own images decoded) and sends it back through a pipe
// (model_transfer.h), or its error, and exits. illum checks what comes back as untrusted
// input; a child that dies, or sends something else, is "assimp's reader crashed on it". The
// wait also stops on Ctrl-C (the limits' cancel flag), which assimp itself never checks, and
// after 5 s and 1 s a MiB of the file (a Collada file found by the fuzzer kept assimp's XML
// reader busy for minutes; far more than a sound file's import needs). Where no child can be
// had (fork or pipe failing), the model is read here.
constexpr int kChildSent = 0;
constexpr int kChildFailed = 86;
// The child's heap, grown at once (address space: only what assimp touches is memory).
constexpr std::size_t kChildHeap = std::size_t{1} << 30;

// In the child: a sanitizer's report or a crash ends it (the parent says so), not as a
// finding of the fuzzer the parent may be (its handlers, inherited, would write the input).
// NOLINTNEXTLINE(bugprone-reserved-identifier,readability-identifier-naming): the runtime's
extern "C" __attribute__((weak)) void __sanitizer_set_death_callback(void (*callback)());

void quietChild() {
    if (&__sanitizer_set_death_callback != nullptr) __sanitizer_set_death_callback(nullptr);
    for (const int s : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL}) std::signal(s, SIG_DFL);
    // Quiet, unless ILLUM_IMPORT_CHILD_STDERR is set: what assimp (or a sanitizer's report)
    // would print here.
    if (std::getenv("ILLUM_IMPORT_CHILD_STDERR")) return;
    const int quiet = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (quiet >= 0) {
        ::dup2(quiet, 1);
        ::dup2(quiet, 2);
    }
}

// In the child: the import, its model or its error sent through `out`, and the end of the
// process.
[[noreturn]] void importAndSend(const std::function<ObjModel()>& read, const std::string& name,
                                int out) {
    quietChild();
    std::string message;
    try {
        // assimp's many small blocks from a heap on huge pages, where fresh ones pay
        // (util/huge_pages.h); elsewhere none asked for, the child's memory being fresh.
        if (freshHugePagesPay())
            growHeapOnHugePages(kChildHeap);
        else
            stopAskingForHugePages();
        message = packModel(read());
    } catch (const Error& e) {
        message = packError(e);
    } catch (const std::bad_alloc&) {
        message =
            packError(Error(SourceLocation{name, 0, 0}, "cannot import the model: out of memory"));
    } catch (...) {
        ::_exit(kChildFailed);
    }
    ::_exit(writeAll(out, message.data(), message.size()) ? kChildSent : kChildFailed);
}

ObjModel importInChild(const std::function<ObjModel()>& read, const std::string& name,
                       std::uint64_t bytes) {
    std::optional<Pipe> pipe = makePipe();
    if (!pipe) return read();
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) {
        pipe.reset();
        return read();
    }
    if (pid == 0) {
        pipe->read.reset();
        importAndSend(read, name, pipe->write.get());
    }
    pipe->write.reset();
    const double seconds = 5.0 + static_cast<double>(bytes) / (1024.0 * 1024.0);
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(seconds));
    std::string received;
    const ReadEnd end = readToEnd(pipe->read.get(), received, deadline, loadLimits().cancel);
    if (end != ReadEnd::ended) {
        ::kill(pid, SIGKILL);
        waitForExit(pid);
        if (end == ReadEnd::cancelled) throw LoadInterrupted(name);
        throw Error(SourceLocation{name, 0, 0},
                    fmt::format("cannot import the model: assimp's reader took more than "
                                "{:.0f} s on it (stopped)",
                                seconds));
    }
    pipe.reset();
    // A child that cannot be waited for (reaped already, where SIGCHLD is ignored) is taken at
    // its message, which unpackModel checks.
    const int status = waitForExit(pid).value_or(0);
    // Anything but the child's own end with the whole message is a crash: a signal, or a
    // sanitizer's exit (ASan exits 1 on a report unless told to abort). The signal is left out
    // of the message: a sanitizer's build dies of SIGABRT where a release dies of SIGSEGV.
    if (!WIFEXITED(status) || WEXITSTATUS(status) != kChildSent)
        throw Error(SourceLocation{name, 0, 0},
                    "cannot import the model: assimp's reader crashed on it");
    return unpackModel(received, name);
}

// One import, all of it (in the child): the reader, the post-processing and the model.
ObjModel importAll(const std::function<const aiScene*(Assimp::Importer&)>& readScene,
                   const std::string& name, const std::string& folder, const std::string& ext) {
    Assimp::Importer importer;
    configure(importer);
    try {
        const aiScene* scene = postProcess(importer, readScene(importer));
        return importWith(importer, scene, name, folder, ext);
    } catch (const std::bad_alloc&) {
        throw Error(SourceLocation{name, 0, 0}, "cannot import the model: out of memory");
    }
}

}  // namespace

const char* assimpExtensions() { return ".gltf, .glb, .ply, .stl, .dae, .fbx, .3ds, .off"; }

bool isAssimpPath(const std::string& path) {
    const std::string ext = modelExtension(path);
    return std::find_if(kAssimpExtensions.begin(), kAssimpExtensions.end(),
                        [&](const char* e) { return ext == e; }) != kAssimpExtensions.end();
}

bool isModelPath(const std::string& path) {
    return modelExtension(path) == "obj" || isAssimpPath(path);
}

ObjModel readAssimpFile(const std::string& path) {
    if (!std::filesystem::is_regular_file(path))
        throw Error(SourceLocation{path, 0, 0}, "cannot open the model file");
    const std::string ext = modelExtension(path);
    if (ext == "ply" || ext == "off") {
        std::ifstream in(path, std::ios::binary);
        std::string head(1 << 16, '\0');
        in.read(head.data(), static_cast<std::streamsize>(head.size()));
        head.resize(static_cast<std::size_t>(in.gcount()));
        checkDeclaredCounts(head, std::filesystem::file_size(path), ext, path);
    }
    // Before reading: the memory its size implies (a rough 4 bytes a byte: assimp's scene and
    // illum's mesh side by side; a .gltf's buffers are files of their own, not counted).
    const std::uint64_t bytes = std::filesystem::file_size(path);
    checkLoadMemory(loadLimits(), path, bytes, bytes * 4);
    const std::string folder = std::filesystem::path(path).parent_path().string();
    return importInChild(
        [&] {
            return importAll([&](Assimp::Importer& i) { return i.ReadFile(path, 0); }, path, folder,
                             ext);
        },
        path, bytes);
}

ObjModel readAssimpMemory(const void* data, std::size_t size, const std::string& extension,
                          const std::string& name, const std::string& folder) {
    if (extension == "ply" || extension == "off")
        checkDeclaredCounts(
            std::string_view(static_cast<const char*>(data), std::min<std::size_t>(size, 1 << 16)),
            size, extension, name);
    return importInChild(
        [&] {
            return importAll(
                [&](Assimp::Importer& i) {
                    return i.ReadFileFromMemory(data, size, 0, extension.c_str());
                },
                name, folder, extension);
        },
        name, size);
}

std::shared_ptr<const ObjModel> loadModelCached(const std::string& path) {
    checkFileAccess(loadLimits(), path);
    if (!isAssimpPath(path)) return loadObjCached(path);
    return cachedLoad<ObjModel>(
        path, [&] { return std::make_shared<const ObjModel>(readAssimpFile(path)); });
}

}  // namespace illum
