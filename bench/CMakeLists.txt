# SPDX-License-Identifier: Apache-2.0
# Benchmarks: in-process timings (Google Benchmark) and the side-by-side peer comparison
# (bench/run-s1.sh) described in bench/README.md.
find_package(benchmark REQUIRED)
add_executable(illum_bench render_bench.cpp)
target_link_libraries(illum_bench PRIVATE illum_io illum_output benchmark::benchmark illum_warnings)
# Scene S2's files (bench/run-s2.sh).
add_executable(make_s2 make_s2.cpp)
target_link_libraries(make_s2 PRIVATE glm::glm fmt::fmt illum_options illum_warnings)

# The llvmpipe peer (bench/run-s1.sh): built when Debian's OSMesa is installed
# (scripts/setup.sh bench installs it).
find_library(OSMESA_LIBRARY OSMesa)
find_path(OSMESA_INCLUDE GL/osmesa.h)
if(OSMESA_LIBRARY AND OSMESA_INCLUDE)
    add_executable(llvmpipe_s1 llvmpipe_s1.cpp)
    target_include_directories(llvmpipe_s1 PRIVATE ${OSMESA_INCLUDE})
    target_link_libraries(llvmpipe_s1 PRIVATE ${OSMESA_LIBRARY} PkgConfig::SPNG glm::glm illum_options)
    add_executable(llvmpipe_s2 llvmpipe_s2.cpp)
    target_include_directories(llvmpipe_s2 PRIVATE ${OSMESA_INCLUDE})
    target_link_libraries(llvmpipe_s2 PRIVATE ${OSMESA_LIBRARY} PkgConfig::SPNG glm::glm illum_options)
endif()
# Adaptive anti-aliasing's RMSE and time against uniform sampling (bench/run-adaptive.sh).
add_executable(adaptive_bench adaptive_bench.cpp)
target_link_libraries(adaptive_bench PRIVATE illum_io illum_render fmt::fmt illum_warnings)
