# SPDX-License-Identifier: Apache-2.0
# Unit tests sit beside the code as *_test.cpp and link only into this binary. CI builds them
# in the asan preset (they run there under ASan + UBSan) and not again in the ci preset.
option(ILLUM_BUILD_UNIT_TESTS "Build and run the gtest unit tests (illum_tests)" ON)
if(ILLUM_BUILD_UNIT_TESTS)
add_executable(illum_tests
    ${PROJECT_SOURCE_DIR}/src/illum/shading/terms_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/shading/optics_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/shading/lanes_parity_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/math/lanes_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/image/srgb_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/edge_mask_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/shading/depth_cue_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/shading/probe_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/io/probe_yaml_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/io/scene_yaml_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/io/animated_scene_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/render_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/primary_spheres_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/golden_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/isa_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/output/image_io_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/app/render_cli_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/app/animation_cli_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/explain_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/aov_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/adaptive_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/whitted_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/mesh_render_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/scene/instancing_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/scene/scene_use_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/obj_scene_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/api/document_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/output/svg_plot_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/output/video_writer_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/io/obj_reader_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/util/huge_pages_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/util/child_process_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/io/assimp_reader_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/io/assimp_textures_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/io/model_transfer_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/points_lines_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/app/explain_cli_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/app/eval_cli_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/app/grid_cli_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/app/eval_figure_cli_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/output/figure_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/app/i18n_cli_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/i18n/catalog_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/serve/viewer_api_test.cpp
)
# The tests see every layer: those below app through it, and the tests' helpers.
target_link_libraries(illum_tests PRIVATE illum_app illum_testing GTest::gtest_main PkgConfig::SPNG
    PkgConfig::WEBP OpenEXR::OpenEXR illum_warnings)
