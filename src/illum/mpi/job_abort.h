// SPDX-License-Identifier: Apache-2.0
#pragma once

// How a rank ends the whole job: its part failed or a signal stopped it, and the other ranks
// may be waiting on it, so the job ends at once (MPI_Abort) from every such place through here.

#include <functional>
#include <string>
#include <utility>

#include "illum/util/error.h"

namespace illum::mpi {

/// Prints `message` (when not empty) and ends the job with `exitCode`.
[[noreturn]] void abortJob(int exitCode, const std::string& message);

/// What an Error on this rank ends the job with.
struct AbortPath {
    int rank = 0;
    /// An error in this file is the output's (exit 3); any other is the input's (1).
    std::string output;
    /// Rank 0's words on a stop by signal ("nothing written", "complete frames kept").
    const char* kept = "nothing written";
    /// On a stop by signal, before the job ends (a video's temporary file removed).
    std::function<void()> beforeStop;
};

/// Ends the job for `error`: after Ctrl-C or SIGTERM with the stop's exit code (130, 143;
/// rank 0 says what was kept), else with the error, said with this rank's number.
[[noreturn]] void abortJob(const AbortPath& path, const Error& error);

/// Runs `body`; an Error from it ends the job (abortJob).
template <class Body>
void runOrAbort(const AbortPath& path, Body&& body) {
    try {
        std::forward<Body>(body)();
    } catch (const Error& e) {
        abortJob(path, e);
    }
}

}  // namespace illum::mpi
