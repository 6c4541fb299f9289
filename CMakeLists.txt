# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(illum VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Classic local illumination models: a renderer and teaching lab")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ILLUM_WERROR "Treat compiler warnings as errors" OFF)
option(ILLUM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ILLUM_BUILD_TESTS "Build the unit and CLI tests" ON)
option(ILLUM_LINT_TESTS "Add clang-format and clang-tidy checks to the test suite" ON)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

# Debian packages only, found through their CMake packages.
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
# Animated WebP (the video writer): the encoder, its animation muxer and, for the tests, the demuxer.
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp libwebpmux libwebpdemux)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(tinyobjloader REQUIRED)
find_package(FastFloat REQUIRED)  # header-only: the OBJ reader's numbers
# Open MPI (Debian's mpi-default-dev) for illum-mpi; without it illum-mpi is not built.
find_package(MPI COMPONENTS CXX)

# Compile settings live on INTERFACE targets, never on global flags (pbrt's pbrt_warnings/pbrt_opt).
add_library(illum_options INTERFACE)
target_compile_features(illum_options INTERFACE cxx_std_20)
# -ffp-contract=off keeps references bit-stable across machines (no FMA contraction); no -march.
target_compile_options(illum_options INTERFACE -ffp-contract=off)
if(ILLUM_SANITIZE)
    target_compile_options(illum_options INTERFACE
        -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(illum_options INTERFACE -fsanitize=address,undefined)
endif()

add_library(illum_warnings INTERFACE)
target_compile_options(illum_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Wno-psabi
    # GCC 12's -Wrestrict misfires on std::string concatenation at -O3 (GCC bug 105651).
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(ILLUM_WERROR)
    target_compile_options(illum_warnings INTERFACE -Werror)
endif()

# Python runs the message catalogue's generator (cmake/po_catalog.py) and, where pybind11 is
# installed, is built against by python/: Debian's interpreter, which Debian's pybind11, NumPy
# and pytest are built for (not one that a version manager puts first on PATH).
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_subdirectory(src)
option(ILLUM_BUILD_PYTHON "Build the Python module when Python and pybind11 are found" ON)
if(ILLUM_BUILD_PYTHON)
    add_subdirectory(python)
endif()

# Installation: the command line, both libraries, the public headers, the CMake package, a
# pkg-config file, the man page and bash completion (docs/library.md).
include(CMakePackageConfigHelpers)
install(TARGETS illum_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET illum_mpi)
    install(TARGETS illum_mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(TARGETS illum illum_shared EXPORT illumTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES include/illum/illum.h ${PROJECT_BINARY_DIR}/generated/illum/version.h
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/illum)
install(FILES src/illum/util/error.h src/illum/util/enum_names.h
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/illum/util)
install(FILES src/illum/math/vec.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/illum/math)
install(FILES src/illum/shading/terms.h src/illum/shading/optics.h
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/illum/shading)
install(EXPORT illumTargets NAMESPACE illum:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/illum)
configure_package_config_file(cmake/illumConfig.cmake.in
    ${PROJECT_BINARY_DIR}/illumConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/illum)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/illumConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/illumConfig.cmake ${PROJECT_BINARY_DIR}/illumConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/illum)
configure_file(cmake/illum.pc.in ${PROJECT_BINARY_DIR}/illum.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/illum.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(FILES docs/illum.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES scripts/completion/illum.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
    RENAME illum)

# Formatting and lint targets over the project's own sources.
file(GLOB_RECURSE ILLUM_ALL_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.h
    ${PROJECT_SOURCE_DIR}/include/*.h ${PROJECT_SOURCE_DIR}/python/*.cpp)
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
    add_custom_target(format COMMAND ${CLANG_FORMAT} -i ${ILLUM_ALL_SOURCES}
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "clang-format -i")
    add_custom_target(format-check COMMAND ${CLANG_FORMAT} --dry-run -Werror ${ILLUM_ALL_SOURCES}
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "clang-format --dry-run")
endif()
find_program(CLANG_TIDY clang-tidy)
if(CLANG_TIDY)
    add_custom_target(tidy
        COMMAND ${PROJECT_SOURCE_DIR}/scripts/tidy.sh ${PROJECT_BINARY_DIR}
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "clang-tidy")
endif()

if(ILLUM_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    include(GoogleTest)
    add_subdirectory(tests)
endif()


option(ILLUM_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(ILLUM_FUZZ)
    target_compile_options(illum_options INTERFACE -fsanitize=fuzzer-no-link)
    add_subdirectory(fuzz)
endif()

option(ILLUM_BUILD_BENCH "Build the benchmarks in bench/" ON)
if(ILLUM_BUILD_BENCH)
    add_subdirectory(bench)
endif()
