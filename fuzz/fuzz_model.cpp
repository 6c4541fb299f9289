// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: any bytes as a model file read through assimp (glTF, GLB, PLY, STL,
// Collada, FBX, 3DS, OFF), then the scene a model makes (its materials, points and lines)
// built and rendered at 8×6; must end in an image without NaN or an illum::Error, never a
// crash, a hang or a sanitizer report. The first byte picks the format (modulo 8, in the
// order of kFormats), the rest is the file; with ILLUM_FUZZ_FORMAT=ply (say) set, the whole
// input is a file of that format (fuzz/run.sh runs one format family at a time that way).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>

#include "illum/io/model_reader.h"
#include "illum/render/renderer.h"

namespace {

constexpr const char* kFormats[8] = {"gltf", "glb", "ply", "stl", "dae", "fbx", "3ds", "off"};

// The model as one mesh object, lit from the camera, framed by its bounds.
illum::SceneDescription sceneOf(illum::ObjModel model) {
    using namespace illum;
    SceneDescription d;
    computeNormals(model.mesh, 60.0);
    ObjectDescription o;
    o.type = ObjectType::mesh;
    const int fallback = d.addMaterial("(default)", Material{});
    for (const std::string& group : model.mesh.groups) {
        int m = fallback;
        for (const ObjMaterial& om : model.materials)
            if (om.name == group) {
                m = d.addMaterial(om.name, om.material, om.maps);
                break;
            }
        o.groupMaterials.push_back(m);
    }
    o.material = o.groupMaterials.front();
    Vec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
    const std::vector<float>& p = model.mesh.positions;
    for (std::size_t i = 0; i + 2 < p.size(); i += 3) {
        lo = glm::min(lo, Vec3(p[i], p[i + 1], p[i + 2]));
        hi = glm::max(hi, Vec3(p[i], p[i + 1], p[i + 2]));
    }
    const Vec3 center = 0.5 * (lo + hi);
    const double radius = std::max(0.5 * glm::length(hi - lo), 1e-3);
    d.camera.lookAt = center;
    d.camera.eye = center + Vec3(0.0, 0.0, 4.0 * radius);
    Light light;
    light.position = d.camera.eye;
    d.lights.push_back(light);
    d.shadows = true;
    d.maxDepth = 2;
    o.mesh = std::make_shared<const TriangleMesh>(std::move(model.mesh));
    d.objects.push_back(std::move(o));
    return d;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const char* fixed = std::getenv("ILLUM_FUZZ_FORMAT");
    std::string format;
    if (fixed) {
        format = fixed;
    } else {
        if (size == 0) return 0;
        format = kFormats[data[0] % 8];
        ++data;
        --size;
    }
    try {
        illum::ObjModel model =
            illum::readAssimpMemory(data, size, format, "fuzz." + format, "/nonexistent");
        const illum::Scene scene(sceneOf(std::move(model)));
        illum::RenderOptions options;
        options.width = 8;
        options.height = 6;
        options.threads = 1;
        const illum::Image image = illum::render(scene, options);
        for (float v : image.pixels)
            if (std::isnan(v)) std::abort();  // a NaN reached an output pixel
    } catch (const illum::Error&) {
    }
    return 0;
}
