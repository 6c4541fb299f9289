// SPDX-License-Identifier: Apache-2.0
#include "illum/app/cli.h"

#include <cstdio>
#include <exception>
#include <new>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "illum/app/eval_command.h"
#include "illum/app/exit_codes.h"
#include "illum/app/explain_command.h"
#include "illum/app/grid_command.h"
#include "illum/app/render_command.h"
#include "illum/app/serve_command.h"
#include "illum/version.h"

namespace illum::app {

void addProgramFlags(CLI::App& app) {
    app.set_version_flag("--version", std::string(kVersion));
    app.require_subcommand(1);
}

namespace {

int runCommand(int argc, char** argv) {
    CLI::App app{
        "illum: classic local illumination (ambient, Lambert, Phong, Blinn-Phong, "
        "attenuation, depth cueing, refraction)"};
    addProgramFlags(app);

    EvalFlags evalFlags;
    CLI::App* eval = addEvalCommand(app, evalFlags);
    RenderFlags renderFlags;
    CLI::App* renderCmd = addRenderCommand(app, renderFlags);
    ExplainFlags explainFlags;
    CLI::App* explainCmd = addExplainCommand(app, explainFlags);
    GridFlags gridFlags;
    CLI::App* gridCmd = addGridCommand(app, gridFlags);
    ServeFlags serveFlags;
    CLI::App* serveCmd = addServeCommand(app, serveFlags);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);
        fmt::print(stderr, "illum: error: {}\n", e.what());
        return kExitUsage;
    }
    if (eval->parsed()) return runEval(evalFlags);
    if (renderCmd->parsed()) return runRender(renderFlags);
    if (explainCmd->parsed()) return runExplain(explainFlags);
    if (gridCmd->parsed()) return runGrid(gridFlags);
    if (serveCmd->parsed()) return runServe(serveFlags);
    return kExitUsage;
}

}  // namespace

int run(int argc, char** argv) {
    // What no command expects, memory or a thread the system refuses (an address-space limit,
    // no overcommit): a message and an exit code, not an abort. A file being written is
    // removed as the stack unwinds (util/atomic_file.h).
    try {
        return runCommand(argc, argv);
    } catch (const std::bad_alloc&) {
        std::fputs("illum: error: out of memory (the system refused an allocation)\n", stderr);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "illum: error: %s\n", e.what());
    }
    return kExitNoResources;
}

}  // namespace illum::app
