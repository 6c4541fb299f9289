// SPDX-License-Identifier: Apache-2.0
#pragma once

// `illum-mpi render`: `illum render` across the ranks of an MPI job (docs/distributed.md).
// Every rank reads the scene itself (shared storage) and renders with its own threads, a
// frame's tiles (tile_unit.h) or whole frames (frame_unit.h) at a time; rank 0 gathers them and
// writes the files as `illum render` writes them, so the output is the same, bit for bit.

#include "illum/app/render_flags.h"

namespace illum::mpi {

/// How a frame list is shared: tiles of each frame over every rank, or whole frames a rank
/// (`--units`; auto: frames for an animation of at least two frames a rank, else tiles).
enum class Units { automatic, tiles, frames };

/// `illum render` with `flags` across the job's `ranks` ranks: the exit code.
int runMpi(const app::RenderFlags& flags, Units units, int rank, int ranks);

}  // namespace illum::mpi
