// SPDX-License-Identifier: Apache-2.0
#include "illum/app/render_parts.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "illum/app/exit_codes.h"
#include "illum/app/frame_sequence.h"
#include "illum/output/image_io.h"
#include "illum/render/limits.h"

namespace illum::app {

// Ctrl-C and SIGTERM during a render: the handler only raises the renderer's cancel flag
// (lock-free, so async-signal-safe); the render stops at the next tile and nothing is
// written under the output name.
std::atomic<bool> cancelRender{false};
std::atomic<int> stopSignal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

namespace {

extern "C" void onStopSignal(int signal) {
    stopSignal.store(signal);
    cancelRender.store(true);
}

}  // namespace

StopSignals::StopSignals() {
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &oldInt_);
    sigaction(SIGTERM, &action, &oldTerm_);
}

StopSignals::~StopSignals() {
    sigaction(SIGINT, &oldInt_, nullptr);
    sigaction(SIGTERM, &oldTerm_, nullptr);
}

int stoppedExit(const char* what) {
    const int signal = stopSignal.load();
    fmt::print(stderr, "\nillum render: {}: stopped, {}\n",
               signal == SIGTERM ? "terminated" : "interrupted", what);
    return signal == SIGTERM ? kExitTerminated : kExitInterrupted;
}

ProgressBar::ProgressBar(bool enabled)
    : enabled_(enabled && ::isatty(2)), start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
    if (shown_) std::fputs("\r\033[K", stderr);
}

void ProgressBar::update(double fraction, const std::string& label) {
    if (!enabled_) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (elapsed < 1.0 && !shown_) return;  // only for work longer than about a second
    shown_ = true;
    const int width = 40;
    const int filled = static_cast<int>(fraction * width);
    const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    fmt::print(stderr, "\r{}{}[{:=<{}}{: <{}}] {:3.0f}%  {:.1f}s left", label,
               label.empty() ? "" : " ", "", filled, "", width - filled, fraction * 100.0, eta);
    std::fflush(stderr);
}

std::string outputOf(const RenderFlags& f, const AnimatedScene& scene) {
    if (!f.output.empty()) return f.output;
    const std::string name =
        std::filesystem::path(f.scene.scene.empty() ? "phong-grid.yaml" : f.scene.scene)
            .stem()
            .string();
    return name + (scene.animated() && !f.scene.time ? ".webp" : ".png");
}

std::optional<std::vector<Aov>> parseAovFlag(const std::string& list) {
    std::vector<Aov> aovs;
    if (list.empty()) return aovs;
    std::stringstream names(list);
    for (std::string name; std::getline(names, name, ',');) {
        const auto aov = parseAov(name);
        if (!aov) {
            fmt::print(stderr, "illum render: error: --aov: unknown AOV '{}' (expected {})\n", name,
                       fmt::join(namesOf<Aov>(), ", "));
            return std::nullopt;
        }
        aovs.push_back(*aov);
    }
    return aovs;
}

LoadLimits loadLimitsOf(const RenderFlags& f) {
    LoadLimits limits;
    const double available = static_cast<double>(availableMemory());
    limits.maxBytes = static_cast<std::uint64_t>(f.maxMemoryMiB ? *f.maxMemoryMiB * 1024.0 * 1024.0
                                                                : 0.8 * available);
    limits.maxBytesSource =
        f.maxMemoryMiB ? "--max-memory allows"
                       : "allowed (80% of the available memory; --max-memory MIB to change)";
    limits.cancel = &cancelRender;
    return limits;
}

std::optional<int> checkLimits(const SceneDescription& description, const RenderFlags& f,
                               int aovCount, int frames) {
    const OutputSettings& out = description.output;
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
        estimateRender(description, out.width, out.height, out.samples, aovCount, threads);
    const double limit = static_cast<double>(loadLimitsOf(f).maxBytes);
    // Frames in flight: the one rendering and the one being written.
    const double bytes = static_cast<double>(cost.bytes) * (frames > 1 ? 2.0 : 1.0);
    if (limit > 0.0 && bytes > limit) {
        fmt::print(stderr,
                   "illum render: error: the render needs about {:.1f} MiB, more than the "
                   "{:.1f} MiB {}\n",
                   bytes / 1048576.0, limit / 1048576.0,
                   f.maxMemoryMiB ? "--max-memory allows"
                                  : "allowed (80% of the available memory; --max-memory "
                                    "MIB to change)");
        return kExitBadInput;
    }
    const double seconds = cost.seconds * frames;
    if (seconds > 3600.0) {
        const std::string estimate =
            frames > 1 ? fmt::format(
                             "about {:.1f} hours ({} frames of {:.3g} rays at most on {} "
                             "threads)",
                             seconds / 3600.0, frames, static_cast<double>(cost.rays), threads)
                       : fmt::format("about {:.1f} hours ({:.3g} rays at most on {} threads)",
                                     seconds / 3600.0, static_cast<double>(cost.rays), threads);
        if (!f.allowLong) {
            fmt::print(stderr,
                       "illum render: error: the render could take {}; --allow-long runs "
                       "it anyway (Ctrl-C stops it)\n",
                       estimate);
            return kExitUsage;
        }
        fmt::print(stderr, "illum render: this could take {}; Ctrl-C stops it\n", estimate);
    }
    return std::nullopt;
}

