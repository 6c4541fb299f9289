// SPDX-License-Identifier: Apache-2.0
#include "illum/app/explain_command.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "illum/app/exit_codes.h"
#include "illum/app/flag_values.h"
#include "illum/app/scene_loading.h"
#include "illum/output/breakdown_json.h"
#include "illum/output/explain_format.h"
#include "illum/render/explain.h"

namespace illum::app {

CLI::App* addExplainCommand(CLI::App& app, ExplainFlags& f) {
    CLI::App* cmd = app.add_subcommand(
        "explain",
        "Explain one pixel: the object hit, N, L, V, R, H, f_att and every term per channel,\n"
        "written as the lecture writes it with the numbers substituted.\n"
        "Examples:\n"
        "  illum explain --pixel 1256,836                 # the n = 27, ks = 0.5 highlight of the "
        "grid\n"
        "  illum explain examples/lecture/depth-cue.yaml --pixel 400,225 --json\n"
        "  illum explain examples/lecture/exercise-motion.yaml --time 2 --pixel 320,180   # P");
    addSceneFlags(*cmd, f.scene);
    addTimeFlag(*cmd, f.scene);
    cmd->add_option("--pixel", f.pixel, "Pixel X,Y (x from the left, y from the top)")->required();
    cmd->add_flag("--json", f.json, "Print JSON instead of text");
    addLangFlag(*cmd, f.lang);
    return cmd;
}

namespace {

bool parsePixel(const std::string& text, int& x, int& y) {
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos) return false;
    const auto parse = [](std::string_view s, int& out) {
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
        return ec == std::errc() && end == s.data() + s.size();
    };
    const std::string_view all(text);
    return parse(all.substr(0, comma), x) && parse(all.substr(comma + 1), y);
}

}  // namespace

int runExplain(const ExplainFlags& f) {
    int x = 0, y = 0;
    if (!parsePixel(f.pixel, x, y)) {
        fmt::print(stderr, "illum explain: error: --pixel: expected X,Y, got '{}'\n", f.pixel);
        return kExitUsage;
    }
    int exitCode = kExitOk;
    std::optional<SceneDescription> description = loadScene(f.scene, "explain", exitCode);
    if (!description) return exitCode;
    const int width = description->output.width;
    const int height = description->output.height;
    if (x < 0 || y < 0 || x >= width || y >= height) {
        fmt::print(stderr, "illum explain: error: --pixel: ({}, {}) is outside the {}x{} image\n",
                   x, y, width, height);
        return kExitUsage;
    }
    try {
        const Scene scene(std::move(*description));
        const PixelExplanation e = explainPixel(scene, x, y);
        if (f.json) {
            fmt::print("{}\n", dumpJson(explanationJson(scene.description(), e)));
        } else {
            fmt::print("{}", explanationText(scene.description(), e, langOf(f.lang)));
        }
    } catch (const Error& e) {
        fmt::print(stderr, "illum explain: {}\n", e.what());
        return kExitBadInput;
    }
    return kExitOk;
}

}  // namespace illum::app
