// SPDX-License-Identifier: Apache-2.0
// Adaptive anti-aliasing's quality and time (reported in bench/README.md): for
// scene S1, the refraction example and the OBJ example, the RMSE in 8-bit sRGB codes against
// a 16×16-sample reference, and the render time, at 1 spp, uniform 4 and 16 spp and adaptive
// (output.adaptive at its defaults); medians of interleaved rounds, 2 threads.
//
//   adaptive_bench SOURCE_DIR [ROUNDS] [S1|refraction|obj ...] [--thresholds T,T...]
//       (--thresholds: also adaptive at each of those output.adaptive_threshold values)
//   adaptive_bench SOURCE_DIR --profile ROUNDS SCENE CONFIG   (renders one of the samplings
//       ROUNDS times and nothing else, for a profiler; CONFIG 0-3 in the table's order)
//   adaptive_bench SOURCE_DIR --frames N SCENE CONFIG   (prints "render_ms=<median over N
//       frames after one warm-up>", as bench/llvmpipe_s1 does for its frames)

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "illum/image/srgb.h"
#include "illum/io/scene_yaml.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"

namespace {

struct Config {
    std::string name;
    std::vector<std::string> overrides;
};

std::vector<Config>& configs() {
    static std::vector<Config> all = {
        {"1 spp", {"output.samples=1", "output.adaptive=false"}},
        {"uniform 4 spp", {"output.samples=4", "output.adaptive=false"}},
        {"uniform 16 spp", {"output.samples=16", "output.adaptive=false"}},
        {"adaptive", {"output.samples=1", "output.adaptive=true"}},
    };
    return all;
}

// --thresholds 8,16: an adaptive row for each threshold, after the default's.
void addThresholds(const std::string& list) {
    for (std::size_t at = 0; at <= list.size();) {
        std::size_t end = list.find(',', at);
        if (end == std::string::npos) end = list.size();
        const std::string t = list.substr(at, end - at);
        if (!t.empty())
            configs().push_back(
                {"adaptive, threshold " + t,
                 {"output.samples=1", "output.adaptive=true", "output.adaptive_threshold=" + t}});
        at = end + 1;
    }
}

illum::SceneDescription load(const std::string& root, const std::string& scene,
                             const std::vector<std::string>& overrides) {
    if (scene == "S1")
        return illum::loadSceneString(illum::defaultSceneText(), "phong-grid.yaml", overrides);
    if (scene == "refraction")
        return illum::loadSceneFile(root + "/examples/lecture/refraction.yaml", overrides);
    return illum::loadSceneFile(root + "/examples/obj/illum-models.yaml", overrides);
}

// The root mean square difference of two images' 8-bit sRGB codes, over every channel.
double rmse8(const illum::Image& a, const illum::Image& b) {
    const std::vector<std::uint8_t> x = illum::toRgb8(a, illum::Encoding::srgb);
    const std::vector<std::uint8_t> y = illum::toRgb8(b, illum::Encoding::srgb);
    double sum = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double d = static_cast<double>(x[i]) - static_cast<double>(y[i]);
        sum += d * d;
    }
    return std::sqrt(sum / static_cast<double>(x.size()));
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: adaptive_bench SOURCE_DIR [ROUNDS] [S1|refraction|obj ...]\n");
        return 2;
    }
    const std::string root = argv[1];
    if (argc == 6 && (std::string(argv[2]) == "--profile" || std::string(argv[2]) == "--frames")) {
        const illum::Scene scene(load(root, argv[4], configs().at(std::stoul(argv[5])).overrides));
        illum::RenderOptions options;
        options.threads = 2;
        illum::Image image;
        const int frames = std::max(1, std::atoi(argv[3]));
        if (std::string(argv[2]) == "--profile") {
            for (int i = 0; i < frames; ++i) illum::renderInto(scene, image, options);
            return 0;
        }
        illum::renderInto(scene, image, options);  // warm-up
        std::vector<double> ms;
        for (int i = 0; i < frames; ++i) {
            const auto start = std::chrono::steady_clock::now();
            illum::renderInto(scene, image, options);
            ms.push_back(
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count());
        }
        fmt::print("render_ms={:.1f}\n", median(ms));
        return 0;
    }
    const int rounds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
    std::vector<std::string> scenes;
    for (int i = 3; i < argc; ++i) {
        if (std::string(argv[i]) == "--thresholds" && i + 1 < argc) {
            addThresholds(argv[++i]);
            continue;
        }
        scenes.emplace_back(argv[i]);
    }
    if (scenes.empty()) scenes = {"S1", "refraction", "obj"};
    illum::RenderOptions options;
    options.threads = 2;

    fmt::print("| scene | sampling | RMSE (8-bit sRGB) | render (ms) | time / 1 spp | refined |\n");
    fmt::print("|---|---|---|---|---|---|\n");
    for (const std::string& name : scenes) {
        const illum::Scene reference(load(root, name, {"output.samples=256"}));
        const illum::Image truth = illum::render(reference, options);
        std::vector<illum::Scene> built;
        for (const Config& c : configs()) built.emplace_back(load(root, name, c.overrides));
        std::vector<std::vector<double>> ms(built.size());
        std::vector<illum::Image> images(built.size());
        std::vector<illum::RenderStats> stats(built.size());
        for (std::size_t i = 0; i < built.size(); ++i)  // warm-up
            illum::renderInto(built[i], images[i], options, &stats[i]);
        for (int round = 0; round < rounds; ++round) {
            for (std::size_t i = 0; i < built.size(); ++i) {
                const auto start = std::chrono::steady_clock::now();
                illum::renderInto(built[i], images[i], options, &stats[i]);
                ms[i].push_back(std::chrono::duration<double, std::milli>(
                                    std::chrono::steady_clock::now() - start)
                                    .count());
            }
        }
        const double base = median(ms[0]);
        const illum::OutputSettings& out = built[0].description().output;
        for (std::size_t i = 0; i < built.size(); ++i) {
            const double t = median(ms[i]);
            const double refined = 100.0 * static_cast<double>(stats[i].refinedPixels) /
                                   (static_cast<double>(out.width) * out.height);
            fmt::print("| {} {}x{} | {} | {:.3f} | {:.1f} | {:.2f} | {} |\n", name, out.width,
                       out.height, configs()[i].name, rmse8(images[i], truth), t, t / base,
                       configs()[i].overrides[1] == "output.adaptive=true"
                           ? fmt::format("{:.1f}%", refined)
                           : "");
        }
        std::fflush(stdout);
    }
    return 0;
}
