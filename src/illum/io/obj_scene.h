// SPDX-License-Identifier: Apache-2.0
#pragma once

// The scene `illum render model.obj` renders without a scene file (docs/obj-mtl.md): the
// model framed from a three-quarter view, a headlight and a key light, and the MTL's
// materials written out as scene materials so that --set and an overlay scene can change them.

#include <string>
#include <vector>

#include "illum/io/animated_scene.h"
#include "illum/io/model_reader.h"
#include "illum/io/obj_reader.h"
#include "illum/scene/scene_description.h"

namespace illum {

/// The generated scene for `model` (read from `objPath`) as scene-file YAML.
std::string objSceneText(const std::string& objPath, const ObjModel& model);

/// Loads `objPath` with its generated scene under `overlayPath` (a scene file, "" for none)
/// and `overrides`, as loadSceneWithDefaults merges them.
SceneDescription loadObjScene(const std::string& objPath, const std::string& overlayPath,
                              const std::vector<std::string>& overrides = {});

/// The same as an animated scene (the overlay may have keys), holding the model.
AnimatedScene loadAnimatedObjScene(const std::string& objPath, const std::string& overlayPath,
                                   const std::vector<std::string>& overrides = {});

/// The generated scene (under the overlay, with the overrides) as YAML text (exportSceneString).
std::string exportObjScene(const std::string& objPath, const std::string& overlayPath,
                           const std::vector<std::string>& overrides = {});

/// True for a path ending in .obj (any case).
bool isObjPath(const std::string& path);

}  // namespace illum
