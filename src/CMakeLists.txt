# SPDX-License-Identifier: Apache-2.0
configure_file(illum/version.h.in ${PROJECT_BINARY_DIR}/generated/illum/version.h @ONLY)
# The lecture's sphere grid, embedded so that `illum render` with no scene renders it.
set(ILLUM_DEFAULT_SCENE_FILE ${PROJECT_SOURCE_DIR}/examples/lecture/phong-grid.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ILLUM_DEFAULT_SCENE_FILE})
file(READ ${ILLUM_DEFAULT_SCENE_FILE} ILLUM_DEFAULT_SCENE)
configure_file(illum/io/default_scene.cpp.in ${PROJECT_BINARY_DIR}/generated/default_scene.cpp @ONLY)

# The project is made of layers, one CMake target per folder of src/illum/, each linking only
# the layers below it (CONTRIBUTING.md, "Layers"). A layer sees the headers of the layers it
# links and no others: its include root in the build tree, layers/NAME/illum/NAME, links to
# src/illum/NAME, and src/ itself is on no target's include path. So an include of a higher
# layer (or of one not linked) does not build.
#
# illum_layer(NAME [ARCHIVE | PROGRAM] SOURCES... LINKS...) makes illum_layer_NAME, the
# layer's objects and include root, and, for what is not a layer (a program, a test, a
# benchmark), illum_NAME, what to link to include the layer's headers (and those of the
# layers it links) and to get their objects:
# - by default the layer is part of the library: its objects go into libillum, and illum_NAME
#   is an interface target of its headers and libillum;
# - ARCHIVE: its objects stay out of libillum (serve, app, testing), and illum_NAME is a
#   static library of them, which links the illum_NAME of the layers it links;
# - PROGRAM: its objects are linked only by the program that links illum_layer_NAME (mpi).
set(ILLUM_PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp fmt::fmt embree TBB::tbb
    PkgConfig::SPNG PkgConfig::WEBP PkgConfig::STB OpenEXR::OpenEXR tinyobjloader::tinyobjloader
    $<BUILD_INTERFACE:FastFloat::fast_float> assimp::assimp)
set(ILLUM_LAYERS)
function(illum_layer name)
    cmake_parse_arguments(L "ARCHIVE;PROGRAM" "" "SOURCES;LINKS" ${ARGN})
    set(root ${PROJECT_BINARY_DIR}/layers/${name})
    file(MAKE_DIRECTORY ${root}/illum)
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/illum/${name} ${root}/illum/${name} SYMBOLIC)
    set(target illum_layer_${name})
    if(L_SOURCES)
        add_library(${target} OBJECT ${L_SOURCES})
        target_include_directories(${target} PUBLIC ${root})
        target_link_libraries(${target} PUBLIC glm::glm illum_options ${L_LINKS}
            PRIVATE ${ILLUM_PRIVATE_DEPS} illum_warnings)
    else()
        add_library(${target} INTERFACE)
        target_include_directories(${target} INTERFACE ${root})
        target_link_libraries(${target} INTERFACE glm::glm illum_options ${L_LINKS})
    endif()
    if(L_ARCHIVE)
        # The layer's objects (linked directly), then the libraries of the layers it links.
        set(uses)
        foreach(link ${L_LINKS})
            if(link MATCHES "^illum_layer_(.+)$")
                list(APPEND uses illum_${CMAKE_MATCH_1})
            endif()
        endforeach()
        add_library(illum_${name} STATIC)
        target_link_libraries(illum_${name} PUBLIC ${target} ${uses})
    elseif(NOT L_PROGRAM)
        if(L_SOURCES)
            # libillum is a shared library too.
            set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
            set(ILLUM_LAYERS ${ILLUM_LAYERS} ${target} PARENT_SCOPE)
        endif()
        # Linked by what is not a layer, an object library counts only for its headers (and
        # its links): the objects come from libillum.
        add_library(illum_${name} INTERFACE)
        target_link_libraries(illum_${name} INTERFACE ${target} illum)
    endif()
