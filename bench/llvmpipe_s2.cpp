// SPDX-License-Identifier: Apache-2.0
// Peer for bench/run-s2.sh: scene S2 (bench/README.md, make_s2's s2.obj) rasterised by
// Mesa's llvmpipe through OSMesa: the OBJ read by a small from_chars parser of its own (v, vn, f
// a//a b//b c//c), back-face culling, per-fragment Blinn-Phong, 1920×1080.
//
//   llvmpipe_s2 s2.obj [--frames N] [-o out.png]
//
// Prints "render_ms=<median over N frames after one warm-up>"; --frames 0 renders one frame,
// untimed, as a whole-process run would.

#include "osmesa_peer.h"  // first: it asks gl.h for the GL 4.5 prototypes

#include <GL/osmesa.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace {

constexpr int kWidth = 1920;
constexpr int kHeight = 1080;

const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 viewProjection;
out vec3 worldPosition;
out vec3 worldNormal;
void main() {
    worldNormal = normal;
    worldPosition = position;
    gl_Position = viewProjection * vec4(position, 1.0);
})";

// I = ka·Od + kd·Od·max(N·L, 0) + ks·max(N·H, 0)^n, Od = (1, 0.7, 0.3), local viewer.
const char* kFragment = R"(#version 330 core
in vec3 worldPosition;
in vec3 worldNormal;
uniform vec3 eye;
uniform vec3 lightPosition;
out vec4 color;
void main() {
    vec3 od = vec3(1.0, 0.7, 0.3);
    vec3 n = normalize(worldNormal);
    vec3 l = normalize(lightPosition - worldPosition);
    vec3 v = normalize(eye - worldPosition);
    float nl = dot(n, l);
    vec3 i = 0.1 * od;
    if (nl > 0.0) {
        vec3 h = normalize(l + v);
        i += 0.6 * od * nl + vec3(0.4 * pow(max(dot(n, h), 0.0), 50.0));
    }
    color = vec4(i, 1.0);
})";

// v, vn and f a//a b//b c//c only (what make_s2 writes).
bool readObj(const char* path, std::vector<float>& positions, std::vector<float>& normals,
             std::vector<unsigned>& indices) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream all;
    all << in.rdbuf();
    const std::string text = all.str();
    const char* p = text.data();
    const char* end = p + text.size();
    const auto number = [&](float& f) {
        while (p < end && *p == ' ') ++p;
        p = std::from_chars(p, end, f).ptr;
    };
    while (p < end) {
        if (p[0] == 'v' && p[1] == ' ') {
            p += 2;
            for (int k = 0; k < 3; ++k) {
                float f = 0;
                number(f);
                positions.push_back(f);
            }
        } else if (p[0] == 'v' && p[1] == 'n') {
            p += 3;
            for (int k = 0; k < 3; ++k) {
                float f = 0;
                number(f);
                normals.push_back(f);
            }
        } else if (p[0] == 'f') {
            ++p;
            for (int k = 0; k < 3; ++k) {
                while (p < end && *p == ' ') ++p;
                unsigned a = 0;
                p = std::from_chars(p, end, a).ptr;
                indices.push_back(a - 1);
                while (p < end && *p != ' ' && *p != '\n') ++p;
            }
        }
        while (p < end && *p != '\n') ++p;
        ++p;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    int frames = 7;
    const char* output = nullptr;
    const char* model = nullptr;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--frames" && i + 1 < argc)
            frames = std::max(0, std::atoi(argv[++i]));
        else if (a == "-o" && i + 1 < argc)
            output = argv[++i];
        else if (!model)
            model = argv[i];
        else {
            std::fprintf(stderr, "usage: llvmpipe_s2 s2.obj [--frames N] [-o out.png]\n");
            return 2;
        }
    }
    std::vector<float> positions, normals;
    std::vector<unsigned> indices;
    if (!model || !readObj(model, positions, normals, indices)) {
        std::fprintf(stderr, "llvmpipe_s2: cannot read the OBJ\n");
        return 1;
    }
    std::vector<unsigned char> buffer;
    OSMesaContext context = peer::makeContext(buffer, kWidth, kHeight);
    if (!context) return 1;

    GLuint vao = 0, buffers[3] = {};
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(3, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size() * sizeof(float)),
                 positions.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(normals.size() * sizeof(float)),
                 normals.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(indices.size() * sizeof(unsigned)), indices.data(),
                 GL_STATIC_DRAW);

    const GLuint program = glCreateProgram();
    glAttachShader(program, peer::compile(GL_VERTEX_SHADER, kVertex));
    glAttachShader(program, peer::compile(GL_FRAGMENT_SHADER, kFragment));
    glLinkProgram(program);
    glUseProgram(program);
    const glm::vec3 eye(0, 0, 20);
    const glm::mat4 viewProjection =
        glm::perspective(glm::radians(23.141f), 16.0f / 9.0f, 1.0f, 100.0f) *
        glm::lookAt(eye, glm::vec3(0), glm::vec3(0, 1, 0));
    glUniformMatrix4fv(glGetUniformLocation(program, "viewProjection"), 1, GL_FALSE,
                       glm::value_ptr(viewProjection));
    glUniform3f(glGetUniformLocation(program, "eye"), eye.x, eye.y, eye.z);
    glUniform3f(glGetUniformLocation(program, "lightPosition"), -10, 10, 15);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glViewport(0, 0, kWidth, kHeight);

    const auto frame = [&] {
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT,
                       nullptr);
        glFinish();
    };
    peer::timeFrames(frame, frames);
    if (output) {
        glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, buffer.data());
        peer::writePng(buffer, kWidth, kHeight, output);
    }
    OSMesaDestroyContext(context);
    return 0;
}
