# SPDX-License-Identifier: Apache-2.0
# A program outside illum's tree, built against the installed package:
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=/where/illum/is/installed
#   cmake --build build-example && build-example/lecture_grid grid.pfm
cmake_minimum_required(VERSION 3.25)
project(illum_example LANGUAGES CXX)
find_package(illum 0.1 REQUIRED)
add_executable(lecture_grid lecture_grid.cpp)
target_link_libraries(lecture_grid PRIVATE illum::illum)
