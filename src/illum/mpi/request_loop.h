// SPDX-License-Identifier: Apache-2.0
#pragma once

// Handing out work: rank 0's one loop answering the other ranks' requests and taking their
// results, whatever the units (a frame's tiles, whole frames, a grid's cells), and the other
// ranks' loop asking for whole units.

#include <mpi.h>

#include <atomic>
#include <functional>
#include <optional>
#include <thread>

#include "illum/mpi/protocol.h"

namespace illum::mpi {

/// Rank 0's wait for the next message: MPI_Iprobe, and while nothing comes a sleep backing off
/// from 50 µs to 1 ms, so that waking to poll takes no time from the rendering threads (a
/// request waits at most a millisecond); while results are arriving (`busy`), 20 µs, so that
/// their transfer goes on.
class Poller {
  public:
    /// Whether a message is there (its envelope in `status`); false after a sleep.
    bool next(MPI_Status& status, bool busy = false);

  private:
    int idle_ = 50;  // µs
};

/// What rank 0's request loop hands out and takes back. Every function runs on the loop's
/// thread.
struct RequestHandlers {
    /// The next piece of work for a rank that asks; nullopt when none is left.
    std::function<std::optional<Grant>()> grant;
    /// A message other than a request (a result, whose envelope is `status`): received by it.
    std::function<void(const MPI_Status& status)> receive;
    /// Whether results are still to come: the loop ends once none is and every other rank has
    /// heard that no work is left.
    std::function<bool()> pending;
    /// Optional, before each poll: moves the results in flight on; whether some still are.
    std::function<bool()> progress;
};

/// Rank 0's thread answering the other ranks while its own threads render, for one stretch of
/// work (a frame's tiles, the frames, the cells). It ends by itself when the work is done, or
/// after Ctrl-C or SIGTERM; finish() waits for that. Destroyed unfinished (an error on rank 0),
/// it stops at once.
class RequestLoop {
  public:
    /// `stats`, when given, counts the requests and the time spent on each message.
    RequestLoop(RequestHandlers handlers, int ranks, Stats* stats);
    RequestLoop(const RequestLoop&) = delete;
    RequestLoop& operator=(const RequestLoop&) = delete;
    ~RequestLoop();

    /// Waits for the loop's end.
    void finish();

  private:
    void run();

    RequestHandlers handlers_;
    int ranks_;
    Stats* stats_;
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

/// The next of `total` whole units (frames, cells) taken from `next`, for a request; nullopt
/// when every one is taken.
std::optional<Grant> nextUnit(std::atomic<int>& next, int total);

/// Another rank's loop over whole units (frames, cells): asks rank 0 for one, does it with
/// `unit` (which renders it and sends it back), until rank 0 has no more.
void workUntilDone(int rank, const std::function<void(const Grant& grant)>& unit);

}  // namespace illum::mpi
