// SPDX-License-Identifier: Apache-2.0
#include "illum/mpi/frame_unit.h"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "illum/app/exit_codes.h"
#include "illum/app/render_parts.h"
#include "illum/app/scene_loading.h"
#include "illum/mpi/job_abort.h"
#include "illum/mpi/request_loop.h"
#include "illum/render/renderer.h"

namespace illum::mpi {

using namespace illum::app;

FrameUnits::FrameUnits(const AnimatedScene& scene, const RenderFlags& flags,
                       const std::vector<double>& times, const std::vector<Aov>& aovs,
                       std::optional<SceneDescription> first, int rank, int ranks, Stats& stats)
    : scene_(scene),
      flags_(flags),
      times_(times),
      aovs_(aovs),
      first_(std::move(first)),
      rank_(rank),
      ranks_(ranks),
      stats_(stats) {}

// The scene of list entry `index` (a message and the job's end on an error: a frame's error is
// this rank's alone, and the others must not wait for it).
SceneDescription FrameUnits::descriptionOf(std::size_t index) {
    if (index == 0 && first_) {
        SceneDescription d = std::move(*first_);
        first_.reset();
        return d;
    }
    int exitCode = kExitOk;
    std::string message;
    std::optional<SceneDescription> d =
        sceneAt(scene_, flags_.scene, times_[index], "render", exitCode, false, &message);
    if (!d) abortJob(exitCode, fmt::format("illum-mpi: rank {}: {}", rank_, message));
    return std::move(*d);
}

// Renders list entry `index` into `images`, building on `previous`.
void FrameUnits::render(std::size_t index, std::optional<Scene>& previous, FrameImages& images) {
    Scene current(descriptionOf(index), previous ? &*previous : nullptr);
    const OutputSettings& out = current.description().output;
    images.allocate(out.width, out.height, aovs_.size());
    RenderOptions options;
    options.cancel = &cancelRender;
    options.threads = flags_.threads;
    options.aovs = aovs_;
    const auto start = std::chrono::steady_clock::now();
    renderInto(current, images.image, options, nullptr, &images.aovs);
    if (cancelRender.load()) throw Error("interrupted");
    stats_.busy += secondsSince(start);
    ++stats_.tiles;  // frames, in this mode
    previous = std::move(current);
}

void FrameUnits::worker() {
    std::optional<Scene> previous;
    FrameImages images;
    workUntilDone(rank_, [&](const Grant& g) {
        render(static_cast<std::size_t>(g.frame), previous, images);
        sendGrant(g, 0, kFrame);
        for (Image* img : images.all())
            MPI_Send(img->pixels.data(), static_cast<int>(img->pixels.size()), MPI_FLOAT, 0,
                     kFrameData, MPI_COMM_WORLD);
    });
}

void FrameUnits::root(const std::function<void(FrameImages& images, std::size_t index)>& write) {
    const int width = first_->output.width, height = first_->output.height;
    const int total = static_cast<int>(times_.size());
    std::atomic<int> next{0};
    std::mutex mutex;
    std::condition_variable arrived;
    std::map<int, FrameImages> ready;  // complete, not yet written
    std::vector<FrameImages> spare;    // written, for reuse
    const auto take = [&] {
        FrameImages images;
        if (!spare.empty()) {
            images = std::move(spare.back());
            spare.pop_back();
        }
        images.allocate(width, height, aovs_.size());
        return images;
    };
    int outstanding = 0;  // frames granted, not yet received (the loop's thread's)
    RequestHandlers handlers;
    handlers.grant = [&] {
        std::optional<Grant> grant = nextUnit(next, total);
        if (grant) ++outstanding;
        return grant;
    };
    handlers.receive = [&](const MPI_Status& status) {
        if (status.MPI_TAG != kFrame) return;
        const Grant g = receiveGrant(status.MPI_SOURCE, kFrame);
        FrameImages images;
        {
            const std::lock_guard<std::mutex> lock(mutex);
            images = take();
        }
        for (Image* img : images.all())
            MPI_Recv(img->pixels.data(), static_cast<int>(img->pixels.size()), MPI_FLOAT,
                     status.MPI_SOURCE, kFrameData, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        {
            const std::lock_guard<std::mutex> lock(mutex);
            ready.emplace(g.frame, std::move(images));
            --outstanding;
        }
        arrived.notify_one();
    };
    handlers.pending = [&] { return outstanding > 0; };
    RequestLoop loop(std::move(handlers), ranks_, &stats_);
    std::optional<Scene> previous;
    for (int written = 0; written < total;) {
        std::unique_lock<std::mutex> lock(mutex);
        if (auto it = ready.find(written); it != ready.end()) {
            FrameImages images = std::move(it->second);
            ready.erase(it);
            lock.unlock();
            write(images, static_cast<std::size_t>(written));
            ++written;
            lock.lock();
            spare.push_back(std::move(images));
            continue;
        }
        if (next.load() < total) {
            const int index = next.fetch_add(1);
            if (index < total) {
                FrameImages images = take();
                lock.unlock();
                render(static_cast<std::size_t>(index), previous, images);
                lock.lock();
                ready.emplace(index, std::move(images));
                continue;
            }
        }
        // The next frame to write is another rank's: wait for it (a rank that dies ends the job
        // through mpirun; Ctrl-C raises the flag).
        arrived.wait_for(lock, std::chrono::milliseconds(50));
        if (cancelRender.load()) throw Error("interrupted");
    }
    loop.finish();
}

}  // namespace illum::mpi
