// SPDX-License-Identifier: Apache-2.0
#include "illum/mpi/tile_unit.h"

#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include "illum/mpi/request_loop.h"

namespace illum::mpi {

namespace {

// A chunk's tiles on their way into rank 0's images (MPI_Irecv), tested between the polls: a
// blocking receive would spin on rank 0's rendering core while the sender, which moves a
// result's pieces only from inside MPI, renders (docs/distributed.md, "Measured").
class IncomingTiles {
  public:
    IncomingTiles(FrameImages& images, std::atomic<int>& completed)
        : images_(images), completed_(completed) {}

    // The chunk whose header is in `status`: its tiles straight into the images.
    void receive(const MPI_Status& status) {
        const Grant g = receiveGrant(status.MPI_SOURCE, kResult);
        MPI_Datatype type = tileType(images_, g.first, g.last);
        // Freed at once: MPI keeps the type until the receive ends.
        Incoming in{MPI_REQUEST_NULL, g.last - g.first};
        MPI_Irecv(MPI_BOTTOM, 1, type, status.MPI_SOURCE, kTiles, MPI_COMM_WORLD, &in.request);
        MPI_Type_free(&type);
        incoming_.push_back(in);
    }

    // Counts the chunks arrived as completed; whether others are still arriving.
    bool progress() {
        for (std::size_t i = 0; i < incoming_.size();) {
            int done = 0;
            MPI_Test(&incoming_[i].request, &done, MPI_STATUS_IGNORE);
            if (!done) {
                ++i;
                continue;
            }
            completed_ += incoming_[i].tiles;
            incoming_[i] = incoming_.back();
            incoming_.pop_back();
        }
        return !incoming_.empty();
    }

    bool empty() const { return incoming_.empty(); }

  private:
    struct Incoming {
        MPI_Request request;
        int tiles;
    };
    FrameImages& images_;
    std::atomic<int>& completed_;
    std::vector<Incoming> incoming_;
};

}  // namespace

void renderFrameRoot(const Scene& scene, FrameImages& images, const NodeWindow& window,
                     RenderOptions options, int frame, int ranks, Stats& stats) {
    const int width = images.image.width, height = images.image.height;
    std::vector<Image*> planes = images.all();
    const int total = renderTileCount(width, height);
    std::atomic<int> next{0};
    std::atomic<int> completed{0};
    IncomingTiles incoming(images, completed);
    RequestHandlers handlers;
    handlers.grant = [&]() -> std::optional<Grant> {
        const int remaining = total - std::min(next.load(), total);
        const int chunk = std::max(1, remaining / (4 * ranks));
        const int first = next.fetch_add(chunk);
        if (first >= total) return std::nullopt;
        return Grant{frame, first, std::min(first + chunk, total)};
    };
    handlers.receive = [&](const MPI_Status& status) {
        if (status.MPI_TAG == kInWindow) {
            // A chunk another rank of this node copied into the window.
            const Grant g = receiveGrant(status.MPI_SOURCE, kInWindow);
            window.sync();
            window.copy(planes, g.first, g.last, false);
            completed += g.last - g.first;
        } else if (status.MPI_TAG == kResult) {
            incoming.receive(status);
        }
    };
    handlers.pending = [&] { return completed.load() < total || !incoming.empty(); };
    handlers.progress = [&] { return incoming.progress(); };
    RequestLoop loop(std::move(handlers), ranks, &stats);
    options.nextTile = [&]() -> int {
        const int t = next.fetch_add(1);
        return t < total ? t : -1;
    };
    std::atomic<long long> mine{0};
    options.tileDone = [&](int) {
        ++completed;
        ++mine;
    };
    const auto start = std::chrono::steady_clock::now();
    renderInto(scene, images.image, options, nullptr, &images.aovs);
    stats.busy += secondsSince(start);
    stats.tiles += mine.load();
    loop.finish();
}

// The threads' MPI calls are serialised by one lock (MPI_THREAD_SERIALIZED).
void renderFrameWorker(const Scene& scene, FrameImages& images, const NodeWindow& window,
                       RenderOptions options, int rank, Stats& stats) {
    std::vector<Image*> planes = images.all();
    std::mutex mutex;
    std::vector<int> queue;                     // tiles granted, not yet taken
    std::map<int, std::pair<int, int>> chunks;  // first → (last, tiles still rendering)
    bool exhausted = false;
    std::vector<MPI_Request> requests;  // results in flight
    const bool testExit = exitsForTest(rank);
    options.nextTile = [&]() -> int {
        const std::lock_guard<std::mutex> lock(mutex);
        if (queue.empty() && !exhausted) {
            if (const std::optional<Grant> g = askForWork(rank)) {
                chunks[g->first] = {g->last, g->last - g->first};
                for (int t = g->last - 1; t >= g->first; --t) queue.push_back(t);
            } else {
                exhausted = true;
            }
        }
        if (queue.empty()) return -1;
        const int t = queue.back();
        queue.pop_back();
        return t;
    };
    options.tileDone = [&](int tile) {
        if (testExit) std::_Exit(3);
        // On rank 0's node the tile goes into the window now, by the thread that rendered it.
        if (window.active()) window.copy(planes, tile, tile + 1, true);
        const std::lock_guard<std::mutex> lock(mutex);
        ++stats.tiles;
        if (!requests.empty()) {
            // Progress for the results in flight: Open MPI moves a large message only while
            // its sender is inside MPI, and rank 0 is waiting for it.
            int all = 0;
            MPI_Testall(static_cast<int>(requests.size()), requests.data(), &all,
                        MPI_STATUSES_IGNORE);
            if (all) requests.clear();
        }
        auto it = chunks.upper_bound(tile);
        --it;
        if (--it->second.second > 0) return;
        const Grant g{0, it->first, it->second.first};
        chunks.erase(it);
        if (window.active()) {
            window.sync();
            sendGrant(g, 0, kInWindow);
            return;
        }
        // The header, then the tiles from the image itself, sent without waiting: the thread
        // goes on rendering while rank 0 takes them (the tiles are not written again).
        sendGrant(g, 0, kResult);
        MPI_Datatype type = tileType(images, g.first, g.last);
        MPI_Request request;
        MPI_Isend(MPI_BOTTOM, 1, type, 0, kTiles, MPI_COMM_WORLD, &request);
        MPI_Type_free(&type);
        requests.push_back(request);
    };
    const auto start = std::chrono::steady_clock::now();
    renderInto(scene, images.image, options, nullptr, &images.aovs);
    MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
    stats.busy += secondsSince(start);
}

}  // namespace illum::mpi
