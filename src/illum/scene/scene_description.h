// SPDX-License-Identifier: Apache-2.0
#pragma once

// A scene as plain data: what the loaders produce and `buildScene` consumes. Values are
// already range-checked by the loader; each object keeps its source position for the errors
// that only building can find.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "illum/image/srgb.h"
#include "illum/scene/mesh.h"
#include "illum/scene/texture.h"
#include "illum/shading/depth_cue.h"
#include "illum/shading/terms.h"
#include "illum/util/enum_names.h"
#include "illum/util/error.h"

namespace illum {

/// A camera's projection, as files and the viewer name it (CameraDescription::orthographic).
enum class Projection { perspective, orthographic };
template <>
struct EnumNames<Projection> {
    static constexpr std::array<EnumName<Projection>, 2> kTable = {
        {{Projection::perspective, "perspective"}, {Projection::orthographic, "orthographic"}}};
};

/// The viewer of the model: at the eye, or infinitely far (SceneDescription::infiniteViewer).
enum class ViewerKind { local, infinite };
template <>
struct EnumNames<ViewerKind> {
    static constexpr std::array<EnumName<ViewerKind>, 2> kTable = {
        {{ViewerKind::local, "local"}, {ViewerKind::infinite, "infinite"}}};
};

struct CameraDescription {
    bool orthographic = false;
    Vec3 eye{0.0, 0.0, 20.0};
    Vec3 lookAt{0.0};
    Vec3 up{0.0, 1.0, 0.0};
    double fovY = 23.14;  ///< degrees, in (0, 180), perspective
    double height = 8.0;  ///< the view's height, orthographic
};

enum class ObjectType { sphere, plane, box, mesh };

template <>
struct EnumNames<ObjectType> {
    static constexpr std::array<EnumName<ObjectType>, 4> kTable = {{{ObjectType::sphere, "sphere"},
                                                                    {ObjectType::plane, "plane"},
                                                                    {ObjectType::box, "box"},
                                                                    {ObjectType::mesh, "mesh"}}};
};

/// A mesh's points and lines without point_radius: this fraction of the diagonal of its
/// world-space bounding box (1/200).
constexpr double kDefaultPointRadius = 0.005;

struct ObjectDescription {
    ObjectType type = ObjectType::sphere;
    int material = 0;  ///< index into SceneDescription::materials
    Vec3 center{0.0};  ///< sphere
    double radius = 1.0;
    Vec3 point{0.0};  ///< plane: a point on it and its normal (unit)
    Vec3 normal{0.0, 1.0, 0.0};
    Vec3 min{-1.0};  ///< box corners, before the transform
    Vec3 max{1.0};
    glm::dmat4 transform{1.0};  ///< box and mesh: object to world
    /// mesh (a file, inline, or a procedural shape): its triangles before the transform.
    std::shared_ptr<const TriangleMesh> mesh;
    /// mesh: the scene material of each of the mesh's groups (TriangleMesh::groups).
    std::vector<int> groupMaterials;
    std::optional<ShadingMode> shading;  ///< mesh: its own mode, else model.shading
    /// mesh: the radius of its points' spheres and its lines' tubes, in world units; 0: the
    /// default, kDefaultPointRadius of its bounding box's diagonal (docs/scene-format.md).
    double pointRadius = 0.0;
    /// Some of its values change over time (an animated scene, docs/animation.md): a mesh is
    /// then built as an Embree instance of its own object-space BVH, so that a frame that
    /// changes only its transform rebuilds the top level and not the mesh.
    bool dynamic = false;
    SourceLocation where;
};

struct OutputSettings {
    int width = 1920;
    int height = 1080;
    int samples = 1;  ///< per pixel, a square k×k (adaptive: at the pixels refined)
    Encoding encoding = Encoding::srgb;
    /// Adaptive anti-aliasing: one sample per pixel, then samples (k×k; 3×3 where samples is 1,
    /// in two stages: the corner strata, the others where those differ) at the pixels whose 8
    /// neighbours differ from them in colour or in what they hit.
    bool adaptive = false;
    /// The colour difference that refines, in 8-bit sRGB codes (any channel, greater than):
    /// lower thresholds refine mostly gradients of a few codes (glass, mirrors, textures), for
    /// little less error at much more time; chosen by measurement (bench/).
    int adaptiveThreshold = 16;
};

struct SceneDescription {
    std::string name;  ///< the scene file's stem, for default output names
    CameraDescription camera;
    Rgb ambient{1.0};     ///< Ia
    Rgb background{0.0};  ///< where rays hit nothing (depth cueing replaces it by Idc)
    std::vector<Light> lights;
    std::vector<std::string> materialNames;
    std::vector<Material> materials;
    std::vector<MaterialMaps> materialMaps;  ///< one per material (most have none)
    std::vector<ObjectDescription> objects;
    ModelOptions model;
    ShadingMode shading = ShadingMode::phong;  ///< model.shading, for meshes
    bool infiniteViewer = false;               ///< V = −camera forward everywhere
    bool shadows = false;
    int maxDepth = 5;  ///< the deepest reflected or refracted ray (model.max_depth)
    double ior = 1.0;  ///< ηi of the outside medium (air)
    std::optional<DepthCue> depthCue;
    OutputSettings output;
    /// What loading approximated or ignored (OBJ/MTL), for the command to print.
    std::vector<Warning> warnings;

    /// Appends a material; returns its index.
    int addMaterial(std::string materialName, const Material& material, MaterialMaps maps = {}) {
        materialNames.push_back(std::move(materialName));
        materials.push_back(material);
        materialMaps.push_back(std::move(maps));
        return static_cast<int>(materials.size()) - 1;
    }
};

}  // namespace illum
