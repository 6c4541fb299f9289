# SPDX-License-Identifier: Apache-2.0
# The Python module `illum` (pybind11, NumPy): a package of python/illum/__init__.py over the
# compiled _illum, built into ${PROJECT_BINARY_DIR}/python (importable from the build tree
# with PYTHONPATH) and installed with the library. Built when Python and pybind11 are found.
# Debian's interpreter, which Debian's pybind11, NumPy and pytest are built for (not one that
# a version manager puts first on PATH).
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(STATUS "illum: no Python module (needs python3-dev and pybind11-dev)")
    return()
endif()
set(ILLUM_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/illum)
# NO_EXTRAS: no LTO or stripping (the rest of the project builds without them too).
pybind11_add_module(_illum MODULE NO_EXTRAS module.cpp)
target_link_libraries(_illum PRIVATE illum illum_warnings)
set_target_properties(_illum PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ILLUM_PYTHON_DIR})
add_custom_command(TARGET _illum POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/illum/__init__.py
            ${ILLUM_PYTHON_DIR}/__init__.py)
set(ILLUM_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where `cmake --install` puts the Python package, under the prefix (Debian's layout)")
install(TARGETS _illum LIBRARY DESTINATION ${ILLUM_PYTHON_INSTALL_DIR}/illum)
install(FILES illum/__init__.py DESTINATION ${ILLUM_PYTHON_INSTALL_DIR}/illum)
set(ILLUM_HAVE_PYTHON ON PARENT_SCOPE)
set(ILLUM_PYTHON ${Python3_EXECUTABLE} PARENT_SCOPE)
