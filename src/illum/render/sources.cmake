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
    illum/render/whitted.cpp
    illum/render/packet.cpp
    illum/render/coverage.cpp
    illum/render/explain.cpp
    illum/render/renderer.cpp
    illum/render/limits.cpp)

# The wider lanes, each in a file of its own built for its instruction set (no -march: the
# rest of the library stays x86-64 baseline, and math/isa.h calls these only where the CPU has
# them, as Embree does). Kept out of unity batches, whose files share one set of flags.
set(ILLUM_ISA_FLAGS_avx2 -mavx2 -mfma)
set(ILLUM_ISA_FLAGS_avx512 -mavx2 -mfma -mavx512f -mavx512dq -mavx512bw -mavx512vl)
foreach(isa avx2 avx512)
    set_source_files_properties(illum/render/shade_lanes_${isa}.cpp
        PROPERTIES COMPILE_OPTIONS "${ILLUM_ISA_FLAGS_${isa}}" SKIP_UNITY_BUILD_INCLUSION ON)
endforeach()
