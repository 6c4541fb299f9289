// SPDX-License-Identifier: Apache-2.0
#include "illum/app/cli.h"

#include <cstdio>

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

int run(int argc, char** argv) {
    CLI::App app{
        "illum: classic local illumination (ambient, Lambert, Phong, Blinn-Phong, "
        "attenuation, depth cueing, refraction)"};
    app.set_version_flag("--version", std::string(kVersion));
    app.require_subcommand(1);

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

}  // namespace illum::app
