#include "illum/app/render_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "illum/app/exit_codes.h"
#include "illum/app/scene_loading.h"
#include "illum/io/image_io.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"

namespace illum::app {

void addSceneFlags(CLI::App& cmd, SceneFlags& f) {
    cmd.add_option("scene", f.scene, "Scene file (YAML); none: the lecture's sphere grid");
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
        "  illum render scene.yaml -o out.exr --set materials.shiny.n=200 --samples 4");
    addSceneFlags(*cmd, f.scene);
    cmd->add_option("-o,--output", f.output, "Output image (default: <scene name>.png)");
    cmd->add_option("--threads", f.threads, "Worker threads (default: every core)")
        ->check(CLI::Range(1, 1024));
    cmd->add_flag("-q,--quiet", f.quiet, "No progress bar and no closing line");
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

int runRender(const RenderFlags& f) {
    int exitCode = kExitOk;
    std::optional<SceneDescription> description = loadScene(f.scene, "render", exitCode);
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
    const Encoding encoding = description->output.encoding;
    try {
        const Scene scene(std::move(*description));
        ProgressBar bar(!f.quiet);
        RenderOptions options;
        options.threads = f.threads;
        options.progress = [&bar](double fraction) { bar.update(fraction); };
        RenderStats stats;
        const Image image = render(scene, options, &stats);
        const auto writeStart = std::chrono::steady_clock::now();
        writeImage(image, output, encoding);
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
        fmt::print(stderr, "illum render: {}\n", e.what());
        return e.location().file == output ? kExitOutput : kExitBadInput;
    }
    return kExitOk;
}

}  // namespace illum::app
