# Unit tests sit beside the code as *_test.cpp and link only into this binary. CI builds them
# in the asan preset (they run there under ASan + UBSan) and not again in the ci preset.
option(ILLUM_BUILD_UNIT_TESTS "Build and run the gtest unit tests (illum_tests)" ON)
if(ILLUM_BUILD_UNIT_TESTS)
add_executable(illum_tests
    ${PROJECT_SOURCE_DIR}/src/illum/shading/terms_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/shading/optics_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/shading/lanes_parity_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/shading/depth_cue_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/shading/probe_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/io/probe_yaml_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/io/scene_yaml_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/render_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/golden_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/output/image_io_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/app/render_cli_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/explain_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/aov_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/whitted_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/mesh_render_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/render/obj_scene_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/api/document_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/output/svg_plot_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/io/obj_reader_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/app/explain_cli_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/app/eval_cli_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/serve/viewer_api_test.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/testing/run_command.cpp
    ${PROJECT_SOURCE_DIR}/src/illum/testing/png.cpp
)
target_link_libraries(illum_tests PRIVATE illum_internal illum_serve GTest::gtest_main PkgConfig::SPNG OpenEXR::OpenEXR
    illum_warnings)
target_compile_definitions(illum_tests PRIVATE
    ILLUM_CLI_PATH="$<TARGET_FILE:illum_cli>"
    ILLUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(illum_tests illum_cli)
gtest_discover_tests(illum_tests DISCOVERY_TIMEOUT 60)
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

# The guided tour (docs/make-tour) and the gallery script run, into a scratch folder.
add_test(NAME docs.make-tour
    COMMAND bash -c "out=$(mktemp -d) && ${PROJECT_SOURCE_DIR}/docs/make-tour $<TARGET_FILE:illum_cli> \"$out\" >/dev/null && test $(ls \"$out\"/tour/*.png | wc -l) -eq 10 && grep -q '## Atmospheric attenuation' \"$out\"/tour.md && grep -q 'specular_R = f_att' \"$out\"/tour.md && ! grep -q 'error' \"$out\"/tour.md && rm -rf \"$out\"")

# The Python module against the command line (pytest), from the build tree.
if(ILLUM_HAVE_PYTHON)
    add_test(NAME python.pytest
        COMMAND ${ILLUM_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests
        WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(python.pytest PROPERTIES ENVIRONMENT
        "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ILLUM_CLI=$<TARGET_FILE:illum_cli>;ILLUM_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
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

# The browser viewer end to end: playwright-core (npm ci --prefix tests/web, which
# scripts/setup.sh test runs) driving Debian's /usr/bin/chromium against `illum serve`.
# Not under the sanitizers: it tests the page, and the server's own tests run there.
find_program(ILLUM_NODE node)
if(ILLUM_NODE AND NOT ILLUM_SANITIZE)
    add_test(NAME web.viewer
        COMMAND ${ILLUM_NODE} --test ${PROJECT_SOURCE_DIR}/tests/web/viewer.test.mjs
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/web)
    set_tests_properties(web.viewer PROPERTIES TIMEOUT 300
        ENVIRONMENT "ILLUM_CLI=$<TARGET_FILE:illum_cli>")
endif()
