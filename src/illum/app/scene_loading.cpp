#include "illum/app/scene_loading.h"

#include <cstdio>

#include <fmt/format.h>

#include "illum/app/exit_codes.h"
#include "illum/io/scene_yaml.h"

namespace illum::app {

std::optional<SceneDescription> loadScene(const SceneFlags& flags, const char* command,
                                          int& exitCode) {
    std::vector<std::string> overrides = flags.overrides;
    // --width, --height and --samples are overrides like any other, validated the same way.
    if (flags.width) overrides.push_back(fmt::format("output.width={}", flags.width));
    if (flags.height) overrides.push_back(fmt::format("output.height={}", flags.height));
    if (flags.samples) overrides.push_back(fmt::format("output.samples={}", flags.samples));
    try {
        if (flags.scene.empty())
            return loadSceneString(defaultSceneText(), "phong-grid.yaml", overrides);
        return loadSceneFile(flags.scene, overrides);
    } catch (const Error& e) {
        if (isOverrideError(e)) {
            fmt::print(stderr, "illum {}: {}\n", command, e.what());
            exitCode = kExitUsage;
        } else {
            fmt::print(stderr, "{}\n", e.what());
            exitCode = kExitBadInput;
        }
        return std::nullopt;
    }
}

}  // namespace illum::app
