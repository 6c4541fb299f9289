// SPDX-License-Identifier: Apache-2.0
#include "illum/mpi/job_abort.h"

#include <mpi.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

#include "illum/app/exit_codes.h"
#include "illum/app/render_parts.h"

namespace illum::mpi {

using namespace illum::app;

void abortJob(int exitCode, const std::string& message) {
    if (!message.empty()) fmt::print(stderr, "{}\n", message);
    MPI_Abort(MPI_COMM_WORLD, exitCode);
    std::_Exit(exitCode);  // MPI_Abort does not return
}

void abortJob(const AbortPath& path, const Error& error) {
    if (cancelRender.load()) {
        if (path.beforeStop) path.beforeStop();
        const int code = path.rank == 0
                             ? stoppedExit(path.kept)
                             : (stopSignal.load() == SIGTERM ? kExitTerminated : kExitInterrupted);
        abortJob(code, "");
    }
    abortJob(error.location().file == path.output ? kExitOutput : kExitBadInput,
             fmt::format("illum-mpi: rank {}: {}", path.rank, error.what()));
}

}  // namespace illum::mpi