target_compile_definitions(illum_tests PRIVATE
    ILLUM_CLI_PATH="$<TARGET_FILE:illum_cli>"
    ILLUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(illum_tests illum_cli)
# The texts are English unless a test asks for another language (the environment's language
# is the default of --lang, LANGUAGE before the locale's variables).
gtest_discover_tests(illum_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT LANGUAGE=en)
endif()

# The files built for AVX2 and AVX-512 define only their own symbols (cmake/check_isa_symbols.cmake
# says why). Their entry points are flattened, which GCC honours when it optimises.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT ILLUM_SANITIZE AND CMAKE_NM)
    add_test(NAME isa.symbols
        COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
            "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:illum_layer_scene>,|>|$<JOIN:$<TARGET_OBJECTS:illum_layer_render>,|>"
            -P ${PROJECT_SOURCE_DIR}/cmake/check_isa_symbols.cmake)
endif()

# The programs' big allocations on huge pages (src/illum/app/big_allocations.cpp), linked into a
# test program as into `illum`, with the assimp child's heap on huge pages
# (util/huge_pages.h, growHeapOnHugePages), in every build but the sanitizers' (which replace
# the allocation functions themselves, so neither does anything there); and `illum` and
# `illum-mpi` define them.
if(NOT ILLUM_SANITIZE AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
    add_executable(illum_big_allocations_test
        ${PROJECT_SOURCE_DIR}/src/illum/app/big_allocations_test.cpp
        ${PROJECT_SOURCE_DIR}/src/illum/app/big_allocations.cpp
        ${PROJECT_SOURCE_DIR}/src/illum/testing/memory_maps.cpp
        ${PROJECT_SOURCE_DIR}/src/illum/util/huge_pages.cpp
        ${PROJECT_SOURCE_DIR}/src/illum/util/error.cpp)
    # Only these objects, not libillum's: the include roots of their layers, without linking them.
    target_include_directories(illum_big_allocations_test PRIVATE
        ${PROJECT_BINARY_DIR}/layers/app ${PROJECT_BINARY_DIR}/layers/testing
        ${PROJECT_BINARY_DIR}/layers/util)
    target_link_libraries(illum_big_allocations_test PRIVATE GTest::gtest_main TBB::tbb
        fmt::fmt illum_options illum_warnings)
    add_test(NAME alloc.big-blocks COMMAND illum_big_allocations_test)
    if(CMAKE_NM)
        set(ILLUM_PROGRAMS $<TARGET_FILE:illum_cli>)
        if(TARGET illum_mpi)
            list(APPEND ILLUM_PROGRAMS $<TARGET_FILE:illum_mpi>)
        endif()
        add_test(NAME alloc.programs-define
            COMMAND sh -c "for p in \"$@\"; do for s in posix_memalign _Znwm _Znam; do \
                ${CMAKE_NM} -D --defined-only \"$p\" | grep -q \" T $s\$\" || \
                { echo \"$p does not define $s\"; exit 1; }; done; done" sh ${ILLUM_PROGRAMS})
    endif()
endif()

# Lint: the sources are clang-format clean and clang-tidy clean (naming, bugprone, performance).
if(CLANG_FORMAT AND ILLUM_LINT_TESTS)
    add_test(NAME lint.clang-format
        COMMAND ${CLANG_FORMAT} --dry-run -Werror ${ILLUM_ALL_SOURCES}
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
if(CLANG_TIDY AND ILLUM_LINT_TESTS)
    add_test(NAME lint.clang-tidy
        COMMAND ${PROJECT_SOURCE_DIR}/scripts/tidy.sh ${PROJECT_BINARY_DIR}
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(lint.clang-tidy PROPERTIES TIMEOUT 900)
endif()
# Comments say why, not how fast: no timing and no bench/ section title in a comment.
find_program(ILLUM_PERL perl)
if(ILLUM_PERL AND ILLUM_LINT_TESTS)
    add_test(NAME lint.comments
        COMMAND ${PROJECT_SOURCE_DIR}/tests/comment_figures.sh ${PROJECT_SOURCE_DIR})
endif()
# SIMD spelled through math/lanes.h outside math/ and the per-instruction-set files.
if(ILLUM_LINT_TESTS)
    add_test(NAME lint.intrinsics
        COMMAND ${PROJECT_SOURCE_DIR}/tests/intrinsics.sh ${PROJECT_SOURCE_DIR})
endif()

# The guided tour (docs/make-tour), in English and in Portuguese (docs/pt/tour.md, the same
# slides), run into a scratch folder.
add_test(NAME docs.make-tour
    COMMAND bash -c "out=$(mktemp -d) && ${PROJECT_SOURCE_DIR}/docs/make-tour $<TARGET_FILE:illum_cli> \"$out\" >/dev/null && test $(ls \"$out\"/tour/*.png | wc -l) -eq 26 && test -s \"$out\"/tour/fatt.svg && grep -q '## Atmospheric attenuation' \"$out\"/tour.md && grep -q 'specular_R = f_att' \"$out\"/tour.md && ! grep -q 'error' \"$out\"/tour.md && grep -q '## Atenuação atmosférica' \"$out\"/pt/tour.md && grep -q 'especular_R = f_att' \"$out\"/pt/tour.md && ! grep -q 'diffuse_R\\|ambient_R\\|error' \"$out\"/pt/tour.md && test $(grep -c '^## ' \"$out\"/pt/tour.md) -eq $(grep -c '^## ' \"$out\"/tour.md) && test $(ls \"$out\"/tour/*.pt.png | wc -l) -eq 8 && grep -q '(../tour/attenuations.pt.png)' \"$out\"/pt/tour.md && ! grep -q 'The same sphere without and with a specular term\\|needs fewer operations' \"$out\"/pt/tour.md && rm -rf \"$out\"")

# docs/pt/exercise.md quotes `illum eval --lang pt` as it prints now.
add_test(NAME docs.exercise-pt
    COMMAND ${PROJECT_SOURCE_DIR}/tests/docs_exercise_pt.sh $<TARGET_FILE:illum_cli>
            ${PROJECT_SOURCE_DIR})

# The message catalogue: every text the code and the page look up is in po/pt.po, translated.
find_program(ILLUM_XGETTEXT xgettext)
if(ILLUM_XGETTEXT)
    add_test(NAME i18n.msgids
        COMMAND ${PROJECT_SOURCE_DIR}/tests/i18n_msgids.sh ${PROJECT_SOURCE_DIR})
endif()

# The Python module against the command line (pytest), from the build tree.
if(ILLUM_HAVE_PYTHON)
    add_test(NAME python.pytest
        COMMAND ${ILLUM_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests
        WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(python.pytest PROPERTIES ENVIRONMENT
        "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ILLUM_CLI=$<TARGET_FILE:illum_cli>;ILLUM_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1;LANGUAGE=en")
    # The lecture notebook, executed headless by nbclient (its kernel is this same Debian
    # interpreter); skipped (77) where nbclient or ipykernel is missing.
    add_test(NAME python.notebook
        COMMAND ${ILLUM_PYTHON} ${PROJECT_SOURCE_DIR}/tests/notebook_test.py
                ${PROJECT_SOURCE_DIR}/examples/notebooks/lecture.ipynb
        WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(python.notebook PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
        ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;LANGUAGE=en;PYDEVD_DISABLE_FILE_VALIDATION=1")
endif()

# cmake --install, then an out-of-tree program against the package and through pkg-config
# (not for sanitizer builds: a consumer would need the sanitizers' runtime too).
if(NOT ILLUM_SANITIZE)
    add_test(NAME install.consumer
        COMMAND ${PROJECT_SOURCE_DIR}/tests/install_test.sh ${PROJECT_BINARY_DIR}
                ${PROJECT_SOURCE_DIR})
    set_tests_properties(install.consumer PROPERTIES TIMEOUT 600)
endif()

# The bad-input corpus: each file's exit code and message (tests/bad-inputs/EXPECTED).
add_test(NAME bad-inputs
    COMMAND ${PROJECT_SOURCE_DIR}/tests/bad_inputs.sh $<TARGET_FILE:illum_cli>
            ${PROJECT_SOURCE_DIR}/tests/bad-inputs)

# Under address-space limits from start-up to a render's needs: a clean refusal (a message,
# an exit code below 128, nothing written) or the image. Not under the sanitizers, whose
# shadow memory needs more address space than any such limit leaves.
if(NOT ILLUM_SANITIZE)
    add_test(NAME resource-limits
        COMMAND ${PROJECT_SOURCE_DIR}/tests/resource_limits.sh $<TARGET_FILE:illum_cli>)
endif()

# The browser viewer end to end: playwright-core (npm ci --prefix tests/web, which
# scripts/setup.sh test runs) driving Debian's /usr/bin/chromium against `illum serve`.
# Not under the sanitizers: it tests the page, and the server's own tests run there.
find_program(ILLUM_NODE node)
if(ILLUM_NODE AND NOT ILLUM_SANITIZE)
    add_test(NAME web.viewer
        COMMAND ${ILLUM_NODE} --test ${PROJECT_SOURCE_DIR}/tests/web/viewer.test.mjs
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/web)
    set_tests_properties(web.viewer PROPERTIES TIMEOUT 300
        ENVIRONMENT "ILLUM_CLI=$<TARGET_FILE:illum_cli>;LANGUAGE=en")
    # The page and the command line in Portuguese.
    add_test(NAME web.i18n
        COMMAND ${ILLUM_NODE} --test ${PROJECT_SOURCE_DIR}/tests/web/i18n.test.mjs
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/web)
    set_tests_properties(web.i18n PROPERTIES TIMEOUT 300
        ENVIRONMENT "ILLUM_CLI=$<TARGET_FILE:illum_cli>;LANGUAGE=en")
endif()
# The page's modules import one another without a circle, state.js nothing (read from the
# files: no browser).
if(ILLUM_NODE)
    add_test(NAME web.imports
        COMMAND ${ILLUM_NODE} --test ${PROJECT_SOURCE_DIR}/tests/web/imports.test.mjs)
endif()

# The layers run one way (CONTRIBUTING.md, "Layers"): for every layer and every layer it does
# not link, a probe that includes the other's header with the first one's include paths must
# not build, and one that includes a header of a layer it links must. The probes are
# EXCLUDE_FROM_ALL targets that tests/layers.sh builds.
set(ILLUM_LAYER_ORDER util i18n math shading image scene io render output api serve app testing)
set(ILLUM_LAYER_HEADER_util illum/util/error.h)
set(ILLUM_LAYER_HEADER_i18n illum/i18n/catalog.h)
set(ILLUM_LAYER_HEADER_math illum/math/vec.h)
set(ILLUM_LAYER_HEADER_shading illum/shading/terms.h)
set(ILLUM_LAYER_HEADER_image illum/image/image.h)
set(ILLUM_LAYER_HEADER_scene illum/scene/scene.h)
set(ILLUM_LAYER_HEADER_io illum/io/scene_yaml.h)
set(ILLUM_LAYER_HEADER_render illum/render/renderer.h)
set(ILLUM_LAYER_HEADER_output illum/output/image_io.h)
set(ILLUM_LAYER_HEADER_api illum/illum.h)
set(ILLUM_LAYER_HEADER_serve illum/serve/viewer_api.h)
set(ILLUM_LAYER_HEADER_app illum/app/cli.h)
set(ILLUM_LAYER_HEADER_testing illum/testing/png.h)
# What each layer may see: itself and the layers it links, directly or through others.
set(ILLUM_LAYER_SEES_util util)
set(ILLUM_LAYER_SEES_i18n i18n util)
set(ILLUM_LAYER_SEES_math math util)
set(ILLUM_LAYER_SEES_shading shading math util)
set(ILLUM_LAYER_SEES_image image math util)
set(ILLUM_LAYER_SEES_scene scene shading image math util)
set(ILLUM_LAYER_SEES_io io scene shading image math util)
set(ILLUM_LAYER_SEES_render render scene shading image math util)
set(ILLUM_LAYER_SEES_output output i18n render scene shading image math util)
set(ILLUM_LAYER_SEES_api api io output i18n render scene shading image math util)
set(ILLUM_LAYER_SEES_serve serve api io output i18n render scene shading image math util)
set(ILLUM_LAYER_SEES_app app serve api io output i18n render scene shading image math util)
set(ILLUM_LAYER_SEES_testing testing output i18n render scene shading image math util)
if(TARGET illum_layer_mpi)
    list(APPEND ILLUM_LAYER_ORDER mpi)
    set(ILLUM_LAYER_SEES_mpi mpi app serve api io output i18n render scene shading image math util)
    set(ILLUM_LAYER_HEADER_mpi illum/mpi/protocol.h)
endif()
set(ILLUM_LAYER_PROBES)
foreach(from ${ILLUM_LAYER_ORDER})
    foreach(to ${ILLUM_LAYER_ORDER})
        # A layer with no header (mpi, a program's sources) is probed only as the includer.
        if(NOT ILLUM_LAYER_HEADER_${to})
            continue()
        endif()
        list(FIND ILLUM_LAYER_SEES_${from} ${to} seen)
        if(seen GREATER -1)
            set(verdict builds)
        else()
            set(verdict fails)
        endif()
        set(probe ${PROJECT_BINARY_DIR}/layer-probes/${from}-includes-${to}.cpp)
        file(CONFIGURE OUTPUT ${probe} CONTENT "#include \"${ILLUM_LAYER_HEADER_${to}}\"\n")
        add_library(illum_layer_probe_${from}_${to} OBJECT EXCLUDE_FROM_ALL ${probe})
        target_link_libraries(illum_layer_probe_${from}_${to} PRIVATE illum_layer_${from})
        # Preprocessing is all it takes to find an include, and far cheaper than compiling.
        target_compile_options(illum_layer_probe_${from}_${to} PRIVATE -E)
        list(APPEND ILLUM_LAYER_PROBES "${from}:${to}:${verdict}:${ILLUM_LAYER_HEADER_${to}}")
    endforeach()
endforeach()
set(ILLUM_LAYER_PROBE_OBJECTS)
foreach(probe ${ILLUM_LAYER_PROBES})
    string(REPLACE ":" ";" parts ${probe})
    list(GET parts 0 from)
    list(GET parts 1 to)
    list(APPEND ILLUM_LAYER_PROBE_OBJECTS $<TARGET_OBJECTS:illum_layer_probe_${from}_${to}>)
endforeach()
add_custom_target(clean-layer-probes COMMAND ${CMAKE_COMMAND} -E rm -f ${ILLUM_LAYER_PROBE_OBJECTS}
    COMMAND_EXPAND_LISTS VERBATIM)
# Once, in the optimised build (the sanitizers add nothing to an include that is not found).
if(NOT ILLUM_SANITIZE)
    add_test(NAME layers.one-way
        COMMAND ${PROJECT_SOURCE_DIR}/tests/layers.sh ${PROJECT_BINARY_DIR} ${ILLUM_LAYER_PROBES})
    set_tests_properties(layers.one-way PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)
endif()

# illum-mpi under mpirun (2 and 3 ranks): outputs equal to one process's, byte for byte, and
# the faults (a rank that dies, a scene missing on one rank). Not under the sanitizers.
if(TARGET illum_mpi AND NOT ILLUM_SANITIZE)
    add_test(NAME mpi
        COMMAND ${PROJECT_SOURCE_DIR}/tests/mpi_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
    set_tests_properties(mpi PROPERTIES TIMEOUT 300)
endif()
