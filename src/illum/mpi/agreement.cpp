// SPDX-License-Identifier: Apache-2.0
#include "illum/mpi/agreement.h"

#include <mpi.h>
#include <unistd.h>

#include <fmt/format.h>

#include "illum/app/exit_codes.h"
#include "illum/mpi/protocol.h"

namespace illum::mpi {

using app::kExitOk;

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

StderrCapture::StderrCapture(bool active) {
    if (!active) return;
    std::fflush(stderr);
    file_ = std::tmpfile();
    if (!file_) return;
    saved_ = ::dup(2);
    ::dup2(::fileno(file_), 2);
}

StderrCapture::~StderrCapture() { (void)text(); }

std::string StderrCapture::text() {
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

}  // namespace illum::mpi
