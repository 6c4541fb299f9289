// SPDX-License-Identifier: Apache-2.0
#pragma once

// illum-mpi's messages between the ranks (docs/distributed.md): their tags, the grant of work
// that a rank asks rank 0 for, and what every part of illum-mpi keeps of its work.

#include <mpi.h>

#include <chrono>
#include <optional>

namespace illum::mpi {

enum Tag : int {
    kRequest = 1,    // a rank asks rank 0 for work (4 bytes: the asking rank)
    kGrant = 2,      // rank 0's answer: a Grant
    kResult = 3,     // a chunk of tiles follows (its Grant); also agree()'s message
    kTiles = 4,      // the chunk's tiles, straight into rank 0's images (tileType)
    kInWindow = 5,   // a chunk of tiles is in the node's window (its Grant)
    kFrame = 6,      // a whole frame follows (its Grant)
    kFrameData = 7,  // one of the frame's images
    kCell = 8,       // a grid's cell follows (its Grant)
    kCellData = 9    // the cell's 8-bit pixels
};

/// A piece of work that rank 0 hands out: tiles [first, last) of frame `frame` (the tiles of a
/// frame), or the unit `frame` alone (whole frames, a grid's cells). Sent as 3 ints.
struct Grant {
    int frame = -1;
    int first = -1;
    int last = -1;
};

/// `grant` to rank `destination` under `tag`.
void sendGrant(const Grant& grant, int destination, Tag tag);
/// A Grant from rank `source` under `tag`.
Grant receiveGrant(int source, Tag tag);

/// Another rank: asks rank 0 for work; nullopt when there is no more.
std::optional<Grant> askForWork(int rank);

/// Rank 0: receives the request of the rank in `status` (its content is the rank, for
/// reading traces).
void takeRequest(const MPI_Status& status);

/// The test hook of docs/distributed.md: ILLUM_MPI_TEST_EXIT_RANK=k makes rank k exit in the
/// middle of its first unit of work, as a crashed or killed rank would.
bool exitsForTest(int rank);

/// What a rank did, for the load balance rank 0 reports.
struct Stats {
    double busy = 0.0;       // seconds in renderInto
    double schedule = 0.0;   // rank 0: seconds answering requests and unpacking results
    long long tiles = 0;     // tiles (or whole frames) rendered here
    long long requests = 0;  // rank 0: requests answered
    long long messages = 0;  // rank 0: requests and results handled
};

double secondsSince(std::chrono::steady_clock::time_point start);

}  // namespace illum::mpi
