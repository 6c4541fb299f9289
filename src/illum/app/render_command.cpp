// SPDX-License-Identifier: Apache-2.0
#include "illum/app/render_command.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "illum/app/exit_codes.h"
#include "illum/app/scene_loading.h"
#include "illum/image/aov.h"
#include "illum/output/image_io.h"
#include "illum/render/limits.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"

namespace illum::app {

void addSceneFlags(CLI::App& cmd, SceneFlags& f) {
    cmd.add_option("scene", f.scene,
                   "Scene file (YAML) or a Wavefront OBJ model; none: the lecture's sphere grid");
    cmd.add_option("--scene", f.overlay,
                   "With an OBJ model: a scene file whose values replace the generated scene's "
                   "(camera, lights, materials, model, output; its objects are added)")
        ->type_name("FILE");
    cmd.add_option("--set", f.overrides,
                   "Override a scene value, key.path=value (repeatable), e.g. "
                   "--set materials.shiny.n=200 --set lights.0.intensity=2");
    // Each is an override of the scene's output, validated like the file's own value.
    const auto intoOptional = [&cmd](const char* name, std::optional<int>& target,
                                     const char* help) {
        cmd.add_option_function<int>(
               name, [&target](const int& value) { target = value; }, help)
            ->type_name("INT");
    };
    intoOptional("--width", f.width, "Image width in pixels (overrides output.width)");
    intoOptional("--height", f.height, "Image height in pixels (overrides output.height)");
    intoOptional("--samples", f.samples,
                 "Samples per pixel, a square k*k: 1, 4, 9, ... (overrides output.samples)");
}

CLI::App* addRenderCommand(CLI::App& app, RenderFlags& f) {
    CLI::App* cmd = app.add_subcommand(
        "render",
        "Render a scene to an image (.png, .exr or .pfm).\n"
        "Examples:\n"
        "  illum render -o grid.png                       # the lecture's sphere grid\n"
        "  illum render examples/lecture/phong-vs-blinn.yaml -o pb.png --width 960 --height 540\n"
        "  illum render scene.yaml -o out.exr --set materials.shiny.n=200 --samples 4\n"
        "  illum render model.obj -o model.png            # framed, lit, MTL materials");
    addSceneFlags(*cmd, f.scene);
    cmd->add_option("-o,--output", f.output, "Output image (default: <scene name>.png)");
    cmd->add_option("--threads", f.threads, "Worker threads (default: every core)")
        ->check(CLI::Range(1, 1024));
    cmd->add_flag("-q,--quiet", f.quiet, "No progress bar and no closing line");
    cmd->add_option("--aov", f.aovs,
                    fmt::format("Per-term images beside the main one, comma-separated: {} "
                                "(out.png -> out.diffuse.exr, ...)",
                                fmt::join(namesOf<Aov>(), ", ")));
    cmd->add_option("--aov-format", f.aovFormat,
                    "Format of the AOV images: exr (default), png, pfm")
        ->check(CLI::IsMember({"exr", "png", "pfm"}));
    cmd->add_flag("--aov-layers", f.aovLayers,
                  "Write the AOVs as layers of one multi-layer EXR (out.aovs.exr)");
    cmd->add_option("--only", f.only,
                    "Render one term alone, as the lecture's figures show it (= --set "
                    "model.terms=[TERM])")
        ->check(CLI::IsMember({"ambient", "diffuse", "specular"}));
    cmd->add_option("--max-size", f.maxSize,
                    "The largest image side allowed, in pixels (default 16384; at most 65536)")
        ->check(CLI::Range(1, 65536));
    cmd->add_option_function<double>(
           "--max-memory", [&f](const double& mib) { f.maxMemoryMiB = mib; },
           "Refuse renders estimated to need more memory than this, in MiB (default: 80% of "
           "the available memory)")
        ->type_name("MIB")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--allow-long", f.allowLong,
                  "Run a render estimated to take over an hour (refused otherwise)");
    return cmd;
}

