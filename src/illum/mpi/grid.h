// SPDX-License-Identifier: Apache-2.0
#pragma once

// `illum-mpi grid`: `illum grid` with its cells shared over the ranks.

#include "illum/app/grid_command.h"

namespace illum::mpi {

/// `illum grid` with `flags` across the job's `ranks` ranks: the exit code.
int runMpiGrid(const app::GridFlags& flags, int rank, int ranks);

}  // namespace illum::mpi
