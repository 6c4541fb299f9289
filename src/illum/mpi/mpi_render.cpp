// SPDX-License-Identifier: Apache-2.0
// illum-mpi: `illum render` across the ranks of an MPI job (docs/distributed.md). Every rank
// reads the scene itself (shared storage) and renders with its own threads; the 16×16 tiles
// of each frame are handed out by rank 0 in shrinking chunks (guided self-scheduling) as the
// ranks ask for them, rank 0 rendering tiles too; rank 0 gathers the tiles and writes the
// files as `illum render` writes them, so the output is the same, bit for bit.

#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <tbb/task_arena.h>
#include <CLI/CLI.hpp>

#include "illum/app/exit_codes.h"
#include "illum/app/frame_sequence.h"
#include "illum/app/grid_command.h"
#include "illum/app/render_command.h"
#include "illum/app/render_parts.h"
#include "illum/app/scene_loading.h"
#include "illum/output/image_io.h"
#include "illum/output/video_writer.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"
#include "illum/version.h"

namespace illum::mpi {

namespace {

using namespace illum::app;

enum Tag : int {
    kRequest = 1,
    kGrant = 2,
    kResult = 3,
    kTiles = 4,
    kInWindow = 5,
    kFrame = 6,
    kFrameData = 7,
    kCell = 8,
    kCellData = 9
};

// How a frame list is shared: tiles of each frame over every rank, or whole frames a rank
// (`--units`; auto: frames for an animation of at least two frames a rank, else tiles).
enum class Units { automatic, tiles, frames };

// A chunk of tiles [first, last) of frame `frame`; first < 0: the frame has no more.
struct Grant {
    int frame = 0;
    int first = -1;
    int last = -1;
};

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The images of one frame: the colour and the AOVs, full size on every rank.
struct FrameImages {
    Image image;
    std::vector<Image> aovs;

    void allocate(int width, int height, std::size_t aovCount) {
        if (image.width != width || image.height != height) image = Image(width, height);
        if (aovs.size() != aovCount || (!aovs.empty() && aovs[0].width != width) ||
            (!aovs.empty() && aovs[0].height != height))
            aovs.assign(aovCount, Image(width, height));
    }
    std::vector<Image*> all() {
        std::vector<Image*> out{&image};
        for (Image& a : aovs) out.push_back(&a);
        return out;
    }
};

// Tiles [first, last) of every image as one MPI datatype over the images' own memory, so that
// a result goes from a rank's image into rank 0's image with one copy by MPI, nothing packed
// or unpacked. The tiles of a chunk are consecutive: in each row of tiles they cover one span
// of x, so the type is a run of floats for each image row (neighbours merged: a chunk of
// whole tile rows is one block), in the images' order, then the rows' (the same sequence on
// every rank, whatever the addresses). Free with MPI_Type_free.
MPI_Datatype tileType(FrameImages& images, int first, int last) {
    const int width = images.image.width, height = images.image.height;
    const int tilesX = renderTileCount(width, 1);
    std::vector<MPI_Aint> displacements;
    std::vector<int> lengths;
    for (Image* img : images.all()) {
        for (int t = first; t < last;) {
            // Tiles t to u − 1: the chunk's part of this row of tiles.
            const int u = std::min(last, (t / tilesX + 1) * tilesX);
            const RenderTile a = renderTileRect(width, height, t);
            const RenderTile b = renderTileRect(width, height, u - 1);
            for (int y = a.y0; y < a.y1; ++y) {
                MPI_Aint address = 0;
                MPI_Get_address(img->at(a.x0, y), &address);
                const int floats = (b.x1 - a.x0) * 3;
                if (!lengths.empty() && lengths.back() <= INT_MAX - floats &&
                    displacements.back() + static_cast<MPI_Aint>(lengths.back()) *
                                               static_cast<MPI_Aint>(sizeof(float)) ==
                        address) {
                    lengths.back() += floats;
                    continue;
                }
                displacements.push_back(address);
                lengths.push_back(floats);
            }
            t = u;
        }
    }
    MPI_Datatype type = MPI_DATATYPE_NULL;
    MPI_Type_create_hindexed(static_cast<int>(lengths.size()), lengths.data(), displacements.data(),
                             MPI_FLOAT, &type);
    MPI_Type_commit(&type);
    return type;
}

// The images' memory that the ranks on rank 0's node share (an MPI-3 shared-memory window
// allocated by rank 0, the colour then each AOV, each laid out as an Image): such a rank copies
// each tile it renders into the window and tells rank 0 that a chunk is there, and rank 0 copies
// it into its own images, so that no tile goes through MPI's messages. The ranks on other nodes
// send their tiles as messages (tileType). Off unless ILLUM_MPI_SHARED=1: measured on one
// 2-core node it was slower than messages (a frame's fresh window costs each rank a page
// fault a 4 KiB page, docs/distributed.md); the tests compare both paths.
class NodeWindow {
  public:
    NodeWindow(int worldRank) {
        const char* use = std::getenv("ILLUM_MPI_SHARED");
        const bool wanted = use && std::strcmp(use, "1") == 0;
        // Every rank takes part in the split; world rank 0 comes first in its node's group.
        MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, worldRank, MPI_INFO_NULL, &node_);
        int mine = worldRank == 0 && wanted ? 1 : 0, withRoot = 0;
        MPI_Allreduce(&mine, &withRoot, 1, MPI_INT, MPI_MAX, node_);
        int size = 1;
        MPI_Comm_size(node_, &size);
        if (!withRoot || size < 2) {
            MPI_Comm_free(&node_);
            node_ = MPI_COMM_NULL;
        }
    }
    NodeWindow(const NodeWindow&) = delete;
    NodeWindow& operator=(const NodeWindow&) = delete;
    ~NodeWindow() {
        release();
        if (node_ != MPI_COMM_NULL) MPI_Comm_free(&node_);
    }

