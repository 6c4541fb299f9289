// SPDX-License-Identifier: Apache-2.0
#include "illum/app/scene_loading.h"

#include <algorithm>
#include <cstdio>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "illum/app/exit_codes.h"
#include "illum/app/render_parts.h"
#include "illum/io/load_limits.h"
#include "illum/io/obj_scene.h"
#include "illum/io/scene_yaml.h"

namespace illum::app {

namespace {

// What was approximated or ignored, once each.
void printWarnings(const SceneDescription& scene) {
    std::vector<std::string> seen;
    for (const Warning& w : scene.warnings) {
        std::string line = toString(w);
        if (std::find(seen.begin(), seen.end(), line) != seen.end()) continue;
        fmt::print(stderr, "{}\n", line);
        seen.push_back(std::move(line));
    }
}

}  // namespace

namespace {

// The overrides of `flags`: its --set, then --width, --height, --samples and --adaptive as
// overrides like
// any other, validated the same way; `flagOf` maps each of the latter to its flag.
std::vector<std::string> overridesOf(const SceneFlags& flags,
                                     std::vector<std::pair<std::string, std::string>>* flagOf) {
    std::vector<std::string> overrides = flags.overrides;
    for (const auto& [spec, flag] : flags.flagOverrides) {
        overrides.push_back(spec);
        if (flagOf) flagOf->emplace_back("--set " + spec, flag);
    }
    for (const auto& [flag, key, value] : {std::tuple{"--width", "output.width", flags.width},
                                           {"--height", "output.height", flags.height},
                                           {"--samples", "output.samples", flags.samples}}) {
        if (!value) continue;
        overrides.push_back(fmt::format("{}={}", key, *value));
        if (flagOf) flagOf->emplace_back("--set " + overrides.back(), flag);
    }
    if (flags.adaptive) {
        overrides.emplace_back("output.adaptive=true");
        if (flagOf) flagOf->emplace_back("--set " + overrides.back(), "--adaptive");
    }
    return overrides;
}

// A message for standard error, or for `message` where the caller collects it.
void say(const std::string& text, std::string* message) {
    if (message) {
        *message = text;
    } else {
        fmt::print(stderr, "{}\n", text);
    }
}

// Reports a loading error: one caused by an override (or a flag made one) is a usage error
// naming it, any other the file's.
int reportError(const Error& e, const SceneFlags& flags, const char* command,
                std::string* message) {
    if (dynamic_cast<const LoadInterrupted*>(&e)) return stoppedExit("nothing written");
    if (!isOverrideError(e)) {
        say(e.what(), message);
        return kExitBadInput;
    }
    std::vector<std::pair<std::string, std::string>> flagOf;
    (void)overridesOf(flags, &flagOf);
    const auto it = std::find_if(flagOf.begin(), flagOf.end(),
                                 [&](const auto& f) { return f.first == e.location().file; });
    if (it != flagOf.end()) {
        say(fmt::format("illum {}: error: {}: {}", command, it->second, e.message()), message);
    } else {
        say(fmt::format("illum {}: {}", command, e.what()), message);
    }
    return kExitUsage;
}

}  // namespace

std::optional<AnimatedScene> loadAnimatedScene(const SceneFlags& flags, const char* command,
                                               int& exitCode, std::string* message) {
    if (!flags.overlay.empty() && !isModelPath(flags.scene)) {
        say(fmt::format("illum {}: error: --scene: only with a model file (OBJ, glTF, PLY, ...; "
                        "the scene file is the "
                        "positional argument otherwise)",
                        command),
            message);
        exitCode = kExitUsage;
        return std::nullopt;
    }
    const std::vector<std::string> overrides = overridesOf(flags, nullptr);
    try {
        return flags.scene.empty()
                   ? AnimatedScene::fromString(defaultSceneText(), "phong-grid.yaml", overrides)
               : isModelPath(flags.scene)
                   ? loadAnimatedObjScene(flags.scene, flags.overlay, overrides)
                   : AnimatedScene::fromFile(flags.scene, overrides);
    } catch (const Error& e) {
        exitCode = reportError(e, flags, command, message);
        return std::nullopt;
    }
}

std::optional<SceneDescription> sceneAt(const AnimatedScene& scene, const SceneFlags& flags,
                                        double time, const char* command, int& exitCode, bool warn,
                                        std::string* message) {
    const AnimationSettings& a = scene.animation();
    if (!(time >= 0.0 && time <= a.duration)) {
        say(fmt::format("illum {}: error: --time: {} s is outside {}", command, time,
                        scene.animated() ? fmt::format("the animation, [0, {}] s", a.duration)
                                         : std::string("a still scene (only 0)")),
            message);
        exitCode = kExitUsage;
        return std::nullopt;
    }
    try {
        SceneDescription description = scene.at(time);
        if (warn) printWarnings(description);
        return description;
    } catch (const Error& e) {
        exitCode = reportError(e, flags, command, message);
        return std::nullopt;
    }
}

std::optional<SceneDescription> loadScene(const SceneFlags& flags, const char* command,
                                          int& exitCode) {
    const std::optional<AnimatedScene> scene = loadAnimatedScene(flags, command, exitCode);
    if (!scene) return std::nullopt;
    return sceneAt(*scene, flags, flags.time.value_or(0.0), command, exitCode, true);
}

}  // namespace illum::app
