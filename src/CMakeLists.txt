configure_file(illum/version.h.in ${PROJECT_BINARY_DIR}/generated/illum/version.h @ONLY)

add_library(illum STATIC
    illum/util/error.cpp
    illum/shading/terms.cpp
    illum/shading/optics.cpp
    illum/shading/depth_cue.cpp
    illum/shading/validate.cpp
    illum/shading/probe.cpp
    illum/io/yaml_reader.cpp
    illum/io/model_yaml.cpp
    illum/io/probe_yaml.cpp
    illum/io/breakdown_json.cpp
)
add_library(illum::illum ALIAS illum)
target_include_directories(illum PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
target_link_libraries(illum
    PUBLIC glm::glm nlohmann_json::nlohmann_json yaml-cpp fmt::fmt illum_options
    PRIVATE illum_warnings)

add_executable(illum_cli
    illum/app/main.cpp
    illum/app/cli.cpp
    illum/app/eval_command.cpp
    illum/app/flag_values.cpp
)
set_target_properties(illum_cli PROPERTIES OUTPUT_NAME illum RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(illum_cli PRIVATE illum CLI11::CLI11 illum_warnings)
