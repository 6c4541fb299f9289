# SPDX-License-Identifier: Apache-2.0
# The readers' sources (the io layer, src/CMakeLists.txt).
set(ILLUM_IO_SOURCES
    illum/io/yaml_reader.cpp
    illum/io/model_yaml.cpp
    illum/io/probe_yaml.cpp
    illum/io/scene_yaml.cpp
    illum/io/scene_yaml_objects.cpp
    illum/io/scene_yaml_settings.cpp
    illum/io/scene_yaml_overrides.cpp
    illum/io/animated_scene.cpp
    illum/io/obj_reader.cpp
    illum/io/obj_tokenizer.cpp
    illum/io/obj_statements.cpp
    illum/io/obj_assembly.cpp
    illum/io/file_bytes.cpp
    illum/io/load_limits.cpp
    illum/io/text_encoding.cpp
    illum/io/mtl_reader.cpp
    illum/io/texture_cache.cpp
    illum/io/obj_scene.cpp
    illum/io/assimp_reader.cpp
    illum/io/assimp_header_checks.cpp
    illum/io/assimp_sandbox.cpp
    illum/io/assimp_model.cpp
    illum/io/assimp_materials.cpp
    illum/io/model_transfer.cpp
    illum/io/pfm_reader.cpp)
