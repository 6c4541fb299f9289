// SPDX-License-Identifier: Apache-2.0
// Writes scene S2 of bench/README.md, "Scenes" for bench/run-s2.sh:
//   make_s2 DIR   → DIR/s2.obj (v, vn, f a//a b//b c//c), DIR/s2.yaml (illum's scene over the
//                   OBJ: S1's camera and light, S2's material), DIR/s2.pov (POV-Ray, mesh2).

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
    return 0;
}
