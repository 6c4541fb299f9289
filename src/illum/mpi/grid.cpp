// SPDX-License-Identifier: Apache-2.0
// The cells are the units of work, handed out by rank 0 one at a time as ranks ask (its main
// thread taking them from the same counter); each rank renders its cells one after another with
// its threads, on scenes built from its own first cell's (the geometry shared as `illum grid`
// shares it), and sends each as its 8-bit pixels; rank 0 composes and writes the figure as
// `illum grid` does.
#include "illum/mpi/grid.h"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <tbb/task_arena.h>

#include "illum/app/exit_codes.h"
#include "illum/app/render_parts.h"
#include "illum/mpi/agreement.h"
#include "illum/mpi/job_abort.h"
#include "illum/mpi/protocol.h"
#include "illum/mpi/request_loop.h"
#include "illum/scene/scene.h"

namespace illum::mpi {

namespace {

using namespace illum::app;

// The cells of a grid as this rank renders them.
class GridCells {
  public:
    GridCells(GridJob& job, int threads)
        : job_(job), threads_(threads), scenes_(job.cells.size()), cells_(job.cells.size()) {}

    int count() const { return static_cast<int>(cells_.size()); }
    // A cell's pixels: cellWidth × cellHeight × 3 bytes.
    std::size_t bytes() const {
        return static_cast<std::size_t>(job_.cellWidth) * job_.cellHeight * 3;
    }
    DrawPicture& operator[](int i) { return cells_[static_cast<std::size_t>(i)]; }
    const std::vector<DrawPicture>& all() const { return cells_; }

    // Renders cell i with the --threads threads, on a scene built from the first cell's.
    void render(int i) {
        if (threads_ > 0) {
            tbb::task_arena arena(threads_);
            arena.execute([&] { renderOne(i); });
        } else {
            renderOne(i);
        }
    }

  private:
    void renderOne(int i) {
        const auto index = static_cast<std::size_t>(i);
        if (!scenes_[0]) scenes_[0] = std::make_unique<Scene>(SceneDescription(job_.cells[0]));
        const Scene* scene = scenes_[0].get();
        if (index > 0) {
            scenes_[index] =
                std::make_unique<Scene>(std::move(job_.cells[index]), scenes_[0].get());
            scene = scenes_[index].get();
        }
        cells_[index] = renderCell(*scene, &cancelRender);
        if (index > 0) scenes_[index].reset();
        if (cancelRender.load()) throw Error("interrupted");
    }

    GridJob& job_;
    int threads_;
    std::vector<std::unique_ptr<Scene>> scenes_;
    std::vector<DrawPicture> cells_;
};

// Another rank's part: cells asked for, rendered and sent until rank 0 has no more.
void gridWorker(GridCells& cells, int rank) {
    workUntilDone(rank, [&](const Grant& g) {
        cells.render(g.frame);
        sendGrant(g, 0, kCell);
        MPI_Send(cells[g.frame].rgb.data(), static_cast<int>(cells.bytes()), MPI_BYTE, 0, kCellData,
                 MPI_COMM_WORLD);
        cells[g.frame] = DrawPicture{};
    });
}

// Rank 0's part: cells rendered here and taken from the others until every one is there.
void gridRoot(GridCells& cells, const GridJob& job, int ranks) {
    const int total = cells.count();
    std::atomic<int> next{0};
    std::atomic<int> completed{0};
    RequestHandlers handlers;
    handlers.grant = [&] { return nextUnit(next, total); };
    handlers.receive = [&](const MPI_Status& status) {
        if (status.MPI_TAG != kCell) return;
        const Grant g = receiveGrant(status.MPI_SOURCE, kCell);
        DrawPicture& cell = cells[g.frame];
        cell.rgb.resize(cells.bytes());
        MPI_Recv(cell.rgb.data(), static_cast<int>(cells.bytes()), MPI_BYTE, status.MPI_SOURCE,
                 kCellData, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        cell.width = job.cellWidth;
        cell.height = job.cellHeight;
        cell.srgb = job.cells[0].output.encoding == Encoding::srgb;
        ++completed;
    };
    handlers.pending = [&] { return completed.load() < total; };
    RequestLoop loop(std::move(handlers), ranks, nullptr);
    for (int i = next.fetch_add(1); i < total; i = next.fetch_add(1)) {
        cells.render(i);
        ++completed;
    }
    while (completed.load() < total) {
        if (cancelRender.load()) throw Error("interrupted");
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    loop.finish();
}

}  // namespace

int runMpiGrid(const GridFlags& f, int rank, int ranks) {
    std::string message;
    int exitCode = kExitOk;
    std::optional<GridJob> job;
    {
        StderrCapture capture(rank != 0);
        job = prepareGrid(f, exitCode);
        message = capture.text();
    }
    if (const int code = agree(rank, ranks, exitCode, rank == 0 ? std::string() : message))
        return code;
    const StopSignals signals;
    GridCells cells(*job, f.threads);
    runOrAbort(AbortPath{rank, f.output, "nothing written", {}}, [&] {
        const auto start = std::chrono::steady_clock::now();
        if (rank != 0) {
            gridWorker(cells, rank);
            return;
        }
        gridRoot(cells, *job, ranks);
        writeGrid(f, *job, cells.all(), secondsSince(start));
    });
    return kExitOk;
}

}  // namespace illum::mpi
