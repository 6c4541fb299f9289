// SPDX-License-Identifier: Apache-2.0
#pragma once

// `illum eval`: the model at points given by hand, the lecture's exercise as a command.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace illum::app {

struct EvalFlags {
    std::string probeFile;
    std::vector<std::string> points;
    std::vector<std::string> normals;
    std::string viewer;
    std::string viewerDirection;
    std::vector<std::string> lights;
    std::vector<std::string> lightDirections;
    std::string ka, kd, ks, n, od, os, ia;
    std::vector<std::string> ip;
    std::string specular;
    std::string attenuation;
    std::string kc, kl, kq;
    std::string sweepLight;
    std::string sweepViewer;
    int samples = 0;
    bool json = false;
    std::string plot;                ///< an SVG of I against t, for sweeps
    std::string plotSeconds;         ///< animate the plot: t from 0 to 1 in this many seconds
    std::string figure;              ///< the exercise drawn: geometry beside I(t), .svg or .png
    std::string figureT;             ///< the sweep's t the figure shows (default 0)
    std::string attenuationPlot;     ///< an SVG of f_att(d) under the four modes
    std::string distances = "1:20";  ///< its range of d, D0:D1
    std::string lang;                ///< --lang: "en", "pt" or "" (the environment's)
};

/// Adds the `eval` subcommand to `app`, storing into `flags`.
CLI::App* addEvalCommand(CLI::App& app, EvalFlags& flags);

/// Runs `illum eval`; returns the exit code.
int runEval(const EvalFlags& flags);

}  // namespace illum::app
