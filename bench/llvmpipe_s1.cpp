// SPDX-License-Identifier: Apache-2.0
// Peer for bench/run-s1.sh: scene S1 (bench/README.md) rasterised by Mesa's llvmpipe
// through OSMesa, as tessellated UV spheres (64 × 32) with per-fragment Phong shading, 1920×1080.
//
//   llvmpipe_s1 [--samples 1|4] [--frames N] [-o out.png]
//
// Prints "render_ms=<median over N frames after one warm-up>" and writes the last frame;
// --frames 0 renders a single frame, untimed, as a whole-process run would.
// With --samples 4 it renders into a 4× multisampled framebuffer and shades every sample
// (GL_SAMPLE_SHADING), as a ray tracer with 4 samples per pixel would.

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "osmesa_peer.h"

namespace {

using peer::compile;
using peer::writePng;

constexpr int kWidth = 1920;
constexpr int kHeight = 1080;

const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 viewProjection;
uniform vec3 center;
out vec3 worldPosition;
out vec3 worldNormal;
void main() {
    worldNormal = position;            // unit sphere: the normal is the position
    worldPosition = center + position;
    gl_Position = viewProjection * vec4(worldPosition, 1.0);
})";

// I = ka·Ia + kd·Ip·max(N·L, 0) + ks·Ip·max(R·V, 0)^n, no attenuation, local viewer.
const char* kFragment = R"(#version 330 core
in vec3 worldPosition;
in vec3 worldNormal;
uniform vec3 eye;
uniform vec3 lightPosition;
uniform float ks;
uniform float shininess;
out vec4 color;
void main() {
    vec3 n = normalize(worldNormal);
    vec3 l = normalize(lightPosition - worldPosition);
    vec3 v = normalize(eye - worldPosition);
    float nl = dot(n, l);
    float i = 0.1;
    if (nl > 0.0) {
        vec3 r = 2.0 * n * nl - l;
        i += 0.45 * nl + ks * pow(max(dot(r, v), 0.0), shininess);
    }
    color = vec4(vec3(i), 1.0);
})";

}  // namespace

int main(int argc, char** argv) {
    int samples = 1;
    int frames = 7;
    const char* output = nullptr;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--samples" && i + 1 < argc)
            samples = std::atoi(argv[++i]);
        else if (a == "--frames" && i + 1 < argc)
            frames = std::max(1, std::atoi(argv[++i]));
        else if (a == "-o" && i + 1 < argc)
            output = argv[++i];
        else {
            std::fprintf(stderr, "usage: llvmpipe_s1 [--samples 1|4] [--frames N] [-o out.png]\n");
            return 2;
        }
    }
    std::vector<unsigned char> buffer;
    OSMesaContext context = peer::makeContext(buffer, kWidth, kHeight);
    if (!context) return 1;

    // A UV sphere: 64 segments around, 32 rings, as indexed triangles.
    const int segments = 64, rings = 32;
    std::vector<float> vertices;
    for (int r = 0; r <= rings; ++r) {
        const double theta = M_PI * r / rings;
        for (int s = 0; s <= segments; ++s) {
            const double phi = 2.0 * M_PI * s / segments;
            vertices.push_back(static_cast<float>(std::sin(theta) * std::cos(phi)));
            vertices.push_back(static_cast<float>(std::cos(theta)));
            vertices.push_back(static_cast<float>(std::sin(theta) * std::sin(phi)));
        }
    }
    std::vector<unsigned> indices;
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const unsigned a = r * (segments + 1) + s, b = a + segments + 1;
            indices.insert(indices.end(), {a, a + 1, b, a + 1, b + 1, b});
        }

    GLuint vao = 0, vbo = 0, ebo = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(float), vertices.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(unsigned), indices.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);

    const GLuint program = glCreateProgram();
    glAttachShader(program, compile(GL_VERTEX_SHADER, kVertex));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, kFragment));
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
    const GLint centerLoc = glGetUniformLocation(program, "center");
    const GLint ksLoc = glGetUniformLocation(program, "ks");
    const GLint nLoc = glGetUniformLocation(program, "shininess");

    GLuint msFbo = 0;
    if (samples > 1) {
        GLuint color = 0, depth = 0;
        glGenRenderbuffers(1, &color);
        glBindRenderbuffer(GL_RENDERBUFFER, color);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, kWidth, kHeight);
        glGenRenderbuffers(1, &depth);
        glBindRenderbuffer(GL_RENDERBUFFER, depth);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, kWidth,
                                         kHeight);
        glGenFramebuffers(1, &msFbo);
        glBindFramebuffer(GL_FRAMEBUFFER, msFbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
        glEnable(GL_MULTISAMPLE);
        glEnable(GL_SAMPLE_SHADING);
        glMinSampleShading(1.0f);
    }
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glViewport(0, 0, kWidth, kHeight);

    const float ns[] = {3, 5, 10, 27, 200};
    const float kss[] = {0.1f, 0.25f, 0.5f};
    const auto frame = [&] {
        glBindFramebuffer(GL_FRAMEBUFFER, msFbo);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        for (int row = 0; row < 3; ++row)
            for (int col = 0; col < 5; ++col) {
                glUniform3f(centerLoc, -5.0f + 2.5f * col, 2.5f - 2.5f * row, 0.0f);
                glUniform1f(ksLoc, kss[row]);
                glUniform1f(nLoc, ns[col]);
                glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT,
                               nullptr);
            }
        if (msFbo) {
            glBindFramebuffer(GL_READ_FRAMEBUFFER, msFbo);
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
            glBlitFramebuffer(0, 0, kWidth, kHeight, 0, 0, kWidth, kHeight, GL_COLOR_BUFFER_BIT,
                              GL_NEAREST);
        }
        glFinish();
    };
    peer::timeFrames(frame, frames);
    if (output) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, buffer.data());
        writePng(buffer, kWidth, kHeight, output);
    }
    OSMesaDestroyContext(context);
    return 0;
}