namespace {

class ProgressBar {
  public:
    explicit ProgressBar(bool enabled)
        : enabled_(enabled && ::isatty(2)), start_(std::chrono::steady_clock::now()) {}
    ~ProgressBar() {
        if (shown_) std::fputs("\r\033[K", stderr);
    }
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    void update(double fraction) {
        if (!enabled_) return;
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        if (elapsed < 1.0 && !shown_) return;  // only for renders longer than about a second
        shown_ = true;
        const int width = 40;
        const int filled = static_cast<int>(fraction * width);
        const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
        fmt::print(stderr, "\r[{:=<{}}{: <{}}] {:3.0f}%  {:.1f}s left", "", filled, "",
                   width - filled, fraction * 100.0, eta);
        std::fflush(stderr);
    }

  private:
    bool enabled_;
    bool shown_ = false;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace

namespace {

// "out.png" + "diffuse" + "exr" → "out.diffuse.exr".
std::string aovPath(const std::string& output, const std::string& name, const std::string& ext) {
    const std::filesystem::path p(output);
    return (p.parent_path() / (p.stem().string() + "." + name + "." + ext)).string();
}

// Ctrl-C and SIGTERM during a render: the handler only raises the renderer's cancel flag
// (lock-free, so async-signal-safe); the render stops at the next tile and nothing is
// written under the output name.
std::atomic<bool> cancelRender{false};
std::atomic<int> stopSignal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

extern "C" void onStopSignal(int signal) {
    stopSignal.store(signal);
    cancelRender.store(true);
}

// Installs the handlers for its lifetime.
class StopSignals {
  public:
    StopSignals() {
        struct sigaction action {};
        action.sa_handler = onStopSignal;
        sigemptyset(&action.sa_mask);
        sigaction(SIGINT, &action, &oldInt_);
        sigaction(SIGTERM, &action, &oldTerm_);
    }
    ~StopSignals() {
        sigaction(SIGINT, &oldInt_, nullptr);
        sigaction(SIGTERM, &oldTerm_, nullptr);
    }
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

