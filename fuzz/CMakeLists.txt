# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets (fuzz/README.md): built by the `asan` preset with Debian's clang-14 and
# libclang-rt-14-dev; the library is compiled with -fsanitize=fuzzer-no-link next to ASan and
# UBSan (ILLUM_SANITIZE), each target links libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ILLUM_FUZZ needs clang (cmake --preset asan uses clang++-14)")
endif()
foreach(target fuzz_obj fuzz_mtl fuzz_scene fuzz_set fuzz_probe fuzz_model)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE illum_io illum_output)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
