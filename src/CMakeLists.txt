configure_file(illum/version.h.in ${PROJECT_BINARY_DIR}/generated/illum/version.h @ONLY)
# The lecture's sphere grid, embedded so that `illum render` with no scene renders it.
set(ILLUM_DEFAULT_SCENE_FILE ${PROJECT_SOURCE_DIR}/examples/lecture/phong-grid.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ILLUM_DEFAULT_SCENE_FILE})
file(READ ${ILLUM_DEFAULT_SCENE_FILE} ILLUM_DEFAULT_SCENE)
configure_file(illum/io/default_scene.cpp.in ${PROJECT_BINARY_DIR}/generated/default_scene.cpp @ONLY)

set(ILLUM_LIBRARY_SOURCES
    illum/util/error.cpp
    illum/util/atomic_file.cpp
    illum/shading/terms.cpp
    illum/shading/optics.cpp
    illum/shading/depth_cue.cpp
    illum/shading/validate.cpp
    illum/shading/probe.cpp
    illum/io/yaml_reader.cpp
    illum/io/model_yaml.cpp
    illum/io/probe_yaml.cpp
    illum/io/breakdown_json.cpp
    illum/io/scene_yaml.cpp
    illum/io/image_io.cpp
    illum/io/svg_plot.cpp
    illum/io/obj_reader.cpp
    illum/io/obj_scene.cpp
    ${PROJECT_BINARY_DIR}/generated/default_scene.cpp
    illum/scene/camera.cpp
    illum/scene/scene.cpp
    illum/scene/mesh.cpp
    illum/scene/texture.cpp
    illum/render/coverage.cpp
    illum/render/image.cpp
    illum/render/explain.cpp
    illum/render/explain_format.cpp
    illum/render/hit.cpp
    illum/render/renderer.cpp
    illum/render/limits.cpp
    illum/api/document.cpp
)
# Compiled once (position-independent), linked into the static and the shared library.
add_library(illum_objects OBJECT ${ILLUM_LIBRARY_SOURCES})
set_target_properties(illum_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(illum_objects PUBLIC
    ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src ${PROJECT_BINARY_DIR}/generated)
set(ILLUM_PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp fmt::fmt embree TBB::tbb
    PkgConfig::SPNG PkgConfig::STB OpenEXR::OpenEXR tinyobjloader::tinyobjloader)
target_link_libraries(illum_objects PUBLIC glm::glm illum_options ${ILLUM_PRIVATE_DEPS}
    PRIVATE illum_warnings)

# The installed libraries (illum::illum shared, illum::illum_static): their interface is
# include/illum/illum.h and what it includes; Embree, oneTBB and yaml-cpp stay private.
add_library(illum STATIC $<TARGET_OBJECTS:illum_objects>)
add_library(illum_shared SHARED $<TARGET_OBJECTS:illum_objects>)
foreach(lib illum illum_shared)
    target_include_directories(${lib} PUBLIC
        $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
        $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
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

# In the tree: the static library with the internal headers and what they include (the
# command line, the tests, the benchmarks).
add_library(illum_internal INTERFACE)
target_link_libraries(illum_internal INTERFACE illum illum_options ${ILLUM_PRIVATE_DEPS})

# The viewer (`illum serve`): the JSON API and its HTTP server, with the page of web/ built in.
# Kept out of libillum so that the library does not depend on cpp-httplib.
set(ILLUM_WEB_FILES ${PROJECT_SOURCE_DIR}/web/index.html ${PROJECT_SOURCE_DIR}/web/app.js
    ${PROJECT_SOURCE_DIR}/web/style.css)
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/generated/web_assets.cpp
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${PROJECT_BINARY_DIR}/generated/web_assets.cpp
            "-DFILES=${ILLUM_WEB_FILES}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_web.cmake
    DEPENDS ${ILLUM_WEB_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_web.cmake
    COMMENT "Embedding the viewer's page (web/)" VERBATIM)
add_library(illum_serve STATIC
    illum/serve/viewer_api.cpp
    illum/serve/server.cpp
    ${PROJECT_BINARY_DIR}/generated/web_assets.cpp)
target_link_libraries(illum_serve PUBLIC illum_internal PkgConfig::HTTPLIB PRIVATE illum_warnings)

add_executable(illum_cli
    illum/app/main.cpp
    illum/app/serve_command.cpp
    illum/app/cli.cpp
    illum/app/eval_command.cpp
    illum/app/flag_values.cpp
    illum/app/render_command.cpp
    illum/app/explain_command.cpp
    illum/app/scene_loading.cpp
)
set_target_properties(illum_cli PROPERTIES OUTPUT_NAME illum RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(illum_cli PRIVATE illum_internal illum_serve CLI11::CLI11 illum_warnings)
