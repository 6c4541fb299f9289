// SPDX-License-Identifier: Apache-2.0
// `illum render` for an animation (docs/animation.md): the frames --frames names, each the
// scene at t_k = k / fps built on the previous frame's geometry, rendered while the frame
// before is compressed and written by a second thread.

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "illum/app/exit_codes.h"
#include "illum/app/frame_sequence.h"
#include "illum/app/render_parts.h"
#include "illum/app/scene_loading.h"
#include "illum/output/video_writer.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"

namespace illum::app {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A rendered frame on its way to the file.
struct Frame {
    int number = 0;
    Image image;
    std::vector<Image> aovs;
};

// The writing thread: frames go in one at a time; one waits while the one before is being
// written, so that rendering and compressing overlap and at most three frames are in memory.
// Images come back through `recycle` so that frames after the first allocate nothing.
class FrameWriter {
  public:
    using WriteFn = std::function<void(Frame&)>;

    explicit FrameWriter(WriteFn write) : write_(std::move(write)), thread_([this] { run(); }) {}
    ~FrameWriter() { close(); }
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;

    // Queues `frame` (waiting while one is queued already); false once writing failed.
    bool push(Frame frame) {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [&] { return queue_.empty() || error_; });
        if (error_) return false;
        queue_.push_back(std::move(frame));
        changed_.notify_all();
        return true;
    }
    // An image to render into: one written already, or a new one.
    Frame recycled() {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (free_.empty()) return {};
        Frame f = std::move(free_.back());
        free_.pop_back();
        return f;
    }
    // Writes what is queued and stops the thread; the first error, if any, is rethrown.
    void close() {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            closed_ = true;
            changed_.notify_all();
        }
        if (thread_.joinable()) thread_.join();
    }
    std::exception_ptr error() const {
        const std::lock_guard<std::mutex> lock(mutex_);
        return error_;
    }
    int written() const {
        const std::lock_guard<std::mutex> lock(mutex_);
        return written_;
    }

  private:
    void run() {
        while (true) {
            Frame frame;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                changed_.wait(lock, [&] { return !queue_.empty() || closed_; });
                if (queue_.empty()) return;
                frame = std::move(queue_.front());
                queue_.pop_front();
                changed_.notify_all();
            }
            try {
                write_(frame);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(mutex_);
                error_ = std::current_exception();
                queue_.clear();
                changed_.notify_all();
                return;
            }
            const std::lock_guard<std::mutex> lock(mutex_);
            ++written_;
            free_.push_back(std::move(frame));
        }
    }

    WriteFn write_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Frame> queue_;
    std::vector<Frame> free_;
    std::exception_ptr error_;
    int written_ = 0;
    bool closed_ = false;
    std::thread thread_;  // last: started once the members above exist
};

int usageError(const std::string& message) {
    fmt::print(stderr, "illum render: error: {}\n", message);
    return kExitUsage;
}

}  // namespace

