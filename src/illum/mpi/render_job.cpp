// SPDX-License-Identifier: Apache-2.0
#include "illum/mpi/render_job.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "illum/app/exit_codes.h"
#include "illum/app/frame_sequence.h"
#include "illum/app/render_parts.h"
#include "illum/app/scene_loading.h"
#include "illum/mpi/agreement.h"
#include "illum/mpi/frame_unit.h"
#include "illum/mpi/job_abort.h"
#include "illum/mpi/protocol.h"
#include "illum/mpi/tile_transfer.h"
#include "illum/mpi/tile_unit.h"
#include "illum/output/video_writer.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"

namespace illum::mpi {

namespace {

using namespace illum::app;

// What to write, decided on rank 0 as `illum render` decides it; the same on every rank.
struct FramePlan {
    std::string output;
    bool pattern = false;
    std::optional<VideoFormat> video;
    std::vector<int> frames;    // the frames to render (0 alone for one image)
    std::vector<double> times;  // their instants
    int step = 1;               // --frames' step
};

// The plan on rank 0, agreed, then rank 0's list of frames (the files it found written already)
// for every rank: the exit code.
int planFrames(const RenderFlags& f, const AnimatedScene& scene, const std::vector<Aov>& aovs,
               int rank, int ranks, FramePlan& out) {
    std::string message;
    int exitCode = kExitOk;
    std::optional<OutputPlan> plan;
    if (rank == 0) plan = planOutput(f, scene, aovs, "illum-mpi", exitCode, &message);
    if (plan && plan->animation && plan->frames.empty() && !f.quiet)
        fmt::print(stderr, "illum-mpi: all {} frames are written already -> {}\n", plan->wanted,
                   plan->output);
    out.output = outputOf(f, scene);  // the same on every rank
    out.pattern = isFramePattern(out.output);
    out.video = videoFormatFor(out.output);
    if (plan && plan->animation) {
        out.frames = plan->frames;
        for (const int k : out.frames) out.times.push_back(scene.animation().timeOf(k));
        out.step = plan->step;
    } else if (plan) {
        out.frames.push_back(0);
        out.times.push_back(plan->time);
    }
    if (const int code = agree(rank, ranks, rank == 0 ? exitCode : kExitOk, message)) return code;
    int count = static_cast<int>(out.frames.size());
    MPI_Bcast(&count, 1, MPI_INT, 0, MPI_COMM_WORLD);
    out.frames.resize(static_cast<std::size_t>(count));
    out.times.resize(static_cast<std::size_t>(count));
    MPI_Bcast(out.frames.data(), count, MPI_INT, 0, MPI_COMM_WORLD);
    MPI_Bcast(out.times.data(), count, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    MPI_Bcast(&out.step, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return kExitOk;
}

// The frames of a plan on this rank, one after another by tiles, or all at once as whole
// frames; rank 0 writing them.
class RenderJob {
  public:
    RenderJob(const RenderFlags& f, const std::vector<Aov>& aovs, const AnimatedScene& scene,
              FramePlan plan, bool frameUnits, int rank, int ranks)
        : f_(f),
          aovs_(aovs),
          scene_(scene),
          plan_(std::move(plan)),
          frameUnits_(frameUnits),
          rank_(rank),
          ranks_(ranks),
          // Stopped by a signal: complete frames stay; a video's temporary file is removed.
          abort_{rank, plan_.output, plan_.video ? "nothing written" : "complete frames kept",
                 [this] { videoWriter_.reset(); }},
          window_(rank) {}
    RenderJob(const RenderJob&) = delete;
    RenderJob& operator=(const RenderJob&) = delete;

    // Every frame, the video finished and the load balance said: the exit code.
    int run() {
        const auto start = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < plan_.frames.size(); ++i) {
            int code = kExitOk;
            std::optional<SceneDescription> description = frameScene(i, code);
            if (code) return code;
            if (frameUnits_) {
                // Every frame from here, whole frames a rank (i is 0).
                runOrAbort(abort_, [&] { renderFrames(std::move(*description)); });
                break;
            }
            runOrAbort(abort_, [&] { renderTiles(i, std::move(*description)); });
        }
        finishVideo();
        report(secondsSince(start));
        return kExitOk;
    }

  private:
    // Frame i's scene, agreed over the ranks (`agreed`: the exit code); before the first, rank 0
    // checks the limits and opens the video.
    std::optional<SceneDescription> frameScene(std::size_t i, int& agreed) {
        std::string message;
        int exitCode = kExitOk;
        std::optional<SceneDescription> description = sceneAt(
            scene_, f_.scene, plan_.times[i], "render", exitCode, rank_ == 0 && i == 0, &message);
        if (description && i == 0 && rank_ == 0) {
            if (const auto refused = checkLimits(*description, f_, static_cast<int>(aovs_.size()),
                                                 static_cast<int>(plan_.frames.size())))
                exitCode = *refused;  // checkLimits printed why
        }
        if (description && i == 0 && rank_ == 0 && plan_.video && exitCode == kExitOk)
            openVideo(*description, exitCode, message);
        agreed = agree(rank_, ranks_, exitCode, message);
        return description;
    }

    void openVideo(const SceneDescription& description, int& exitCode, std::string& message) {
        VideoOptions options;
        options.fps = scene_.animation().fps / plan_.step;
        options.quality = f_.quality;
        options.encoding = description.output.encoding;
        try {
            videoWriter_ = VideoWriter::open(plan_.output, description.output.width,
                                             description.output.height, options);
        } catch (const MissingProgram& e) {
            message = "illum-mpi render: error: " + e.message();
            exitCode = kExitUsage;
        } catch (const Error& e) {
            message = fmt::format("illum-mpi render: {}", e.what());
            exitCode = kExitOutput;
        }
    }

    // Every frame as whole frames a rank, `first` the first's scene.
    void renderFrames(SceneDescription&& first) {
        const Encoding encoding = first.output.encoding;
        FrameUnits work(scene_, f_, plan_.times, aovs_, std::move(first), rank_, ranks_, stats_);
        if (rank_ != 0) {
            work.worker();
            return;
        }
        work.root([&](FrameImages& done, std::size_t k) {
            if (videoWriter_) {
                videoWriter_->addFrame(done.image);
            } else {
                writeImageAndAovs(done.image, done.aovs, aovs_,
                                  framePath(plan_.output, plan_.frames[k]), encoding, f_,
                                  plan_.pattern);
            }
        });
    }

    // Frame i by tiles over every rank, on the scene `description`, built on the previous one's.
    void renderTiles(std::size_t i, SceneDescription&& description) {
        Scene current(std::move(description), previous_ ? &*previous_ : nullptr);
        const OutputSettings& out = current.description().output;
        images_.allocate(out.width, out.height, aovs_.size());
        window_.ensure(out.width, out.height, aovs_.size() + 1);
        RenderOptions options;
        options.cancel = &cancelRender;
        options.threads = f_.threads;
        options.aovs = aovs_;
        if (rank_ == 0) {
            renderFrameRoot(current, images_, window_, options, plan_.frames[i], ranks_, stats_);
            if (cancelRender.load()) throw Error("interrupted");
            if (videoWriter_) {
                videoWriter_->addFrame(images_.image);
            } else {
                writeImageAndAovs(
                    images_.image, images_.aovs, aovs_,
                    plan_.pattern ? framePath(plan_.output, plan_.frames[i]) : plan_.output,
                    out.encoding, f_, plan_.pattern);
            }
        } else {
            renderFrameWorker(current, images_, window_, options, rank_, stats_);
            if (cancelRender.load()) throw Error("interrupted");
        }
        previous_ = std::move(current);
    }

    void finishVideo() {
        if (rank_ != 0 || !videoWriter_) return;
        try {
            videoWriter_->finish();
        } catch (const Error& e) {
            abortJob(kExitOutput, fmt::format("illum-mpi render: {}", e.what()));
        }
    }

    // Load balance: every rank's busy time and tiles, gathered on rank 0.
    void report(double seconds) const {
        const double mine[3] = {stats_.busy, static_cast<double>(stats_.tiles), stats_.schedule};
        std::vector<double> all(static_cast<std::size_t>(3 * ranks_));
        MPI_Gather(mine, 3, MPI_DOUBLE, all.data(), 3, MPI_DOUBLE, 0, MPI_COMM_WORLD);
        if (rank_ != 0 || f_.quiet) return;
        double most = 0.0, sum = 0.0;
        std::string tiles;
        for (std::size_t r = 0; r < static_cast<std::size_t>(ranks_); ++r) {
            most = std::max(most, all[3 * r]);
            sum += all[3 * r];
            tiles += fmt::format("{}{}", r ? " " : "", static_cast<long long>(all[3 * r + 1]));
        }
        fmt::print(
            stderr,
            "illum-mpi: {} frames on {} ranks in {:.2f} s, rendering {:.1f} ms (the busiest "
            "rank); {} per rank {}; busiest rank {:.1f}% over the mean; rank 0's scheduling "
            "{:.1f} us a message ({} requests) -> {}\n",
            plan_.frames.size(), ranks_, seconds, most * 1e3, frameUnits_ ? "frames" : "tiles",
            tiles, sum > 0 ? (most / (sum / ranks_) - 1.0) * 100.0 : 0.0,
            stats_.messages ? stats_.schedule / static_cast<double>(stats_.messages) * 1e6 : 0.0,
            stats_.requests, plan_.output);
    }

    const RenderFlags& f_;
    const std::vector<Aov>& aovs_;
    const AnimatedScene& scene_;
    const FramePlan plan_;
    const bool frameUnits_;
    const int rank_;
    const int ranks_;
    const AbortPath abort_;
    std::unique_ptr<VideoWriter> videoWriter_;
    FrameImages images_;
    NodeWindow window_;
    std::optional<Scene> previous_;
    Stats stats_;
};

}  // namespace

int runMpi(const RenderFlags& f, Units units, int rank, int ranks) {
    const std::optional<std::vector<Aov>> aovs = parseAovFlag(f.aovs);
    if (!aovs) return kExitUsage;  // the same on every rank: each printed nothing else
    SceneFlags sceneFlags = f.scene;
    if (!f.only.empty()) sceneFlags.overrides.push_back("model.terms=[" + f.only + "]");
    // Ctrl-C (mpirun passes it on) stops a model's read too; its size is checked first.
    const StopSignals signals;
    std::string message;
    int exitCode = kExitOk;
    std::optional<AnimatedScene> scene;
    {
        const ScopedLoadLimits limits(loadLimitsOf(f));
        scene = loadAnimatedScene(sceneFlags, "render", exitCode, &message);
    }
    if (const int code = agree(rank, ranks, exitCode, message)) return code;
    FramePlan plan;
    if (const int code = planFrames(f, *scene, *aovs, rank, ranks, plan)) return code;
    if (plan.frames.empty()) return kExitOk;  // every frame written already (rank 0 said so)
    const bool whole = plan.pattern || plan.video;
    const bool frameUnits =
        units == Units::frames ||
        (units == Units::automatic && whole && static_cast<int>(plan.frames.size()) >= 2 * ranks);
    if (units == Units::frames && !whole) {
        if (rank == 0)
            fmt::print(stderr, "illum-mpi render: error: --units frames: for frames or a video\n");
        return kExitUsage;
    }
    RenderJob job(f, *aovs, *scene, std::move(plan), frameUnits, rank, ranks);
    return job.run();
}

}  // namespace illum::mpi
