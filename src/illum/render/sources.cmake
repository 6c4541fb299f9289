# SPDX-License-Identifier: Apache-2.0
# The integrator's and renderer's sources (the render layer, src/CMakeLists.txt).
set(ILLUM_RENDER_SOURCES
    illum/render/geometry.cpp
    illum/render/integrator.cpp
    illum/render/shadows.cpp
    illum/render/gouraud.cpp
    illum/render/shade_lanes_sse.cpp
    illum/render/shade_lanes_avx2.cpp
    illum/render/shade_lanes_avx512.cpp
    illum/render/rays_avx2.cpp
    illum/render/rays_avx512.cpp
    illum/render/srgb_codes_avx2.cpp
    illum/render/srgb_codes_avx512.cpp
    illum/render/whitted.cpp
    illum/render/packet.cpp
    illum/render/coverage.cpp
    illum/render/explain.cpp
    illum/render/frame.cpp
    illum/render/film.cpp
    illum/render/tile_tracer.cpp
    illum/render/first_pass_planes.cpp
    illum/render/edge_mask.cpp
    illum/render/adaptive_first_pass.cpp
    illum/render/adaptive_refine.cpp
    illum/render/renderer.cpp
    illum/render/tile_rows.cpp
    illum/render/limits.cpp)