std::string aovPath(const std::string& output, const std::string& name, const std::string& ext) {
    const std::filesystem::path p(output);
    return (p.parent_path() / (p.stem().string() + "." + name + "." + ext)).string();
}

void writeImageAndAovs(const Image& image, std::vector<Image>& aovImages,
                       const std::vector<Aov>& aovs, const std::string& output, Encoding encoding,
                       const RenderFlags& f, bool fastPng) {
    writeImage(image, output, encoding, fastPng);
    if (f.aovLayers) {
        std::vector<std::pair<std::string, const Image*>> layers{{"", &image}};
        for (std::size_t i = 0; i < aovs.size(); ++i)
            layers.emplace_back(aovName(aovs[i]), &aovImages[i]);
        writeExrLayers(layers, aovPath(output, "aovs", "exr"));
        return;
    }
    for (std::size_t i = 0; i < aovs.size(); ++i) {
        Image& aov = aovImages[i];
        Encoding aovEncoding = encoding;
        if (f.aovFormat == "png") prepareAovForPng(aovs[i], aov, aovEncoding);
        writeImage(aov, aovPath(output, aovName(aovs[i]), f.aovFormat), aovEncoding);
    }
}

std::vector<std::string> outputFiles(const std::string& output, const std::vector<Aov>& aovs,
                                     const RenderFlags& f) {
    std::vector<std::string> files{output};
    if (f.aovLayers && !aovs.empty()) {
        files.push_back(aovPath(output, "aovs", "exr"));
    } else {
        for (const Aov aov : aovs) files.push_back(aovPath(output, aovName(aov), f.aovFormat));
    }
    return files;
}

std::optional<OutputPlan> planOutput(const RenderFlags& f, const AnimatedScene& scene,
                                     const std::vector<Aov>& aovs, const char* program,
                                     int& exitCode, std::string* message) {
    OutputPlan plan;
    plan.output = outputOf(f, scene);
    const std::string& output = plan.output;
    const auto fail = [&](int code, const std::string& text) -> std::optional<OutputPlan> {
        const std::string line = fmt::format("{} render: error: {}", program, text);
        if (message) {
            *message = line;
        } else {
            fmt::print(stderr, "{}\n", line);
        }
        exitCode = code;
        return std::nullopt;
    };
    const bool pattern = isFramePattern(output);
    plan.video = videoFormatFor(output);
    plan.animation = pattern || plan.video.has_value();
    if (pattern) {
        if (const std::string error = framePatternError(output); !error.empty())
            return fail(kExitUsage, "-o: " + error);
    }
    if (!plan.video) {
        try {
            imageFormatFor(pattern ? framePath(output, 0) : output);
        } catch (const Error& e) {
            return fail(kExitUsage, "-o: " + e.message());
        }
    }
    const std::filesystem::path parent = std::filesystem::path(output).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent))
        return fail(kExitOutput,
                    fmt::format("-o: the folder '{}' does not exist", parent.string()));
    if (f.scene.time && plan.animation)
        return fail(
            kExitUsage,
            fmt::format("--time renders one instant: -o names one image, not '{}'", output));
    if (!plan.animation && (!f.frames.empty() || f.skipExisting))
        return fail(kExitUsage,
                    fmt::format("{}: for frames (-o f-####.png) or a video (.webp, .mp4, .webm)",
                                f.frames.empty() ? "--skip-existing" : "--frames"));
    if (f.quality && !plan.video)
        return fail(kExitUsage, "--quality: for a video (.webp, .mp4, .webm)");
    const AnimationSettings& animation = scene.animation();
    if (!plan.animation) {
        if (scene.animated() && !f.scene.time)
            return fail(kExitUsage,
                        fmt::format("-o '{}' is one image, and the scene is animated ({} "
                                    "frames): name frames with '#' (f-####.png), a video (.webp, "
                                    ".mp4, .webm), or one instant with --time T",
                                    output, animation.frameCount()));
        plan.time = f.scene.time.value_or(0.0);
        return plan;
    }
    FrameRange range{0, animation.frameCount() - 1, 1};
    if (!f.frames.empty()) {
        std::string error;
        const std::optional<FrameRange> parsed =
            parseFrameRange(f.frames, animation.frameCount(), error);
        if (!parsed) return fail(kExitUsage, "--frames: " + error);
        range = *parsed;
    }
    if (plan.video && f.skipExisting)
        return fail(kExitUsage,
                    "--skip-existing: for frames (-o f-####.png); a video is written whole");
    if (plan.video && !aovs.empty())
        return fail(kExitUsage, "--aov: for frames (-o f-####.png), not a video");
    plan.step = range.step;
    plan.frames = range.frames();
    plan.wanted = plan.frames.size();
    if (f.skipExisting) {
        std::erase_if(plan.frames, [&](int k) {
            for (const std::string& file : outputFiles(framePath(output, k), aovs, f))
                if (!std::filesystem::exists(file)) return false;
            return true;
        });
    }
    return plan;
}

}  // namespace illum::app
