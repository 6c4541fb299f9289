// SPDX-License-Identifier: Apache-2.0
#pragma once

// Tiles as the units of work: one frame rendered by every rank, its 16×16 tiles handed out by
// rank 0 in shrinking chunks (guided self-scheduling) as the ranks ask for them, rank 0
// rendering tiles too and gathering them into its images.

#include "illum/mpi/protocol.h"
#include "illum/mpi/tile_transfer.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"

namespace illum::mpi {

/// One frame on rank 0: its threads take single tiles from the shared counter, while its
/// request loop answers the other ranks with chunks from the same counter and takes their
/// results into `images`.
void renderFrameRoot(const Scene& scene, FrameImages& images, const NodeWindow& window,
                     RenderOptions options, int frame, int ranks, Stats& stats);

/// One frame on another rank: chunks asked from rank 0 as the threads run out, each sent back
/// once all its tiles are rendered.
void renderFrameWorker(const Scene& scene, FrameImages& images, const NodeWindow& window,
                       RenderOptions options, int rank, Stats& stats);

}  // namespace illum::mpi
