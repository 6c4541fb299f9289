// SPDX-License-Identifier: Apache-2.0
#pragma once

// The pieces `illum render` shares between a still image (render_command.cpp) and an
// animation's frames (render_frames.cpp): the limits, the AOV files, the progress bar and the
// stop signals.

#include <atomic>
#include <chrono>
#include <csignal>
#include <optional>
#include <string>
#include <vector>

#include "illum/app/render_flags.h"
#include "illum/image/aov.h"
#include "illum/image/image.h"
#include "illum/io/animated_scene.h"
#include "illum/io/load_limits.h"
#include "illum/output/video_writer.h"
#include "illum/scene/scene_description.h"

namespace illum::app {

/// Raised by Ctrl-C or SIGTERM while StopSignals lives; the renders stop at the next tile.
extern std::atomic<bool> cancelRender;
/// The signal that raised cancelRender.
extern std::atomic<int> stopSignal;

/// Installs the Ctrl-C and SIGTERM handlers for its lifetime.
class StopSignals {
  public:
    StopSignals();
    ~StopSignals();
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

  private:
    struct sigaction oldInt_ {};
    struct sigaction oldTerm_ {};
};

/// The exit code and message of a stop by signal ("interrupted", 130).
int stoppedExit(const char* what);

/// A progress bar on a terminal (nothing otherwise), shown for work longer than a second.
class ProgressBar {
  public:
    explicit ProgressBar(bool enabled);
    ~ProgressBar();
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    /// `fraction` of the whole done; `label` goes before the bar ("frame 3/120").
    void update(double fraction, const std::string& label = "");

  private:
    bool enabled_;
    bool shown_ = false;
    std::chrono::steady_clock::time_point start_;
};

/// The output `illum render` (and illum-mpi) writes: -o, else `<scene name>.png`, or
/// `<scene name>.webp` for an animation rendered whole (no --time).
std::string outputOf(const RenderFlags& flags, const AnimatedScene& scene);

/// The AOVs of --aov, or nullopt with the error printed.
std::optional<std::vector<Aov>> parseAovFlag(const std::string& list);

/// Refuses what the limits refuse (docs/errors.md, "Limits") for `frames` frames of
/// `description`'s size: the exit code with the message printed, or nullopt to go on.
std::optional<int> checkLimits(const SceneDescription& description, const RenderFlags& flags,
                               int aovCount, int frames);

/// The memory limit of `--max-memory` (80 % of the available memory without it), for model
/// files before they are read, and Ctrl-C's flag, so that a model's read stops on it: set
/// around loading a scene (with StopSignals living).
LoadLimits loadLimitsOf(const RenderFlags& flags);

/// "out.png" + "diffuse" + "exr" → "out.diffuse.exr".
std::string aovPath(const std::string& output, const std::string& name, const std::string& ext);

/// Writes `image` to `output` and its AOVs beside it as the flags say; `fastPng`: the
/// colour's PNG compressed at zlib's fastest level (writeImage).
void writeImageAndAovs(const Image& image, std::vector<Image>& aovImages,
                       const std::vector<Aov>& aovs, const std::string& output, Encoding encoding,
                       const RenderFlags& flags, bool fastPng = false);

/// The files writeImageAndAovs writes for `output`.
std::vector<std::string> outputFiles(const std::string& output, const std::vector<Aov>& aovs,
                                     const RenderFlags& flags);

/// What a render writes, decided from the flags and the scene as `illum render` decides it
/// (illum-mpi's rank 0 too): one image at an instant, or frames (a '#' pattern or a video).
struct OutputPlan {
    std::string output;                ///< -o, or the default name
    bool animation = false;            ///< frames: a '#' pattern or a video
    std::optional<VideoFormat> video;  ///< a video's format
    std::vector<int> frames;  ///< animation: the frames to render (--frames, --skip-existing)
    std::size_t wanted = 0;   ///< animation: the frames --frames names, before --skip-existing
    int step = 1;             ///< animation: --frames' step (a video's rate is fps / step)
    double time = 0.0;        ///< one image: the instant (--time, else 0)
};

/// The plan, or nullopt with `exitCode` set (2 for a flag that does not fit, 3 for a missing
/// folder) and the message, "`program` render: error: …", printed (into `*message` if given).
std::optional<OutputPlan> planOutput(const RenderFlags& flags, const AnimatedScene& scene,
                                     const std::vector<Aov>& aovs, const char* program,
                                     int& exitCode, std::string* message = nullptr);

/// Renders the frames of `plan` (an animation) into its output, as docs/animation.md
/// describes.
int runFrames(const RenderFlags& flags, const AnimatedScene& scene, const std::vector<Aov>& aovs,
              const OutputPlan& plan);

}  // namespace illum::app
