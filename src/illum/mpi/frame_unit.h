// SPDX-License-Identifier: Apache-2.0
#pragma once

// Whole frames as the units of work: rank 0 hands out the indices of the frame list one at a
// time as ranks ask (its own main thread takes them from the same counter), every rank renders
// a whole frame with its threads on the scene it builds from its own previous frame, and sends
// it to rank 0 (a header, then each image as one message). Rank 0 writes the frames in list
// order as they become complete (a video needs the order), rendering one itself whenever the
// next to write is not there yet.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "illum/app/render_flags.h"
#include "illum/image/aov.h"
#include "illum/io/animated_scene.h"
#include "illum/mpi/protocol.h"
#include "illum/mpi/tile_transfer.h"
#include "illum/scene/scene.h"
#include "illum/scene/scene_description.h"

namespace illum::mpi {

class FrameUnits {
  public:
    /// The frames at `times` of `scene`; `first` is frame 0's description, read and checked
    /// already.
    FrameUnits(const AnimatedScene& scene, const app::RenderFlags& flags,
               const std::vector<double>& times, const std::vector<Aov>& aovs,
               std::optional<SceneDescription> first, int rank, int ranks, Stats& stats);

    /// Another rank's part: frames asked for, rendered and sent until rank 0 has no more.
    void worker();

    /// Rank 0's part: every frame given to `write` with its list entry, in list order.
    void root(const std::function<void(FrameImages& images, std::size_t index)>& write);

  private:
    SceneDescription descriptionOf(std::size_t index);
    void render(std::size_t index, std::optional<Scene>& previous, FrameImages& images);

    const AnimatedScene& scene_;
    const app::RenderFlags& flags_;
    const std::vector<double>& times_;
    const std::vector<Aov>& aovs_;
    std::optional<SceneDescription> first_;
    int rank_;
    int ranks_;
    Stats& stats_;
};

}  // namespace illum::mpi