  private:
    struct sigaction oldInt_ {};
    struct sigaction oldTerm_ {};
};

}  // namespace

int runRender(const RenderFlags& f) {
    std::vector<Aov> aovs;
    if (!f.aovs.empty()) {
        std::stringstream list(f.aovs);
        for (std::string name; std::getline(list, name, ',');) {
            const auto aov = parseAov(name);
            if (!aov) {
                fmt::print(stderr, "illum render: error: --aov: unknown AOV '{}' (expected {})\n",
                           name, fmt::join(namesOf<Aov>(), ", "));
                return kExitUsage;
            }
            aovs.push_back(*aov);
        }
    }
    if (f.aovLayers && aovs.empty()) {
        fmt::print(stderr, "illum render: error: --aov-layers: needs --aov\n");
        return kExitUsage;
    }
    SceneFlags sceneFlags = f.scene;
    if (!f.only.empty()) sceneFlags.overrides.push_back("model.terms=[" + f.only + "]");
    int exitCode = kExitOk;
    std::optional<SceneDescription> description = loadScene(sceneFlags, "render", exitCode);
    if (!description) return exitCode;
    const std::string output = f.output.empty() ? description->name + ".png" : f.output;
    try {
        imageFormatFor(output);
    } catch (const Error& e) {
        fmt::print(stderr, "illum render: error: -o: {}\n", e.message());
        return kExitUsage;
    }
    const std::filesystem::path parent = std::filesystem::path(output).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent)) {
        fmt::print(stderr, "illum render: error: -o: the folder '{}' does not exist\n",
                   parent.string());
        return kExitOutput;
    }
    // Limits, before anything large is allocated (docs/errors.md, "Limits").
    {
        const OutputSettings& out = description->output;
        if (out.width > f.maxSize || out.height > f.maxSize) {
            fmt::print(stderr,
                       "illum render: error: {}x{} pixels exceeds the largest side allowed, {} "
                       "(--max-size to allow more)\n",
                       out.width, out.height, f.maxSize);
            return kExitUsage;
        }
        const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
        const int threads = f.threads > 0 ? f.threads : static_cast<int>(cores);
        const ResourceEstimate cost =
            estimateRender(*description, out.width, out.height, out.samples,
                           static_cast<int>(aovs.size()), threads);
        const double available = static_cast<double>(availableMemory());
        const double limit = f.maxMemoryMiB ? *f.maxMemoryMiB * 1024.0 * 1024.0 : 0.8 * available;
        if (limit > 0.0 && static_cast<double>(cost.bytes) > limit) {
            fmt::print(stderr,
                       "illum render: error: the render needs about {:.1f} MiB, more than the "
                       "{:.1f} MiB {}\n",
                       static_cast<double>(cost.bytes) / 1048576.0, limit / 1048576.0,
                       f.maxMemoryMiB ? "--max-memory allows"
                                      : "allowed (80% of the available memory; --max-memory "
                                        "MIB to change)");
            return kExitBadInput;
        }
        if (cost.seconds > 3600.0) {
            const std::string estimate =
                fmt::format("about {:.1f} hours ({:.3g} rays at most on {} threads)",
                            cost.seconds / 3600.0, static_cast<double>(cost.rays), threads);
            if (!f.allowLong) {
                fmt::print(stderr,
                           "illum render: error: the render could take {}; --allow-long runs "
                           "it anyway (Ctrl-C stops it)\n",
                           estimate);
                return kExitUsage;
            }
            fmt::print(stderr, "illum render: this could take {}; Ctrl-C stops it\n", estimate);
        }
    }
    const Encoding encoding = description->output.encoding;
    const StopSignals signals;
    try {
        const Scene scene(std::move(*description));
        ProgressBar bar(!f.quiet);
        RenderOptions options;
        options.cancel = &cancelRender;
        options.threads = f.threads;
        options.progress = [&bar](double fraction) { bar.update(fraction); };
        options.aovs = aovs;
        RenderStats stats;
        Image image;
        std::vector<Image> aovImages;
        renderInto(scene, image, options, &stats, &aovImages);
        if (cancelRender.load()) throw Error("interrupted");
        const auto writeStart = std::chrono::steady_clock::now();
        writeImage(image, output, encoding);
        if (f.aovLayers) {
            std::vector<std::pair<std::string, const Image*>> layers{{"", &image}};
            for (std::size_t i = 0; i < aovs.size(); ++i)
                layers.emplace_back(aovName(aovs[i]), &aovImages[i]);
            writeExrLayers(layers, aovPath(output, "aovs", "exr"));
        } else {
            for (std::size_t i = 0; i < aovs.size(); ++i) {
                Image& aov = aovImages[i];
                Encoding aovEncoding = encoding;
                if (f.aovFormat == "png") prepareAovForPng(aovs[i], aov, aovEncoding);
                writeImage(aov, aovPath(output, aovName(aovs[i]), f.aovFormat), aovEncoding);
            }
        }
        const double writeSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - writeStart).count();
        if (!f.quiet) {
            const SceneDescription& d = scene.description();
            fmt::print(
                stderr,
                "illum: {}x{}, {} spp, rendered in {:.1f} ms ({:.1f} Mrays/s), written in "
                "{:.1f} ms -> {}\n",
                d.output.width, d.output.height, d.output.samples, stats.seconds * 1e3,
                static_cast<double>(stats.primaryRays + stats.shadowRays) / stats.seconds * 1e-6,
                writeSeconds * 1e3, output);
        }
    } catch (const Error& e) {
        if (cancelRender.load()) {
            const int signal = stopSignal.load();
            fmt::print(stderr, "\nillum render: {}: stopped, nothing written\n",
                       signal == SIGTERM ? "terminated" : "interrupted");
            return signal == SIGTERM ? kExitTerminated : kExitInterrupted;
        }
        fmt::print(stderr, "illum render: {}\n", e.what());
        return e.location().file == output ? kExitOutput : kExitBadInput;
    }
    return kExitOk;
}

}  // namespace illum::app
