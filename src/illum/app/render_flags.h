// SPDX-License-Identifier: Apache-2.0
#pragma once

// The values of `illum render`'s flags (render_command.h adds the flags themselves), apart
// from the argument parser so that the code using them does not parse CLI11's headers.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace illum::app {

/// Flags shared by every command that loads a scene (render, explain, serve).
struct SceneFlags {
    std::string scene;                   ///< empty: the embedded lecture figure; or an .obj
    std::string overlay;                 ///< --scene: a scene file over an OBJ's own scene
    std::vector<std::string> overrides;  ///< --set path=value
    std::optional<int> width;            ///< absent: the scene's own
    std::optional<int> height;
    std::optional<int> samples;
    bool adaptive = false;       ///< --adaptive (render): output.adaptive=true
    std::optional<double> time;  ///< --time: the instant of an animated scene (render, explain)
    /// Overrides made by other flags, after --set: ("path=value", the words an error names
    /// it by, e.g. "--rows materials.m.n=abc").
    std::vector<std::pair<std::string, std::string>> flagOverrides;
};

struct RenderFlags {
    SceneFlags scene;
    std::string output;
    int threads = 0;
    bool quiet = false;
    std::string aovs;                    ///< "ambient,diffuse,..."
    std::string aovFormat = "exr";       ///< exr | png | pfm
    bool aovLayers = false;              ///< one multi-layer EXR instead of a file per AOV
    std::string only;                    ///< ambient | diffuse | specular
    int maxSize = 16384;                 ///< --max-size: the largest image side allowed
    std::optional<double> maxMemoryMiB;  ///< --max-memory; default: 80 % of the available
    bool allowLong = false;              ///< --allow-long: run renders estimated over an hour
    std::string frames;                  ///< --frames A:B[:STEP]: some frames of an animation
    bool skipExisting = false;           ///< --skip-existing: frames already written are kept
    std::optional<int> quality;          ///< --quality: lossy video (0-100); lossless WebP else
};

}  // namespace illum::app