endfunction()

# The message catalogue (illum/i18n/catalog.h): po/pt.po, checked by msgfmt and compiled at
# build time into a C++ table and the page's messages.json (embedded with web/ below).
find_program(ILLUM_MSGFMT msgfmt REQUIRED)
set(ILLUM_PO_FILE ${PROJECT_SOURCE_DIR}/po/pt.po)
set(ILLUM_MESSAGES_CPP ${PROJECT_BINARY_DIR}/generated/i18n_messages.cpp)
set(ILLUM_MESSAGES_JSON ${PROJECT_BINARY_DIR}/generated/web/messages.json)
add_custom_command(OUTPUT ${ILLUM_MESSAGES_CPP} ${ILLUM_MESSAGES_JSON}
    COMMAND ${ILLUM_MSGFMT} --check -o /dev/null ${ILLUM_PO_FILE}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/generated/web
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cmake/po_catalog.py ${ILLUM_PO_FILE}
            ${ILLUM_MESSAGES_CPP} ${ILLUM_MESSAGES_JSON}
    DEPENDS ${ILLUM_PO_FILE} ${PROJECT_SOURCE_DIR}/cmake/po_catalog.py
    COMMENT "Compiling the message catalogue (po/pt.po)" VERBATIM)

# The wider float lanes (math/isa.h), each in files of their own built for their instruction
# set: the rest of the library stays x86-64 baseline (no -march), and these are called only
# where the CPU has them, as Embree does. Kept out of unity batches, whose files share flags.
set(ILLUM_ISA_FLAGS_avx2 -mavx2 -mfma)
set(ILLUM_ISA_FLAGS_avx512 -mavx2 -mfma -mavx512f -mavx512dq -mavx512bw -mavx512vl)
# Their entry points are flattened (render/shade_lanes.h says why), which GCC does only when
# it optimises: these files are optimised in every configuration, Debug too.
set(ILLUM_ISA_OPTIMISE $<$<NOT:$<CONFIG:Release,RelWithDebInfo,MinSizeRel>>:-O2>)
foreach(isa avx2 avx512)
    list(APPEND ILLUM_ISA_FLAGS_${isa} ${ILLUM_ISA_OPTIMISE})
    set(ILLUM_ISA_SOURCES_${isa}
        illum/scene/sphere_lanes_${isa}.cpp
        illum/render/shade_lanes_${isa}.cpp
        illum/render/rays_${isa}.cpp
        illum/render/srgb_codes_${isa}.cpp)
    set_source_files_properties(${ILLUM_ISA_SOURCES_${isa}} PROPERTIES
        COMPILE_OPTIONS "${ILLUM_ISA_FLAGS_${isa}}" SKIP_UNITY_BUILD_INCLUSION ON)
endforeach()

# Bottom to top; LINKS names the layers each one uses.
illum_layer(util SOURCES
    illum/util/error.cpp
    illum/util/atomic_file.cpp
    illum/util/file_text.cpp
    illum/util/huge_pages.cpp
    illum/util/child_process.cpp)
target_include_directories(illum_layer_util PUBLIC ${PROJECT_BINARY_DIR}/generated)
illum_layer(i18n LINKS illum_layer_util SOURCES
    illum/i18n/catalog.cpp
    ${ILLUM_MESSAGES_CPP})
illum_layer(math LINKS illum_layer_util SOURCES
    illum/math/isa.cpp)
illum_layer(shading LINKS illum_layer_math illum_layer_util SOURCES
    illum/shading/terms.cpp
    illum/shading/optics.cpp
    illum/shading/depth_cue.cpp
    illum/shading/validate.cpp
    illum/shading/probe.cpp)
illum_layer(image LINKS illum_layer_math illum_layer_util SOURCES
    illum/image/image.cpp
    illum/image/srgb.cpp)
