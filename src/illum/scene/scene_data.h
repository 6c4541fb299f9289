#pragma once

// Scene internals shared by the scene and render modules: Embree handles and flat arrays
// indexed by Embree's geometry and primitive ids. Not part of the public API.

#include <embree3/rtcore.h>

#include <utility>
#include <vector>

#include "illum/scene/scene_description.h"

namespace illum::detail {

/// Spheres as Embree user geometry: float copies for the intersection callback, doubles for
/// shading.
struct SphereSet {
    std::vector<float> centerX, centerY, centerZ, radius;
    std::vector<Vec3> center;
    std::vector<double> radiusD;
    std::vector<int> material;
    std::vector<int> object;  ///< index into SceneDescription::objects
};

/// Infinite planes as user geometry with large finite bounds.
struct PlaneSet {
    std::vector<Vec3> point;
    std::vector<Vec3> normal;
    std::vector<int> material;
    std::vector<int> object;
    float extent = 1e6f;  ///< half-size of the bounding cube Embree sees
};

/// Flat-shaded triangles (boxes): one Embree triangle mesh.
struct TriangleSet {
    std::vector<float> vertices;  ///< x, y, z per vertex
    std::vector<unsigned> indices;
    std::vector<Vec3> faceNormal;  ///< unit, per triangle
    std::vector<int> material;     ///< per triangle
    std::vector<int> object;       ///< per triangle
};

enum class GeometryKind { spheres, planes, triangles };

struct SceneData {
    SceneDescription description;
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    SphereSet spheres;
    PlaneSet planes;
    TriangleSet triangles;
    std::vector<GeometryKind> kindOfGeometry;  ///< indexed by Embree geomID
    /// A bounding sphere (centre, radius) per finite object, for screen-space culling.
    std::vector<std::pair<Vec3, double>> bounds;
    bool unbounded = false;  ///< an infinite plane: every pixel may hit something
    double scale = 1.0;      ///< size of the finite part of the scene, for ray offsets

    SceneData() = default;
    SceneData(const SceneData&) = delete;
    SceneData& operator=(const SceneData&) = delete;
    ~SceneData();
};

}  // namespace illum::detail
