configure_file(illum/version.h.in ${PROJECT_BINARY_DIR}/generated/illum/version.h @ONLY)
# The lecture's sphere grid, embedded so that `illum render` with no scene renders it.
set(ILLUM_DEFAULT_SCENE_FILE ${PROJECT_SOURCE_DIR}/examples/lecture/phong-grid.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ILLUM_DEFAULT_SCENE_FILE})
file(READ ${ILLUM_DEFAULT_SCENE_FILE} ILLUM_DEFAULT_SCENE)
configure_file(illum/io/default_scene.cpp.in ${PROJECT_BINARY_DIR}/generated/default_scene.cpp @ONLY)

add_library(illum STATIC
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
)
add_library(illum::illum ALIAS illum)
target_include_directories(illum PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
target_link_libraries(illum
    PUBLIC glm::glm nlohmann_json::nlohmann_json yaml-cpp fmt::fmt embree TBB::tbb illum_options
    PRIVATE PkgConfig::SPNG PkgConfig::STB OpenEXR::OpenEXR tinyobjloader::tinyobjloader
            illum_warnings)

add_executable(illum_cli
    illum/app/main.cpp
    illum/app/cli.cpp
    illum/app/eval_command.cpp
    illum/app/flag_values.cpp
    illum/app/render_command.cpp
    illum/app/explain_command.cpp
    illum/app/scene_loading.cpp
)
set_target_properties(illum_cli PROPERTIES OUTPUT_NAME illum RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(illum_cli PRIVATE illum CLI11::CLI11 illum_warnings)
