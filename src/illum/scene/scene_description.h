#pragma once

// A scene as plain data: what the loaders produce and `buildScene` consumes. Values are
// already range-checked by the loader; each object keeps its source position for the errors
// that only building can find.

#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "illum/shading/depth_cue.h"
#include "illum/shading/terms.h"
#include "illum/util/error.h"

namespace illum {

struct CameraDescription {
    bool orthographic = false;
    Vec3 eye{0.0, 0.0, 20.0};
    Vec3 lookAt{0.0};
    Vec3 up{0.0, 1.0, 0.0};
    double fovY = 23.14;  ///< degrees, in (0, 180), perspective
    double height = 8.0;  ///< the view's height, orthographic
};

enum class ObjectType { sphere, plane, box };

struct ObjectDescription {
    ObjectType type = ObjectType::sphere;
    int material = 0;  ///< index into SceneDescription::materials
    Vec3 center{0.0};  ///< sphere
    double radius = 1.0;
    Vec3 point{0.0};  ///< plane: a point on it and its normal (unit)
    Vec3 normal{0.0, 1.0, 0.0};
    Vec3 min{-1.0};  ///< box corners, before the transform
    Vec3 max{1.0};
    glm::dmat4 transform{1.0};  ///< box: object to world
    SourceLocation where;
};

enum class Encoding { srgb, linear };

struct OutputSettings {
    int width = 1920;
    int height = 1080;
    int samples = 1;  ///< per pixel, a square k×k
    Encoding encoding = Encoding::srgb;
};

struct SceneDescription {
    std::string name;  ///< the scene file's stem, for default output names
    CameraDescription camera;
    Rgb ambient{1.0};     ///< Ia
    Rgb background{0.0};  ///< where rays hit nothing (depth cueing replaces it by Idc)
    std::vector<Light> lights;
    std::vector<std::string> materialNames;
    std::vector<Material> materials;
    std::vector<ObjectDescription> objects;
    ModelOptions model;
    bool infiniteViewer = false;  ///< V = −camera forward everywhere
    bool shadows = false;
    int maxDepth = 5;  ///< the deepest reflected or refracted ray (model.max_depth)
    double ior = 1.0;  ///< ηi of the outside medium (air)
    std::optional<DepthCue> depthCue;
    OutputSettings output;
};

}  // namespace illum