    /// Whether this rank shares the window with rank 0.
    bool active() const { return node_ != MPI_COMM_NULL; }

    /// Room for `images` planes of width × height (collective over the node's ranks, which all
    /// ask for the same size frame after frame; a new size allocates anew).
    void ensure(int width, int height, std::size_t images) {
        if (!active()) return;
        const std::size_t floats = static_cast<std::size_t>(width) * height * 3 * images;
        if (win_ != MPI_WIN_NULL && floats == floats_ && width == width_) return;
        release();
        int nodeRank = 0;
        MPI_Comm_rank(node_, &nodeRank);
        const MPI_Aint bytes = nodeRank == 0 ? static_cast<MPI_Aint>(floats * sizeof(float)) : 0;
        void* mine = nullptr;
        MPI_Win_allocate_shared(bytes, sizeof(float), MPI_INFO_NULL, node_, &mine, &win_);
        MPI_Aint size = 0;
        int unit = 0;
        MPI_Win_shared_query(win_, 0, &size, &unit, &base_);
        MPI_Win_lock_all(MPI_MODE_NOCHECK, win_);
        floats_ = floats;
        width_ = width;
        height_ = height;
    }

    /// Tiles [first, last) between `images` and the window: in (toWindow) or out.
    void copy(std::vector<Image*>& images, int first, int last, bool toWindow) const {
        const std::size_t plane = static_cast<std::size_t>(width_) * height_ * 3;
        for (std::size_t k = 0; k < images.size(); ++k) {
            float* const window = static_cast<float*>(base_) + k * plane;
            for (int t = first; t < last; ++t) {
                const RenderTile r = renderTileRect(width_, height_, t);
                const std::size_t floats = static_cast<std::size_t>(r.x1 - r.x0) * 3;
                for (int y = r.y0; y < r.y1; ++y) {
                    float* shared = window + (static_cast<std::size_t>(y) * width_ + r.x0) * 3;
                    float* own = images[k]->at(r.x0, y);
                    if (toWindow) {
                        std::memcpy(shared, own, floats * sizeof(float));
                    } else {
                        std::memcpy(own, shared, floats * sizeof(float));
                    }
                }
            }
        }
    }

    /// A memory barrier over the window (after writing, before telling; after hearing, before
    /// reading).
    void sync() const { MPI_Win_sync(win_); }

  private:
    void release() {
        if (win_ == MPI_WIN_NULL) return;
        MPI_Win_unlock_all(win_);
        MPI_Win_free(&win_);
        base_ = nullptr;
    }

    MPI_Comm node_ = MPI_COMM_NULL;
    MPI_Win win_ = MPI_WIN_NULL;
    void* base_ = nullptr;
    std::size_t floats_ = 0;
    int width_ = 0, height_ = 0;
};

// Rank 0's receiving thread's wait for the next message: MPI_Iprobe, and while nothing comes
// a sleep backing off from 50 µs to 1 ms, so that waking to poll takes no time from the
// rendering threads (a request waits at most a millisecond); while results are arriving
// (`busy`), 20 µs, so that their transfer goes on.
class Poller {
  public:
    /// Whether a message is there (its envelope in `status`); false after a sleep.
    bool next(MPI_Status& status, bool busy = false) {
        int flag = 0;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
        if (flag) {
            idle_ = 50;
            return true;
        }
        if (busy) {
            idle_ = 50;
            std::this_thread::sleep_for(std::chrono::microseconds(20));
            return false;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(idle_));
        idle_ = std::min(idle_ * 2, 1000);
        return false;
    }

