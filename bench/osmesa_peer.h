// SPDX-License-Identifier: Apache-2.0
#pragma once

// What the OSMesa (llvmpipe) peers share: shader compilation and the PNG writer (the same
// libspng settings as illum's own).

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <spng.h>

#include <algorithm>
#include <chrono>

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace peer {

inline GLuint compile(GLenum type, const char* source) {
    const GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        std::fprintf(stderr, "shader: %s\n", log);
        std::exit(1);
    }
    return shader;
}

inline void writePng(const std::vector<unsigned char>& rgba, int width, int height,
                     const char* path) {
    // Flip to top-down RGB, then the same libspng settings as illum's writer.
    std::vector<unsigned char> rgb(static_cast<size_t>(width) * height * 3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c)
                rgb[(static_cast<size_t>(y) * width + x) * 3 + c] =
                    rgba[(static_cast<size_t>(height - 1 - y) * width + x) * 4 + c];
    spng_ctx* ctx = spng_ctx_new(SPNG_CTX_ENCODER);
    FILE* f = std::fopen(path, "wb");
    if (!f) std::exit(1);
    spng_set_png_file(ctx, f);
    spng_set_option(ctx, SPNG_IMG_COMPRESSION_LEVEL, 2);
    spng_set_option(ctx, SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_UP);
    spng_ihdr ihdr{};
    ihdr.width = static_cast<uint32_t>(width);
    ihdr.height = static_cast<uint32_t>(height);
    ihdr.bit_depth = 8;
    ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR;
    spng_set_ihdr(ctx, &ihdr);
    spng_encode_image(ctx, rgb.data(), rgb.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE);
    spng_ctx_free(ctx);
    std::fclose(f);
}

// A GL 4.5 core context rendering into `buffer` (RGBA, width × height); null on failure.
inline OSMesaContext makeContext(std::vector<unsigned char>& buffer, int width, int height) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              4,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              5,
                              0};
    OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context) {
        std::fprintf(stderr, "OSMesa: cannot create a GL 4.5 core context\n");
        return nullptr;
    }
    buffer.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
    if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
        OSMesaDestroyContext(context);
        return nullptr;
    }
    return context;
}

// One warm-up frame (shader JIT, buffer set-up: the only one with frames = 0), then `frames`
// timed ones; prints "render_ms=<median>".
template <typename Frame>
void timeFrames(Frame&& frame, int frames) {
    frame();
    std::vector<double> times;
    for (int i = 0; i < frames; ++i) {
        const auto start = std::chrono::steady_clock::now();
        frame();
        times.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
    }
    std::sort(times.begin(), times.end());
    if (!times.empty()) std::printf("render_ms=%.2f\n", times[times.size() / 2]);
}

}  // namespace peer
