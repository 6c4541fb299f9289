// SPDX-License-Identifier: Apache-2.0
#include "illum/app/render_command.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <sstream>
#include <system_error>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "illum/app/exit_codes.h"
#include "illum/app/frame_sequence.h"
#include "illum/app/render_parts.h"
#include "illum/app/scene_loading.h"
#include "illum/image/aov.h"
#include "illum/output/image_io.h"
#include "illum/output/video_writer.h"
#include "illum/render/limits.h"
#include "illum/render/renderer.h"
#include "illum/render/tile_rows.h"
#include "illum/scene/scene.h"
#include "illum/util/error.h"
#include "illum/util/huge_pages.h"

namespace illum::app {

void addSceneFlags(CLI::App& cmd, SceneFlags& f) {
    cmd.add_option(
        "scene", f.scene,
        "Scene file (YAML) or a model (.obj, .gltf, .glb, .ply, .stl, .dae, .fbx, .3ds, .off); "
        "none: the lecture's sphere grid");
    cmd.add_option("--scene", f.overlay,
                   "With a model: a scene file whose values replace the generated scene's "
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
    cmd->add_flag("--adaptive", f.scene.adaptive,
                  "Adaptive anti-aliasing: 1 sample per pixel, then --samples (9 if 1) where "
                  "neighbours differ (= --set output.adaptive=true)");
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
    addTimeFlag(*cmd, f.scene);
    cmd->add_option("--frames", f.frames,
                    "Render frames A to B (inclusive) of an animation, every STEP-th: A:B[:STEP]")
        ->type_name("A:B[:STEP]");
    cmd->add_flag("--skip-existing", f.skipExisting,
                  "Keep the frames already written (a stopped run resumes)");
    cmd->add_option("--quality", f.quality,
                    "Lossy video quality, 0-100 (default: lossless WebP; ffmpeg's default)")
        ->check(CLI::Range(0, 100));
    return cmd;
}

void addTimeFlag(CLI::App& cmd, SceneFlags& f) {
    cmd.add_option_function<double>(
           "--time", [&f](const double& t) { f.time = t; },
           "The instant of an animated scene, in seconds (docs/animation.md)")
        ->type_name("T");
}

namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

// A still PNG without AOVs is encoded on a thread of its own beside the render, each row as
// soon as its tiles are done (the tiles handed out top to bottom): PNG's encoder takes one
// core for a row at a time, which it used to take alone after the render, the other core
// idle at the end of the process (measured in bench/). The same bytes,
// written by the render's thread once the render is complete and not stopped.
struct PngBesideRender {
    PngBesideRender(int width, int height) : rows(width, height) {}
    PngBesideRender(const PngBesideRender&) = delete;
    PngBesideRender& operator=(const PngBesideRender&) = delete;
    // Stopped and joined on every way out (a render that throws leaves rows unfinished).
    ~PngBesideRender() {
        rows.stop();
        if (encoder.joinable()) encoder.join();
    }
    void start(const Image& image, Encoding encoding) {
        encoder = std::thread([this, &image, encoding] {
            try {
                bytes = pngBytesAsRendered(image, encoding,
                                           [this](int y) { return rows.waitForRow(y); });
            } catch (...) {
                error = std::current_exception();
            }
        });
    }
    // After the render: waits for the encoder, then writes the file; rethrows its error.
    void finish(const std::string& output) {
        encoder.join();
        if (error) std::rethrow_exception(error);
        writeFileBytes(output, bytes);
    }

    TileRowsInOrder rows;
    std::thread encoder;
    std::string bytes;
    std::exception_ptr error;
};

bool pngBesideRender(const std::string& output, const std::vector<Aov>& aovs,
                     const SceneDescription& d) {
    if (!aovs.empty() || d.output.adaptive) return false;  // adaptive: two passes over the tiles
    try {
        return imageFormatFor(output) == ImageFormat::png;
    } catch (const Error&) {
        return false;  // writeImage says why
    }
}

// A still image: the scene at `--time` (0 without it) into `output`. `readStart`: when the
// scene's reading began, for the closing line.
int renderStill(const RenderFlags& f, const AnimatedScene& animated, const std::vector<Aov>& aovs,
                const std::string& output, std::chrono::steady_clock::time_point readStart) {
    int exitCode = kExitOk;
    std::optional<SceneDescription> description =
        sceneAt(animated, f.scene, f.scene.time.value_or(0.0), "render", exitCode, true);
    if (!description) return exitCode;
    if (const auto refused = checkLimits(*description, f, static_cast<int>(aovs.size()), 1))
        return *refused;
    const Encoding encoding = description->output.encoding;
    const StopSignals signals;
    try {
        const double readMs = millisecondsSince(readStart);
        const auto buildStart = std::chrono::steady_clock::now();
        const Scene scene(std::move(*description));
        const double buildMs = millisecondsSince(buildStart);
        ProgressBar bar(!f.quiet);
        RenderOptions options;
        options.cancel = &cancelRender;
        options.threads = f.threads;
        options.progress = [&bar](double fraction) { bar.update(fraction); };
        options.aovs = aovs;
        RenderStats stats;
        Image image;
        std::vector<Image> aovImages;
        std::optional<PngBesideRender> png;
        if (const SceneDescription& d = scene.description(); pngBesideRender(output, aovs, d)) {
            image = Image(d.output.width, d.output.height);
            png.emplace(d.output.width, d.output.height);
            try {
                png->start(image, encoding);
                options.nextTile = [&png] { return png->rows.nextTile(); };
                options.tileDone = [&png](int tile) { png->rows.tileDone(tile); };
            } catch (const std::system_error&) {
                png.reset();  // no thread to be had: written after the render, as before
            }
        }
        renderInto(scene, image, options, &stats, &aovImages);
        if (cancelRender.load()) throw Error("interrupted");
        // With the PNG encoded beside the render: what is left of it once the render is done.
        const auto writeStart = std::chrono::steady_clock::now();
        if (png)
            png->finish(output);
        else
            writeImageAndAovs(image, aovImages, aovs, output, encoding, f);
        const double writeMs = millisecondsSince(writeStart);
        if (!f.quiet) {
            const SceneDescription& d = scene.description();
            const double pixels = static_cast<double>(d.output.width) * d.output.height;
            const std::string spp =
                d.output.adaptive
                    ? fmt::format("adaptive 1{} or {} spp ({:.1f}% refined)",
                                  adaptiveStaged(d.output.samples)
                                      ? fmt::format(", {}", kAdaptiveFirstStage)
                                      : "",
                                  adaptiveRefinedSamples(d.output.samples),
                                  100.0 * static_cast<double>(stats.refinedPixels) / pixels)
                    : fmt::format("{} spp", d.output.samples);
            fmt::print(
                stderr,
                "illum: {}x{}, {}, read in {:.1f} ms, built in {:.1f} ms, rendered in {:.1f} ms "
                "({:.1f} Mrays/s), written in {:.1f} ms -> {}\n",
                d.output.width, d.output.height, spp, readMs, buildMs, stats.seconds * 1e3,
                static_cast<double>(stats.primaryRays + stats.shadowRays) / stats.seconds * 1e-6,
                writeMs, output);
        }
    } catch (const Error& e) {
        if (cancelRender.load()) return stoppedExit("nothing written");
        fmt::print(stderr, "illum render: {}\n", e.what());
        return e.location().file == output ? kExitOutput : kExitBadInput;
    }
    return kExitOk;
}

}  // namespace

int runRender(const RenderFlags& f) {
    const std::optional<std::vector<Aov>> aovs = parseAovFlag(f.aovs);
    if (!aovs) return kExitUsage;
    // Without --frames most likely one image, a process on fresh memory: on huge pages only
    // where fresh ones pay (util/huge_pages.h).
    try {
        if (f.frames.empty() && !freshHugePagesPay()) stopAskingForHugePages();
    } catch (const Error& e) {
        fmt::print(stderr, "illum render: {}\n", e.what());
        return kExitBadInput;
    }
    if (f.aovLayers && aovs->empty()) {
        fmt::print(stderr, "illum render: error: --aov-layers: needs --aov\n");
        return kExitUsage;
    }
    SceneFlags sceneFlags = f.scene;
    if (!f.only.empty()) sceneFlags.overrides.push_back("model.terms=[" + f.only + "]");
    int exitCode = kExitOk;
    std::optional<AnimatedScene> scene;
    const auto readStart = std::chrono::steady_clock::now();
    {
        // A model's read checks the memory its file's size implies first, and stops on Ctrl-C.
        const StopSignals signals;
        const ScopedLoadLimits limits(loadLimitsOf(f));
        scene = loadAnimatedScene(sceneFlags, "render", exitCode);
    }
    if (!scene) return exitCode;
    const std::optional<OutputPlan> plan = planOutput(f, *scene, *aovs, "illum", exitCode);
    if (!plan) return exitCode;
    if (plan->animation) return runFrames(f, *scene, *aovs, *plan);
    return renderStill(f, *scene, *aovs, plan->output, readStart);
}

}  // namespace illum::app