  private:
    int idle_ = 50;  // µs
};

// A rank's 4-byte request for work, received (its content is the rank, for reading traces).
void takeRequest(const MPI_Status& status) {
    int asked = 0;
    MPI_Recv(&asked, 1, MPI_INT, status.MPI_SOURCE, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}

// The test hook of docs/distributed.md: ILLUM_MPI_TEST_EXIT_RANK=k makes rank k exit in the
// middle of its first frame, as a crashed or killed rank would.
bool exitsForTest(int rank) {
    const char* value = std::getenv("ILLUM_MPI_TEST_EXIT_RANK");
    return value && std::atoi(value) == rank;
}

struct Stats {
    double busy = 0.0;       // seconds in renderInto
    double schedule = 0.0;   // rank 0: seconds answering requests and unpacking results
    long long tiles = 0;     // tiles rendered here
    long long requests = 0;  // rank 0: requests answered
    long long messages = 0;  // rank 0: requests and results handled
};

// One frame on rank 0: its threads take single tiles from the shared counter; a second
// thread answers the other ranks' requests with chunks from the same counter and unpacks
// their results, polling so that it spins no core.
void renderFrameRoot(const Scene& scene, FrameImages& images, const NodeWindow& window,
                     RenderOptions options, int frame, int ranks, Stats& stats) {
    const int width = images.image.width, height = images.image.height;
    std::vector<Image*> planes = images.all();
    const int total = renderTileCount(width, height);
    std::atomic<int> next{0};
    std::atomic<int> completed{0};
    std::atomic<bool> failed{false};
    std::thread comm([&] {
        int toldDone = 0;
        Poller poll;
        // Results on their way into the images (MPI_Irecv), tested between the polls: a
        // blocking receive would spin on rank 0's rendering core while the sender, which moves
        // a result's pieces only from inside MPI, renders (docs/distributed.md, "Measured").
        struct Incoming {
            MPI_Request request;
            int tiles;
        };
        std::vector<Incoming> incoming;
        while ((completed.load() < total || toldDone < ranks - 1 || !incoming.empty()) &&
               !failed.load()) {
            for (std::size_t i = 0; i < incoming.size();) {
                int done = 0;
                MPI_Test(&incoming[i].request, &done, MPI_STATUS_IGNORE);
                if (!done) {
                    ++i;
                    continue;
                }
                completed += incoming[i].tiles;
                incoming[i] = incoming.back();
                incoming.pop_back();
            }
            MPI_Status status;
            if (!poll.next(status, !incoming.empty())) {
                if (cancelRender.load()) return;
                continue;
            }
            const auto start = std::chrono::steady_clock::now();
            if (status.MPI_TAG == kRequest) {
                takeRequest(status);
                Grant g{frame, -1, -1};
                const int remaining = total - std::min(next.load(), total);
                const int chunk = std::max(1, remaining / (4 * ranks));
                const int first = next.fetch_add(chunk);
                if (first < total) {
                    g.first = first;
                    g.last = std::min(first + chunk, total);
                } else {
                    ++toldDone;
                }
                MPI_Send(&g, 3, MPI_INT, status.MPI_SOURCE, kGrant, MPI_COMM_WORLD);
                ++stats.requests;
            } else if (status.MPI_TAG == kInWindow) {
                // A chunk another rank of this node copied into the window.
                Grant g;
                MPI_Recv(&g, 3, MPI_INT, status.MPI_SOURCE, kInWindow, MPI_COMM_WORLD,
                         MPI_STATUS_IGNORE);
                window.sync();
                window.copy(planes, g.first, g.last, false);
                completed += g.last - g.first;
            } else if (status.MPI_TAG == kResult) {
                // The chunk's header, then its tiles straight into the images.
                Grant g;
                MPI_Recv(&g, 3, MPI_INT, status.MPI_SOURCE, kResult, MPI_COMM_WORLD,
                         MPI_STATUS_IGNORE);
                MPI_Datatype type = tileType(images, g.first, g.last);
                // Freed at once: MPI keeps the type until the receive ends.
                Incoming in{MPI_REQUEST_NULL, g.last - g.first};
                MPI_Irecv(MPI_BOTTOM, 1, type, status.MPI_SOURCE, kTiles, MPI_COMM_WORLD,
                          &in.request);
                MPI_Type_free(&type);
                incoming.push_back(in);
            }
            stats.schedule += secondsSince(start);
            ++stats.messages;
        }
    });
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
    try {
        renderInto(scene, images.image, options, nullptr, &images.aovs);
    } catch (...) {
        failed = true;
        comm.join();
        throw;
    }
    stats.busy += secondsSince(start);
    stats.tiles += mine.load();
    comm.join();
}

// One frame on another rank: chunks asked from rank 0 as the threads run out, each sent back
// once all its tiles are rendered. MPI calls are serialised by one lock.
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
            int asking = rank;
            MPI_Send(&asking, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
            Grant g;
            MPI_Recv(&g, 3, MPI_INT, 0, kGrant, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            if (g.first < 0) {
                exhausted = true;
            } else {
                chunks[g.first] = {g.last, g.last - g.first};
                for (int t = g.last - 1; t >= g.first; --t) queue.push_back(t);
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
            MPI_Send(&g, 3, MPI_INT, 0, kInWindow, MPI_COMM_WORLD);
            return;
        }
        // The header, then the tiles from the image itself, sent without waiting: the thread
        // goes on rendering while rank 0 takes them (the tiles are not written again).
        MPI_Send(&g, 3, MPI_INT, 0, kResult, MPI_COMM_WORLD);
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

// Frames as the units of work: rank 0 hands out the indices of the frame list one at a time
// as ranks ask (its own main thread takes them from the same counter), every rank renders a
// whole frame with its threads on the scene it builds from its own previous frame, and sends
// it to rank 0 (a header, then each image as one message). Rank 0 writes the frames in list
// order as they become complete (a video needs the order), rendering one itself whenever the
// next to write is not there yet.
struct FrameUnits {
    const AnimatedScene& scene;
    const RenderFlags& flags;
    const std::vector<double>& times;
    const std::vector<Aov>& aovs;
    std::optional<SceneDescription> first;  // frame 0's, read and checked already
    int rank = 0;
    int ranks = 1;
    Stats& stats;

    // The scene of list entry `index` (a message and MPI_Abort on an error: a frame's error is
    // this rank's alone, and the others must not wait for it).
    SceneDescription descriptionOf(std::size_t index) {
        if (index == 0 && first) {
            SceneDescription d = std::move(*first);
            first.reset();
            return d;
        }
        int exitCode = kExitOk;
        std::string message;
        std::optional<SceneDescription> d =
            sceneAt(scene, flags.scene, times[index], "render", exitCode, false, &message);
        if (!d) {
            fmt::print(stderr, "illum-mpi: rank {}: {}\n", rank, message);
            MPI_Abort(MPI_COMM_WORLD, exitCode);
        }
        return std::move(*d);
    }

    // Renders list entry `index` into `images`, building on `previous`.
    void render(std::size_t index, std::optional<Scene>& previous, FrameImages& images) {
        Scene current(descriptionOf(index), previous ? &*previous : nullptr);
        const OutputSettings& out = current.description().output;
        images.allocate(out.width, out.height, aovs.size());
        RenderOptions options;
        options.cancel = &cancelRender;
        options.threads = flags.threads;
        options.aovs = aovs;
        const auto start = std::chrono::steady_clock::now();
        renderInto(current, images.image, options, nullptr, &images.aovs);
        if (cancelRender.load()) throw Error("interrupted");
        stats.busy += secondsSince(start);
        ++stats.tiles;  // frames, in this mode
        previous = std::move(current);
    }

    void worker() {
        std::optional<Scene> previous;
        FrameImages images;
        const bool testExit = exitsForTest(rank);
        for (;;) {
            int asking = rank;
            MPI_Send(&asking, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
            Grant g;
            MPI_Recv(&g, 3, MPI_INT, 0, kGrant, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            if (g.frame < 0) return;
            if (testExit) std::_Exit(3);
            render(static_cast<std::size_t>(g.frame), previous, images);
            MPI_Send(&g, 3, MPI_INT, 0, kFrame, MPI_COMM_WORLD);
            for (Image* img : images.all())
                MPI_Send(img->pixels.data(), static_cast<int>(img->pixels.size()), MPI_FLOAT, 0,
                         kFrameData, MPI_COMM_WORLD);
        }
    }

    void root(int width, int height, const std::function<void(FrameImages&, std::size_t)>& write) {
        const int total = static_cast<int>(times.size());
        std::atomic<int> next{0};
        std::mutex mutex;
        std::condition_variable arrived;
        std::map<int, FrameImages> ready;  // complete, not yet written
        std::vector<FrameImages> spare;    // written, for reuse
        std::atomic<bool> stop{false};
        const auto take = [&] {
            FrameImages images;
            if (!spare.empty()) {
                images = std::move(spare.back());
                spare.pop_back();
            }
            images.allocate(width, height, aovs.size());
            return images;
        };
        std::thread comm([&] {
            int toldDone = 0, outstanding = 0;
            Poller poll;
            while ((toldDone < ranks - 1 || outstanding > 0) && !stop.load()) {
                MPI_Status status;
                if (!poll.next(status)) continue;
                const auto start = std::chrono::steady_clock::now();
                if (status.MPI_TAG == kRequest) {
                    takeRequest(status);
                    Grant g{next.fetch_add(1), 0, 0};
                    if (g.frame >= total) {
                        g.frame = -1;
                        ++toldDone;
                    } else {
                        ++outstanding;
                    }
                    MPI_Send(&g, 3, MPI_INT, status.MPI_SOURCE, kGrant, MPI_COMM_WORLD);
                    ++stats.requests;
                } else if (status.MPI_TAG == kFrame) {
                    Grant g;
                    MPI_Recv(&g, 3, MPI_INT, status.MPI_SOURCE, kFrame, MPI_COMM_WORLD,
                             MPI_STATUS_IGNORE);
                    FrameImages images;
                    {
                        const std::lock_guard<std::mutex> lock(mutex);
                        images = take();
                    }
                    for (Image* img : images.all())
                        MPI_Recv(img->pixels.data(), static_cast<int>(img->pixels.size()),
                                 MPI_FLOAT, status.MPI_SOURCE, kFrameData, MPI_COMM_WORLD,
                                 MPI_STATUS_IGNORE);
                    {
                        const std::lock_guard<std::mutex> lock(mutex);
                        ready.emplace(g.frame, std::move(images));
                        --outstanding;
                    }
                    arrived.notify_one();
                }
                stats.schedule += secondsSince(start);
                ++stats.messages;
            }
        });
        try {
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
                // The next frame to write is another rank's: wait for it (a rank that dies
                // ends the job through mpirun; Ctrl-C raises the flag).
                arrived.wait_for(lock, std::chrono::milliseconds(50));
                if (cancelRender.load()) throw Error("interrupted");
            }
        } catch (...) {
            stop = true;
            comm.join();
            throw;
        }
        comm.join();
    }
};

// Every rank's outcome of a step: 0, or the exit code of the first rank that failed, whose
// message rank 0 prints with its rank.
int agree(int rank, int ranks, int exitCode, const std::string& message) {
    const int mine = exitCode == kExitOk ? ranks : rank;
    int first = ranks;
    MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    if (first == ranks) return kExitOk;
    int code = exitCode;
    MPI_Bcast(&code, 1, MPI_INT, first, MPI_COMM_WORLD);
    if (first != 0) {
        if (rank == first) {
            MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kResult,
                     MPI_COMM_WORLD);
        } else if (rank == 0) {
            MPI_Status status;
            MPI_Probe(first, kResult, MPI_COMM_WORLD, &status);
            int size = 0;
            MPI_Get_count(&status, MPI_CHAR, &size);
            std::string text(static_cast<std::size_t>(size), '\0');
            MPI_Recv(text.data(), size, MPI_CHAR, first, kResult, MPI_COMM_WORLD,
                     MPI_STATUS_IGNORE);
            fmt::print(stderr, "illum-mpi: rank {}: {}\n", first, text);
        }
    } else if (rank == 0 && !message.empty()) {
        fmt::print(stderr, "{}\n", message);
    }
    return code;
}

// Standard error captured while it lives (`active`), so that what every rank would print
// is said once: rank 0 prints, the others' words become agree()'s message.
class StderrCapture {
  public:
    explicit StderrCapture(bool active) {
        if (!active) return;
        std::fflush(stderr);
        file_ = std::tmpfile();
        if (!file_) return;
        saved_ = ::dup(2);
        ::dup2(::fileno(file_), 2);
    }
    StderrCapture(const StderrCapture&) = delete;
    StderrCapture& operator=(const StderrCapture&) = delete;
    ~StderrCapture() { (void)text(); }

    /// What was printed (its last newline dropped); the capture ends.
    std::string text() {
        if (!file_) return {};
        std::fflush(stderr);
        ::dup2(saved_, 2);
        ::close(saved_);
        std::string out;
        std::rewind(file_);
        char buffer[4096];
        for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file_)) > 0;)
            out.append(buffer, n);
        std::fclose(file_);
        file_ = nullptr;
        if (!out.empty() && out.back() == '\n') out.pop_back();
        return out;
    }

  private:
    std::FILE* file_ = nullptr;
    int saved_ = -1;
};

// `illum-mpi grid`: the cells are the units of work, handed out by rank 0 one at a time as
// ranks ask (its main thread taking them from the same counter); each rank renders its cells
// one after another with its threads, on scenes built from its own first cell's (the geometry
// shared as `illum grid` shares it), and sends each as its 8-bit pixels; rank 0 composes and
// writes the figure as `illum grid` does.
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
    const int total = static_cast<int>(job->cells.size());
    std::vector<std::unique_ptr<Scene>> scenes(job->cells.size());
    std::vector<DrawPicture> cells(job->cells.size());
    const std::size_t bytes = static_cast<std::size_t>(job->cellWidth) * job->cellHeight * 3;
    const auto renderOne = [&](int i) {
        const auto index = static_cast<std::size_t>(i);
        if (!scenes[0]) scenes[0] = std::make_unique<Scene>(SceneDescription(job->cells[0]));
        const Scene* scene = scenes[0].get();
        if (index > 0) {
            scenes[index] = std::make_unique<Scene>(std::move(job->cells[index]), scenes[0].get());
            scene = scenes[index].get();
        }
        cells[index] = renderCell(*scene, &cancelRender);
        if (index > 0) scenes[index].reset();
        if (cancelRender.load()) throw Error("interrupted");
    };
    const auto run = [&](const auto& body) {
        if (f.threads > 0) {
            tbb::task_arena arena(f.threads);
            arena.execute(body);
        } else {
            body();
        }
    };
    try {
        const auto start = std::chrono::steady_clock::now();
        if (rank != 0) {
            const bool testExit = exitsForTest(rank);
            for (;;) {
                int asking = rank;
                MPI_Send(&asking, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
                Grant g;
                MPI_Recv(&g, 3, MPI_INT, 0, kGrant, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
                if (g.frame < 0) break;
                if (testExit) std::_Exit(3);
                run([&] { renderOne(g.frame); });
                MPI_Send(&g, 3, MPI_INT, 0, kCell, MPI_COMM_WORLD);
                MPI_Send(cells[static_cast<std::size_t>(g.frame)].rgb.data(),
                         static_cast<int>(bytes), MPI_BYTE, 0, kCellData, MPI_COMM_WORLD);
                cells[static_cast<std::size_t>(g.frame)] = DrawPicture{};
            }
            return kExitOk;
        }
        std::atomic<int> next{0};
        std::atomic<int> completed{0};
        std::atomic<bool> stop{false};
        std::thread comm([&] {
            int toldDone = 0;
            Poller poll;
            while ((toldDone < ranks - 1 || completed.load() < total) && !stop.load()) {
                MPI_Status status;
                if (!poll.next(status)) continue;
                if (status.MPI_TAG == kRequest) {
                    takeRequest(status);
                    Grant g{next.fetch_add(1), 0, 0};
                    if (g.frame >= total) {
                        g.frame = -1;
                        ++toldDone;
                    }
                    MPI_Send(&g, 3, MPI_INT, status.MPI_SOURCE, kGrant, MPI_COMM_WORLD);
                } else if (status.MPI_TAG == kCell) {
                    Grant g;
                    MPI_Recv(&g, 3, MPI_INT, status.MPI_SOURCE, kCell, MPI_COMM_WORLD,
                             MPI_STATUS_IGNORE);
                    DrawPicture& cell = cells[static_cast<std::size_t>(g.frame)];
                    cell.rgb.resize(bytes);
                    MPI_Recv(cell.rgb.data(), static_cast<int>(bytes), MPI_BYTE, status.MPI_SOURCE,
                             kCellData, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
                    cell.width = job->cellWidth;
                    cell.height = job->cellHeight;
                    cell.srgb = job->cells[0].output.encoding == Encoding::srgb;
                    ++completed;
                }
            }
        });
        try {
            for (int i = next.fetch_add(1); i < total; i = next.fetch_add(1)) {
                run([&] { renderOne(i); });
                ++completed;
            }
            while (completed.load() < total) {
                if (cancelRender.load()) throw Error("interrupted");
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
        } catch (...) {
            stop = true;
            comm.join();
            throw;
        }
        comm.join();
        writeGrid(f, *job, cells, secondsSince(start));
    } catch (const Error& e) {
        if (cancelRender.load()) {
            const int code =
                rank == 0 ? stoppedExit("nothing written")
                          : (stopSignal.load() == SIGTERM ? kExitTerminated : kExitInterrupted);
            MPI_Abort(MPI_COMM_WORLD, code);
        }
        fmt::print(stderr, "illum-mpi: rank {}: {}\n", rank, e.what());
        MPI_Abort(MPI_COMM_WORLD, e.location().file == f.output ? kExitOutput : kExitBadInput);
    }
    return kExitOk;
}

int runMpi(const RenderFlags& f, Units units, int rank, int ranks) {
    std::string message;
    int exitCode = kExitOk;
    const std::optional<std::vector<Aov>> aovs = parseAovFlag(f.aovs);
    if (!aovs) return kExitUsage;  // the same on every rank: each printed nothing else
    SceneFlags sceneFlags = f.scene;
    if (!f.only.empty()) sceneFlags.overrides.push_back("model.terms=[" + f.only + "]");
    // Ctrl-C (mpirun passes it on) stops a model's read too; its size is checked first.
    const StopSignals signals;
    std::optional<AnimatedScene> scene;
    {
        const ScopedLoadLimits limits(loadLimitsOf(f));
        scene = loadAnimatedScene(sceneFlags, "render", exitCode, &message);
    }
    if (const int code = agree(rank, ranks, exitCode, message)) return code;

    // What to write, decided on rank 0 as `illum render` decides it.
    message.clear();
    exitCode = kExitOk;
    std::optional<OutputPlan> plan;
    if (rank == 0) plan = planOutput(f, *scene, *aovs, "illum-mpi", exitCode, &message);
    if (plan && plan->animation && plan->frames.empty() && !f.quiet)
        fmt::print(stderr, "illum-mpi: all {} frames are written already -> {}\n", plan->wanted,
                   plan->output);
    const std::string output = outputOf(f, *scene);  // the same on every rank
    const bool pattern = isFramePattern(output);
    const std::optional<VideoFormat> video = videoFormatFor(output);
    const AnimationSettings& animation = scene->animation();
    std::vector<int> frames;
    std::vector<double> times;
    int step = 1;
    if (plan && plan->animation) {
        frames = plan->frames;
        for (const int k : frames) times.push_back(animation.timeOf(k));
        step = plan->step;
    } else if (plan) {
        frames.push_back(0);
        times.push_back(plan->time);
    }
    if (const int code = agree(rank, ranks, rank == 0 ? exitCode : kExitOk, message)) return code;
    // Rank 0's list of frames (the files it found written already) for every rank.
    int count = static_cast<int>(frames.size());
    MPI_Bcast(&count, 1, MPI_INT, 0, MPI_COMM_WORLD);
    frames.resize(static_cast<std::size_t>(count));
    times.resize(static_cast<std::size_t>(count));
    MPI_Bcast(frames.data(), count, MPI_INT, 0, MPI_COMM_WORLD);
    MPI_Bcast(times.data(), count, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    MPI_Bcast(&step, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (count == 0) return kExitOk;  // every frame written already (rank 0 said so)

    const bool frameUnits = units == Units::frames ||
                            (units == Units::automatic && (pattern || video) && count >= 2 * ranks);
    if (units == Units::frames && !(pattern || video)) {
        if (rank == 0)
            fmt::print(stderr, "illum-mpi render: error: --units frames: for frames or a video\n");
        return kExitUsage;
    }
    std::unique_ptr<VideoWriter> videoWriter;
    FrameImages images;
    NodeWindow window(rank);
    std::optional<Scene> previous;
    Stats stats;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < frames.size(); ++i) {
        message.clear();
        exitCode = kExitOk;
        std::optional<SceneDescription> description =
            sceneAt(*scene, f.scene, times[i], "render", exitCode, rank == 0 && i == 0, &message);
        if (description && i == 0 && rank == 0) {
            if (const auto refused = checkLimits(*description, f, static_cast<int>(aovs->size()),
                                                 static_cast<int>(frames.size())))
                exitCode = *refused;  // checkLimits printed why
        }
        if (description && i == 0 && rank == 0 && video && exitCode == kExitOk) {
            VideoOptions options;
            options.fps = animation.fps / step;
            options.quality = f.quality;
            options.encoding = description->output.encoding;
            try {
                videoWriter = VideoWriter::open(output, description->output.width,
                                                description->output.height, options);
            } catch (const MissingProgram& e) {
                message = "illum-mpi render: error: " + e.message();
                exitCode = kExitUsage;
            } catch (const Error& e) {
                message = fmt::format("illum-mpi render: {}", e.what());
                exitCode = kExitOutput;
            }
        }
        if (const int code = agree(rank, ranks, exitCode, message)) return code;
        if (frameUnits) {
            // Every frame from here, whole frames a rank (i is 0).
            try {
                FrameUnits work{*scene, f,     times, *aovs, std::move(description),
                                rank,   ranks, stats};
                if (rank == 0) {
                    const OutputSettings& out = work.first->output;
                    const Encoding encoding = out.encoding;
                    work.root(out.width, out.height, [&](FrameImages& done, std::size_t k) {
                        if (videoWriter) {
                            videoWriter->addFrame(done.image);
                        } else {
                            writeImageAndAovs(done.image, done.aovs, *aovs,
                                              framePath(output, frames[k]), encoding, f, pattern);
                        }
                    });
                } else {
                    work.worker();
                }
            } catch (const Error& e) {
                if (cancelRender.load()) {
                    videoWriter.reset();
                    const int code =
                        rank == 0
                            ? stoppedExit(video ? "nothing written" : "complete frames kept")
                            : (stopSignal.load() == SIGTERM ? kExitTerminated : kExitInterrupted);
                    MPI_Abort(MPI_COMM_WORLD, code);
                }
                fmt::print(stderr, "illum-mpi: rank {}: {}\n", rank, e.what());
                MPI_Abort(MPI_COMM_WORLD,
                          e.location().file == output ? kExitOutput : kExitBadInput);
            }
            break;
        }
        try {
            Scene current(std::move(*description), previous ? &*previous : nullptr);
            const OutputSettings& out = current.description().output;
            images.allocate(out.width, out.height, aovs->size());
            window.ensure(out.width, out.height, aovs->size() + 1);
            RenderOptions options;
            options.cancel = &cancelRender;
            options.threads = f.threads;
            options.aovs = *aovs;
            if (rank == 0) {
                renderFrameRoot(current, images, window, options, frames[i], ranks, stats);
                if (cancelRender.load()) throw Error("interrupted");
                {
                    if (videoWriter) {
                        videoWriter->addFrame(images.image);
                    } else {
                        writeImageAndAovs(images.image, images.aovs, *aovs,
                                          pattern ? framePath(output, frames[i]) : output,
                                          out.encoding, f, pattern);
                    }
                }
            } else {
                renderFrameWorker(current, images, window, options, rank, stats);
                if (cancelRender.load()) throw Error("interrupted");
            }
            previous = std::move(current);
        } catch (const Error& e) {
            if (cancelRender.load()) {
                // Stopped by a signal: the others may be waiting on this rank, so the job ends
                // at once (complete frames stay; a video's temporary file is removed).
                videoWriter.reset();
                const int code =
                    rank == 0 ? stoppedExit(video ? "nothing written" : "complete frames kept")
                              : (stopSignal.load() == SIGTERM ? kExitTerminated : kExitInterrupted);
                MPI_Abort(MPI_COMM_WORLD, code);
            }
            // A failed write or render on one rank stops them all at once.
            fmt::print(stderr, "illum-mpi: rank {}: {}\n", rank, e.what());
            MPI_Abort(MPI_COMM_WORLD, e.location().file == output ? kExitOutput : kExitBadInput);
        }
    }
    if (rank == 0 && videoWriter) {
        try {
            videoWriter->finish();
        } catch (const Error& e) {
            fmt::print(stderr, "illum-mpi render: {}\n", e.what());
            MPI_Abort(MPI_COMM_WORLD, kExitOutput);
        }
    }
    // Load balance: every rank's busy time and tiles, gathered on rank 0.
    const double mine[3] = {stats.busy, static_cast<double>(stats.tiles), stats.schedule};
    std::vector<double> all(static_cast<std::size_t>(3 * ranks));
    MPI_Gather(mine, 3, MPI_DOUBLE, all.data(), 3, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    if (rank == 0 && !f.quiet) {
        double most = 0.0, sum = 0.0;
        std::string tiles;
        for (std::size_t r = 0; r < static_cast<std::size_t>(ranks); ++r) {
            most = std::max(most, all[3 * r]);
            sum += all[3 * r];
            tiles += fmt::format("{}{}", r ? " " : "", static_cast<long long>(all[3 * r + 1]));
        }
        fmt::print(
            stderr,
            "illum-mpi: {} frames on {} ranks in {:.2f} s, rendering {:.1f} ms (the busiest "
            "rank); {} per rank {}; busiest rank {:.1f}% over the mean; rank 0's scheduling "
            "{:.1f} us a message ({} requests) -> {}\n",
            frames.size(), ranks, secondsSince(start), most * 1e3, frameUnits ? "frames" : "tiles",
            tiles, sum > 0 ? (most / (sum / ranks) - 1.0) * 100.0 : 0.0,
            stats.messages ? stats.schedule / static_cast<double>(stats.messages) * 1e6 : 0.0,
            stats.requests, output);
    }
    return kExitOk;
}

}  // namespace

int run(int argc, char** argv) {
    // Open MPI: the node's shared window (NodeWindow) in memory, not in a file of the session
    // folder under /tmp, which the kernel would write back to disk during a long render.
    ::setenv("OMPI_MCA_shmem_mmap_relocate_backing_file", "-1", 0);
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
    int rank = 0, ranks = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    if (provided < MPI_THREAD_SERIALIZED) {
        if (rank == 0)
            fmt::print(stderr, "illum-mpi: error: the MPI library does not allow threads\n");
        MPI_Finalize();
        return kExitUsage;
    }
    CLI::App app{
        "illum-mpi: `illum render` and `illum grid` across the ranks of an MPI job (mpirun -np "
        "N)"};
    app.set_version_flag("--version", std::string(kVersion));
    app.require_subcommand(1);
    RenderFlags flags;
    CLI::App* render = addRenderCommand(app, flags);
    GridFlags gridFlags;
    CLI::App* grid = addGridCommand(app, gridFlags);
    Units units = Units::automatic;
    render
        ->add_option("--units", units,
                     "What a rank takes at a time: tiles of each frame, or whole frames "
                     "(default auto: frames for an animation of at least 2 frames a rank)")
        ->transform(CLI::CheckedTransformer(
            std::map<std::string, Units>{
                {"auto", Units::automatic}, {"tiles", Units::tiles}, {"frames", Units::frames}},
            CLI::ignore_case));
    int code = kExitOk;
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // Every rank parses the same arguments: rank 0 speaks for them.
        if (rank == 0) {
            if (e.get_exit_code() == 0) {
                app.exit(e);
            } else {
                fmt::print(stderr, "illum-mpi: error: {}\n", e.what());
            }
        }
        code = e.get_exit_code() == 0 ? kExitOk : kExitUsage;
        MPI_Finalize();
        return code;
    }
    if (render->parsed()) code = runMpi(flags, units, rank, ranks);
    if (grid->parsed()) code = runMpiGrid(gridFlags, rank, ranks);
    MPI_Finalize();
    return code;
}

}  // namespace illum::mpi

int main(int argc, char** argv) { return illum::mpi::run(argc, argv); }