illum_layer(scene LINKS illum_layer_shading illum_layer_image SOURCES
    illum/scene/camera.cpp
    illum/scene/scene.cpp
    illum/scene/scene_reuse.cpp
    illum/scene/shape_arrays.cpp
    illum/scene/embree_device.cpp
    illum/scene/geometry_attach.cpp
    illum/scene/geometry_build.cpp
    illum/scene/two_level_build.cpp
    illum/scene/analytic_shapes.cpp
    illum/scene/sphere_lanes_avx2.cpp
    illum/scene/sphere_lanes_avx512.cpp
    illum/scene/mesh.cpp
    illum/scene/texture.cpp)
include(illum/io/sources.cmake)
illum_layer(io LINKS illum_layer_scene SOURCES ${ILLUM_IO_SOURCES}
    ${PROJECT_BINARY_DIR}/generated/default_scene.cpp)
include(illum/render/sources.cmake)
illum_layer(render LINKS illum_layer_scene SOURCES ${ILLUM_RENDER_SOURCES})
illum_layer(output LINKS illum_layer_render illum_layer_i18n SOURCES
    illum/output/image_io.cpp
    illum/output/breakdown_json.cpp
    illum/output/explain_format.cpp
    illum/output/svg_plot.cpp
    illum/output/text.cpp
    illum/output/drawing.cpp
    illum/output/figure_words.cpp
    illum/output/exercise_figure.cpp
    illum/output/video_writer.cpp
    illum/output/webp_writer.cpp
    illum/output/ffmpeg_writer.cpp)
illum_layer(api LINKS illum_layer_io illum_layer_output SOURCES
    illum/api/document.cpp)
target_include_directories(illum_layer_api PUBLIC ${PROJECT_SOURCE_DIR}/include)

set(ILLUM_LAYER_OBJECTS)
foreach(layer ${ILLUM_LAYERS})
    list(APPEND ILLUM_LAYER_OBJECTS $<TARGET_OBJECTS:${layer}>)
endforeach()

