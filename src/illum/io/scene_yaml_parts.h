// SPDX-License-Identifier: Apache-2.0
#pragma once

// The pieces of the scene reader (an internal header of the io layer), shared by its files:
// scene_yaml_objects.cpp (objects and shapes), scene_yaml_settings.cpp (camera, model, output),
// scene_yaml_overrides.cpp (--set, defaults under an overlay, export) and scene_yaml.cpp (the
// top-level loader, scene_yaml.h).

#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "illum/io/yaml_reader.h"
#include "illum/scene/scene_description.h"

namespace illum::scene_yaml {

/// An Error with `message` at `node` unless `ok`.
void require(bool ok, const YAML::Node& node, const yaml::Source& file, const std::string& message);

/// `path` as written in `file`: relative paths are taken from the file's folder.
std::string resolvePath(const yaml::Source& file, const std::string& path);

/// The index of the material called `name`, or −1.
int materialIndex(const SceneDescription& scene, const std::string& name);

/// One entry of `objects` (a sphere, plane, box, mesh file, inline mesh or generated shape);
/// OBJ materials and warnings go into `scene`.
ObjectDescription readObject(const YAML::Node& node, SceneDescription& scene,
                             const yaml::Source& file);

CameraDescription readCamera(const YAML::Node& node, const yaml::Source& file);
/// The `model` mapping into `scene` (its options, shading, viewer, shadows, max_depth).
void readModel(const YAML::Node& node, SceneDescription& scene, const yaml::Source& file);
OutputSettings readOutput(const YAML::Node& node, const yaml::Source& file);

/// Grafts each of `file`'s overrides ("a.b.0.c=value") onto the tree, in order.
void applyOverrides(const YAML::Node& root, const yaml::Source& file);
/// Adds `defaults`' keys that `target` lacks, mapping by mapping; at the top (`top`), the
/// defaults' objects go before the target's.
void mergeDefaults(YAML::Node target, const YAML::Node& defaults, bool top);
/// The tree (its overrides applied) with file paths made absolute, as YAML text; changes
/// the tree's paths.
std::string exportTree(const YAML::Node& root, const yaml::Source& file);

/// The top-level `ambient`, `background` or `ior` (`key`) into `scene`.
void readTopLevelValue(const std::string& key, const YAML::Node& node, SceneDescription& scene,
                       const yaml::Source& file);
/// The scene mapping `root` (overrides already applied, no keyed values left) into a scene.
SceneDescription readSceneTree(const YAML::Node& root, const yaml::Source& file);
/// The source of diagnostics for `text` read as `name` with `overrides`.
yaml::Source textSource(const std::string& text, const std::string& name,
                        const std::vector<std::string>& overrides);
/// The file name's stem, a scene's name.
std::string stem(const std::string& path);
/// The overlay file (none: "") merged over the generated defaults, overrides not yet
/// applied, and the source its marks refer to.
std::pair<YAML::Node, yaml::Source> withDefaults(const std::string& defaults,
                                                 const std::string& defaultsName,
                                                 const std::string& overlayPath,
                                                 const std::vector<std::string>& overrides);

}  // namespace illum::scene_yaml
