// SPDX-License-Identifier: Apache-2.0
// illum-mpi: `illum render` and `illum grid` across the ranks of an MPI job
// (docs/distributed.md): MPI started, the command line read, the command run.

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "illum/app/cli.h"
#include "illum/app/exit_codes.h"
#include "illum/app/grid_command.h"
#include "illum/app/render_command.h"
#include "illum/mpi/grid.h"
#include "illum/mpi/render_job.h"
#include "illum/version.h"

namespace illum::mpi {

namespace {

using namespace illum::app;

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
    addProgramFlags(app);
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

}  // namespace

}  // namespace illum::mpi

int main(int argc, char** argv) { return illum::mpi::run(argc, argv); }
