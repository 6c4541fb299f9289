# The integrator's and renderer's sources (the render layer, src/CMakeLists.txt).
set(ILLUM_RENDER_SOURCES
    illum/render/coverage.cpp
    illum/render/explain.cpp
    illum/render/hit.cpp
    illum/render/renderer.cpp
    illum/render/limits.cpp)
