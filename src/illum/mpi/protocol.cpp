// SPDX-License-Identifier: Apache-2.0
#include "illum/mpi/protocol.h"

#include <cstdlib>

namespace illum::mpi {

void sendGrant(const Grant& grant, int destination, Tag tag) {
    MPI_Send(&grant, 3, MPI_INT, destination, tag, MPI_COMM_WORLD);
}

Grant receiveGrant(int source, Tag tag) {
    Grant grant;
    MPI_Recv(&grant, 3, MPI_INT, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return grant;
}

std::optional<Grant> askForWork(int rank) {
    int asking = rank;
    MPI_Send(&asking, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
    const Grant grant = receiveGrant(0, kGrant);
    if (grant.first < 0) return std::nullopt;
    return grant;
}

void takeRequest(const MPI_Status& status) {
    int asked = 0;
    MPI_Recv(&asked, 1, MPI_INT, status.MPI_SOURCE, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}

bool exitsForTest(int rank) {
    const char* value = std::getenv("ILLUM_MPI_TEST_EXIT_RANK");
    return value && std::atoi(value) == rank;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace illum::mpi