int runFrames(const RenderFlags& f, const AnimatedScene& scene, const std::vector<Aov>& aovs,
              const OutputPlan& plan) {
    const AnimationSettings& animation = scene.animation();
    const std::string& output = plan.output;
    const std::optional<VideoFormat>& video = plan.video;
    const std::vector<int>& frames = plan.frames;
    if (frames.empty()) {
        if (!f.quiet)
            fmt::print(stderr, "illum: all {} frames are written already -> {}\n", plan.wanted,
                       output);
        return kExitOk;
    }

    int exitCode = kExitOk;
    std::optional<SceneDescription> first =
        sceneAt(scene, f.scene, animation.timeOf(frames.front()), "render", exitCode, true);
    if (!first) return exitCode;
    if (const auto refused =
            checkLimits(*first, f, static_cast<int>(aovs.size()), static_cast<int>(frames.size())))
        return *refused;
    const OutputSettings settings = first->output;
    std::unique_ptr<VideoWriter> videoWriter;
    if (video) {
        VideoOptions options;
        options.fps = animation.fps / plan.step;
        options.quality = f.quality;
        options.encoding = settings.encoding;
        options.loop = true;
        try {
            videoWriter = VideoWriter::open(output, settings.width, settings.height, options);
        } catch (const MissingProgram& e) {
            return usageError(e.message());
        } catch (const Error& e) {
            fmt::print(stderr, "illum render: {}\n", e.what());
            return kExitOutput;
        }
    }

    const StopSignals signals;
    const auto start = std::chrono::steady_clock::now();
    FrameWriter writer([&](Frame& frame) {
        if (videoWriter) {
            videoWriter->addFrame(frame.image);
        } else {
            writeImageAndAovs(frame.image, frame.aovs, aovs, framePath(output, frame.number),
                              settings.encoding, f, true);
        }
    });
    ProgressBar bar(!f.quiet);
    RenderOptions options;
    options.cancel = &cancelRender;
    options.threads = f.threads;
    options.aovs = aovs;
    double renderSeconds = 0.0;
    std::optional<Scene> previous;
    // Frames whose objects stay put share the first frame's geometry, built for them all.
    const SceneUse use = sceneUseFor(frames.size());
    std::optional<int> failure;
    for (std::size_t i = 0; i < frames.size() && !failure; ++i) {
        const int k = frames[i];
        const std::string label = fmt::format("frame {} ({}/{})", k, i + 1, frames.size());
        options.progress = [&](double fraction) {
            bar.update((static_cast<double>(i) + fraction) / static_cast<double>(frames.size()),
                       label);
        };
        // The first frame's scene was read for the limits already.
        std::optional<SceneDescription> description;
        if (i == 0) {
            description.swap(first);
        } else {
            description = sceneAt(scene, f.scene, animation.timeOf(k), "render", exitCode, false);
        }
        if (!description) {
            failure = exitCode;
            break;
        }
        try {
            Scene current(std::move(*description), previous ? &*previous : nullptr, use);
            Frame frame = writer.recycled();
            frame.number = k;
            RenderStats stats;
            renderInto(current, frame.image, options, &stats, &frame.aovs);
            if (cancelRender.load()) break;
            renderSeconds += stats.seconds;
            if (!writer.push(std::move(frame))) break;
            previous = std::move(current);
        } catch (const Error& e) {
            if (cancelRender.load()) break;
            fmt::print(stderr, "illum render: {}\n", e.what());
            failure = kExitBadInput;
        }
    }
    writer.close();
    if (const std::exception_ptr error = writer.error()) {
        try {
            std::rethrow_exception(error);
        } catch (const Error& e) {
            fmt::print(stderr, "illum render: {}\n", e.what());
        } catch (const std::exception& e) {
            fmt::print(stderr, "illum render: error: {}\n", e.what());
        }
        return kExitOutput;
    }
    const int written = writer.written();
    if (cancelRender.load()) {
        return stoppedExit(video ? "nothing written"
                                 : fmt::format("{} complete frames written", written).c_str());
    }
    if (failure) return *failure;
    if (videoWriter) {
        try {
            videoWriter->finish();
        } catch (const Error& e) {
            fmt::print(stderr, "illum render: {}\n", e.what());
            return kExitOutput;
        }
    }
    if (!f.quiet) {
        const double total = secondsSince(start);
        fmt::print(stderr,
                   "illum: {} frames of {}x{}, {} spp, in {:.2f} s ({:.1f} ms a frame, rendering "
                   "{:.1f} ms){} -> {}\n",
                   written, settings.width, settings.height, settings.samples, total,
                   total * 1e3 / written, renderSeconds * 1e3 / written,
                   plan.wanted > frames.size()
                       ? fmt::format(", {} written before kept", plan.wanted - frames.size())
                       : "",
                   output);
    }
    return kExitOk;
}

}  // namespace illum::app
