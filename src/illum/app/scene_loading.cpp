// SPDX-License-Identifier: Apache-2.0
#include "illum/app/scene_loading.h"

#include <algorithm>
#include <cstdio>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "illum/app/exit_codes.h"
#include "illum/io/obj_scene.h"
#include "illum/io/scene_yaml.h"

namespace illum::app {

std::optional<SceneDescription> loadScene(const SceneFlags& flags, const char* command,
                                          int& exitCode) {
    std::vector<std::string> overrides = flags.overrides;
    // --width, --height and --samples are overrides like any other, validated the same way;
    // their errors name the flag.
    std::vector<std::pair<std::string, std::string>> flagOf;
    for (const auto& [flag, key, value] : {std::tuple{"--width", "output.width", flags.width},
                                           {"--height", "output.height", flags.height},
                                           {"--samples", "output.samples", flags.samples}}) {
        if (!value) continue;
        overrides.push_back(fmt::format("{}={}", key, *value));
        flagOf.emplace_back("--set " + overrides.back(), flag);
    }
    try {
        if (!flags.overlay.empty() && !isObjPath(flags.scene)) {
            fmt::print(stderr,
                       "illum {}: error: --scene: only with an OBJ model (the scene file is the "
                       "positional argument otherwise)\n",
                       command);
            exitCode = kExitUsage;
            return std::nullopt;
        }
        SceneDescription scene =
            flags.scene.empty() ? loadSceneString(defaultSceneText(), "phong-grid.yaml", overrides)
            : isObjPath(flags.scene) ? loadObjScene(flags.scene, flags.overlay, overrides)
                                     : loadSceneFile(flags.scene, overrides);
        // What was approximated or ignored, once each.
        std::vector<std::string> seen;
        for (const Warning& w : scene.warnings) {
            std::string line = toString(w);
            if (std::find(seen.begin(), seen.end(), line) != seen.end()) continue;
            fmt::print(stderr, "{}\n", line);
            seen.push_back(std::move(line));
        }
        return scene;
    } catch (const Error& e) {
        if (isOverrideError(e)) {
            const auto it = std::find_if(flagOf.begin(), flagOf.end(), [&](const auto& f) {
                return f.first == e.location().file;
            });
            if (it != flagOf.end()) {
                fmt::print(stderr, "illum {}: error: {}: {}\n", command, it->second, e.message());
            } else {
                fmt::print(stderr, "illum {}: {}\n", command, e.what());
            }
            exitCode = kExitUsage;
        } else {
            fmt::print(stderr, "{}\n", e.what());
            exitCode = kExitBadInput;
        }
        return std::nullopt;
    }
}

}  // namespace illum::app
