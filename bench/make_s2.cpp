// SPDX-License-Identifier: Apache-2.0
// Writes scene S2 of bench/README.md for bench/run-s2.sh:
//   make_s2 DIR   → DIR/s2.obj (v, vn, f a//a b//b c//c), DIR/s2.yaml (illum's scene over the
//                   OBJ: S1's camera and light, S2's material), DIR/s2.pov (POV-Ray, mesh2),
//                   and the same mesh as DIR/s2.ply (binary PLY: float x y z nx ny nz, uint
//                   faces) and DIR/s2.gltf + DIR/s2.bin (glTF 2.0: positions, normals, uint32
//                   indices, no material), read through assimp.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "s2_mesh.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_s2 DIR\n");
        return 2;
    }
    const std::string dir = argv[1];
    const s2::Mesh m = s2::make();
    {
        std::FILE* f = std::fopen((dir + "/s2.obj").c_str(), "w");
        if (!f) return 1;
        for (const auto& p : m.positions) fmt::print(f, "v {:.6f} {:.6f} {:.6f}\n", p.x, p.y, p.z);
        for (const auto& n : m.normals) fmt::print(f, "vn {:.6f} {:.6f} {:.6f}\n", n.x, n.y, n.z);
        for (std::size_t i = 0; i < m.indices.size(); i += 3)
            fmt::print(f, "f {0}//{0} {1}//{1} {2}//{2}\n", m.indices[i] + 1, m.indices[i + 1] + 1,
                       m.indices[i + 2] + 1);
        std::fclose(f);
    }
    {
        std::FILE* f = std::fopen((dir + "/s2.yaml").c_str(), "w");
        if (!f) return 1;
        fmt::print(f,
                   "# S2 over s2.obj: illum render s2.obj --scene s2.yaml\n"
                   "camera: {{eye: [0, 0, 20], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 23.141}}\n"
                   "ambient: 1\nbackground: 0\n"
                   "lights: [{{type: point, position: [-10, 10, 15], intensity: 1}}]\n"
                   "# The OBJ has no MTL: its faces take the generated scene's illum-default.\n"
                   "materials:\n"
                   "  illum-default: {{ka: 0.1, kd: 0.6, ks: 0.4, n: 50, color: [1, 0.7, 0.3]}}\n"
                   "objects: []\n"
                   "model: {{specular: blinn, viewer: local, shadows: false}}\n"
                   "output: {{width: 1920, height: 1080, samples: 1, encoding: linear}}\n");
        std::fclose(f);
    }
    {
        std::FILE* f = std::fopen((dir + "/s2.pov").c_str(), "w");
        if (!f) return 1;
        fmt::print(f,
                   "#version 3.7;\nglobal_settings {{ assumed_gamma 1.0 ambient_light rgb 1 }}\n"
                   "camera {{ right x*1920/1080 location <0, 0, -20> look_at <0, 0, 0> "
                   "angle 40 }}\n"
                   "light_source {{ <-10, 10, -15> color rgb 1 }}\n"
                   "mesh2 {{\n vertex_vectors {{ {}",
                   m.positions.size());
        // POV-Ray is left-handed: z is negated throughout.
        for (const auto& p : m.positions) fmt::print(f, ",<{:.6f},{:.6f},{:.6f}>", p.x, p.y, -p.z);
        fmt::print(f, " }}\n normal_vectors {{ {}", m.normals.size());
        for (const auto& n : m.normals) fmt::print(f, ",<{:.6f},{:.6f},{:.6f}>", n.x, n.y, -n.z);
        fmt::print(f, " }}\n face_indices {{ {}", m.indices.size() / 3);
        for (std::size_t i = 0; i < m.indices.size(); i += 3)
            fmt::print(f, ",<{},{},{}>", m.indices[i], m.indices[i + 1], m.indices[i + 2]);
        fmt::print(f,
                   " }}\n texture {{ pigment {{ rgb <1, 0.7, 0.3> }} finish {{ ambient 0.1 "
                   "diffuse 0.6 specular 0.4 roughness 0.02 }} }}\n}}\n");
        std::fclose(f);
    }
    {
        std::FILE* f = std::fopen((dir + "/s2.ply").c_str(), "wb");
        if (!f) return 1;
        fmt::print(f,
                   "ply\nformat binary_little_endian 1.0\nelement vertex {}\n"
                   "property float x\nproperty float y\nproperty float z\n"
                   "property float nx\nproperty float ny\nproperty float nz\n"
                   "element face {}\nproperty list uchar uint vertex_indices\nend_header\n",
                   m.positions.size(), m.indices.size() / 3);
        for (std::size_t v = 0; v < m.positions.size(); ++v) {
            const float xyz[6] = {
                static_cast<float>(m.positions[v].x), static_cast<float>(m.positions[v].y),
                static_cast<float>(m.positions[v].z), static_cast<float>(m.normals[v].x),
                static_cast<float>(m.normals[v].y),   static_cast<float>(m.normals[v].z)};
            std::fwrite(xyz, sizeof xyz, 1, f);
        }
        for (std::size_t i = 0; i < m.indices.size(); i += 3) {
            const std::uint8_t three = 3;
            const std::uint32_t tri[3] = {static_cast<std::uint32_t>(m.indices[i]),
                                          static_cast<std::uint32_t>(m.indices[i + 1]),
                                          static_cast<std::uint32_t>(m.indices[i + 2])};
            std::fwrite(&three, 1, 1, f);
            std::fwrite(tri, sizeof tri, 1, f);
        }
        std::fclose(f);
    }
    {
        // glTF: one buffer of positions, normals and indices (little-endian, as x86 is).
        std::FILE* b = std::fopen((dir + "/s2.bin").c_str(), "wb");
        if (!b) return 1;
        float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
        for (const auto& p : m.positions) {
            const float xyz[3] = {static_cast<float>(p.x), static_cast<float>(p.y),
                                  static_cast<float>(p.z)};
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], xyz[k]);
                hi[k] = std::max(hi[k], xyz[k]);
            }
            std::fwrite(xyz, sizeof xyz, 1, b);
        }
        for (const auto& n : m.normals) {
            const float xyz[3] = {static_cast<float>(n.x), static_cast<float>(n.y),
                                  static_cast<float>(n.z)};
            std::fwrite(xyz, sizeof xyz, 1, b);
        }
        for (const auto i : m.indices) {
            const auto u = static_cast<std::uint32_t>(i);
            std::fwrite(&u, sizeof u, 1, b);
        }
        std::fclose(b);
        const std::size_t vertexBytes = 12 * m.positions.size();
        const std::size_t indexBytes = 4 * m.indices.size();
        std::FILE* f = std::fopen((dir + "/s2.gltf").c_str(), "w");
        if (!f) return 1;
        fmt::print(f,
                   R"({{"asset": {{"version": "2.0"}}, "scene": 0, "scenes": [{{"nodes": [0]}}],
"nodes": [{{"mesh": 0}}],
"meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0, "NORMAL": 1}}, "indices": 2}}]}}],
"buffers": [{{"uri": "s2.bin", "byteLength": {}}}],
"bufferViews": [{{"buffer": 0, "byteOffset": 0, "byteLength": {}}},
  {{"buffer": 0, "byteOffset": {}, "byteLength": {}}},
  {{"buffer": 0, "byteOffset": {}, "byteLength": {}}}],
"accessors": [
  {{"bufferView": 0, "componentType": 5126, "count": {}, "type": "VEC3",
   "min": [{}, {}, {}], "max": [{}, {}, {}]}},
  {{"bufferView": 1, "componentType": 5126, "count": {}, "type": "VEC3"}},
  {{"bufferView": 2, "componentType": 5125, "count": {}, "type": "SCALAR"}}]}}
)",
                   2 * vertexBytes + indexBytes, vertexBytes, vertexBytes, vertexBytes,
                   2 * vertexBytes, indexBytes, m.positions.size(), lo[0], lo[1], lo[2], hi[0],
                   hi[1], hi[2], m.normals.size(), m.indices.size());
        std::fclose(f);
    }
    return 0;
}
