// SPDX-License-Identifier: Apache-2.0
// The import through assimp (assimp_parts.h, importAll): assimp's validation on, and the
// scene's meshes flattened into one TriangleMesh (points and line segments kept), its
// materials from assimp_materials.cpp.

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <new>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "illum/io/assimp_parts.h"

namespace illum::assimp_io {

namespace {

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

void configure(Assimp::Importer& importer) {
    // Cameras, lights, animations and bones are not used: dropped before validation.
    importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_CAMERAS | aiComponent_LIGHTS |
                                                            aiComponent_ANIMATIONS |
                                                            aiComponent_BONEWEIGHTS);
}

}  // namespace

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

}  // namespace illum::assimp_io