# The installed libraries (illum::illum shared, illum::illum_static): their interface is
# include/illum/illum.h and what it includes; Embree, oneTBB and yaml-cpp stay private.
add_library(illum STATIC ${ILLUM_LAYER_OBJECTS})
add_library(illum_shared SHARED ${ILLUM_LAYER_OBJECTS})
foreach(lib illum illum_shared)
    target_include_directories(${lib} PUBLIC
        $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
        # What include/illum/illum.h includes (installed beside it).
        $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/layers/util>
        $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/layers/math>
        $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/layers/shading>
        $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_compile_features(${lib} PUBLIC cxx_std_20)
    target_link_libraries(${lib} PUBLIC glm::glm PRIVATE ${ILLUM_PRIVATE_DEPS})
endforeach()
set_target_properties(illum PROPERTIES EXPORT_NAME illum_static)
set_target_properties(illum_shared PROPERTIES OUTPUT_NAME illum EXPORT_NAME illum
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
add_library(illum::illum ALIAS illum_shared)
add_library(illum::illum_static ALIAS illum)

# The viewer (`illum serve`): the JSON API and its HTTP server, with the page of web/ built in.
# Kept out of libillum so that the library does not depend on cpp-httplib.
set(ILLUM_WEB_FILES ${PROJECT_SOURCE_DIR}/web/index.html ${PROJECT_SOURCE_DIR}/web/style.css
    ${PROJECT_SOURCE_DIR}/web/app.js ${PROJECT_SOURCE_DIR}/web/state.js
    ${PROJECT_SOURCE_DIR}/web/dom.js ${PROJECT_SOURCE_DIR}/web/request.js
    ${PROJECT_SOURCE_DIR}/web/status.js ${PROJECT_SOURCE_DIR}/web/errors.js
    ${PROJECT_SOURCE_DIR}/web/render.js ${PROJECT_SOURCE_DIR}/web/edits.js
    ${PROJECT_SOURCE_DIR}/web/widgets.js ${PROJECT_SOURCE_DIR}/web/sections.js
    ${PROJECT_SOURCE_DIR}/web/controls.js ${PROJECT_SOURCE_DIR}/web/explain.js
    ${PROJECT_SOURCE_DIR}/web/camera.js ${PROJECT_SOURCE_DIR}/web/timeline.js
    ${PROJECT_SOURCE_DIR}/web/views.js ${PROJECT_SOURCE_DIR}/web/language.js
    ${PROJECT_SOURCE_DIR}/web/downloads.js ${PROJECT_SOURCE_DIR}/web/i18n.js ${ILLUM_MESSAGES_JSON})
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/generated/web_assets.cpp
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${PROJECT_BINARY_DIR}/generated/web_assets.cpp
            "-DFILES=${ILLUM_WEB_FILES}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_web.cmake
    DEPENDS ${ILLUM_WEB_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_web.cmake
    COMMENT "Embedding the viewer's page (web/)" VERBATIM)
illum_layer(serve ARCHIVE LINKS illum_layer_api PkgConfig::HTTPLIB SOURCES
    illum/serve/viewer_api.cpp
    illum/serve/api_request.cpp
    illum/serve/scene_json.cpp
    illum/serve/render_slot.cpp
    illum/serve/server.cpp
    ${PROJECT_BINARY_DIR}/generated/web_assets.cpp)

# The commands (everything of the command line but main), shared by `illum` and `illum-mpi`.
illum_layer(app ARCHIVE LINKS illum_layer_serve CLI11::CLI11 SOURCES
    illum/app/serve_command.cpp
    illum/app/cli.cpp
    illum/app/eval_command.cpp
    illum/app/flag_values.cpp
    illum/app/render_command.cpp
    illum/app/explain_command.cpp
    illum/app/grid_command.cpp
    illum/app/scene_loading.cpp
    illum/app/render_parts.cpp
    illum/app/render_frames.cpp
    illum/app/frame_sequence.cpp)
# The programs' big allocations on huge pages (illum/app/big_allocations.cpp): in the programs,
# not in the libraries.
set(ILLUM_PROGRAM_SOURCES ${PROJECT_SOURCE_DIR}/src/illum/app/big_allocations.cpp)
add_executable(illum_cli illum/app/main.cpp ${ILLUM_PROGRAM_SOURCES})
set_target_properties(illum_cli PROPERTIES OUTPUT_NAME illum RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(illum_cli PRIVATE illum_app illum_warnings)

# `illum-mpi render`: the same rendering across the ranks of an MPI job (docs/distributed.md),
# built where MPI is installed; `illum` itself never links MPI.
if(MPI_CXX_FOUND)
    illum_layer(mpi PROGRAM LINKS illum_layer_app MPI::MPI_CXX SOURCES
        illum/mpi/main.cpp
        illum/mpi/render_job.cpp
        illum/mpi/grid.cpp
        illum/mpi/agreement.cpp
        illum/mpi/frame_unit.cpp
        illum/mpi/tile_unit.cpp
        illum/mpi/tile_transfer.cpp
        illum/mpi/request_loop.cpp
        illum/mpi/job_abort.cpp
        illum/mpi/protocol.cpp)
    add_executable(illum_mpi ${ILLUM_PROGRAM_SOURCES})
    set_target_properties(illum_mpi PROPERTIES OUTPUT_NAME illum-mpi
        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
    target_link_libraries(illum_mpi PRIVATE illum_layer_mpi illum_app illum_warnings)
endif()

# The tests' helpers (running the command line, reading PNGs, the memory maps), built for the
# tests that link them.
illum_layer(testing ARCHIVE LINKS illum_layer_output SOURCES
    illum/testing/run_command.cpp
    illum/testing/png.cpp
    illum/testing/memory_maps.cpp)
set_target_properties(illum_layer_testing illum_testing PROPERTIES EXCLUDE_FROM_ALL ON)
target_compile_definitions(illum_layer_testing PRIVATE ILLUM_CLI_PATH="$<TARGET_FILE:illum_cli>")
