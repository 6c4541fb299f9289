// SPDX-License-Identifier: Apache-2.0
#pragma once

// `illum grid`: one scene rendered over a grid of values of one or two scene paths, composed
// with the values labelled in the lecture's notation ("n = 27", "Ks = 0.5"), a title and a
// caption, as a PNG or an SVG (docs/cli.md, "illum grid").

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "illum/app/render_flags.h"
#include "illum/output/drawing.h"
#include "illum/scene/scene.h"
#include "illum/scene/scene_description.h"

namespace illum::app {

struct GridFlags {
    SceneFlags scene;
    /// "PATH=v1,v2,...": one row per value; several are zipped (the same count of values),
    /// each row taking its value of every one.
    std::vector<std::string> rows;
    std::vector<std::string> cols;  ///< the same for the columns
    std::string output;
    std::optional<std::string> title;
    std::optional<std::string> caption;  ///< absent: "Left to right, ... Top to bottom, ..."
    bool allowLarge = false;             ///< more than kMaxGridCells cells
    int threads = 0;
    bool quiet = false;
    std::string lang;  ///< --lang: the labels' and caption's words ("" : the environment's)
};

/// The most cells a grid has without --allow-large.
inline constexpr int kMaxGridCells = 64;

/// A scene path and its values as written.
struct GridPath {
    std::string path;
    std::vector<std::string> values;
};

/// One axis of a grid: one or more paths varied together (value i of each at position i).
struct GridAxis {
    std::vector<GridPath> paths;
    /// The positions along the axis: 1 for an axis without paths.
    int size() const { return paths.empty() ? 1 : static_cast<int>(paths[0].values.size()); }
};

/// "PATH=v1,v2,..." split at the commas outside brackets (so "[1, 0, 0]" is one value);
/// throws Error with the reason for a missing '=', an empty path, list or value.
GridPath parseGridPath(const std::string& spec);

/// The composed figure: `cells` (row-major, rows × cols pictures of one size) with their
/// labels (a line per path), `title` and `caption` (empty: none) laid out around them, text
/// at least 2% of the figure's height. Either axis may be without paths: one row or column.
Drawing composeGrid(const GridAxis& rows, const GridAxis& cols,
                    const std::vector<DrawPicture>& cells, const std::string& title,
                    const std::string& caption);

/// A grid ready to render: its axes and every cell's scene (row-major), all checked.
struct GridJob {
    GridAxis rows, cols;
    std::vector<SceneDescription> cells;
    int cellWidth = 0, cellHeight = 0;
};

/// Everything `illum grid` reads and checks before it renders; nullopt with `exitCode` set
/// and the message printed.
std::optional<GridJob> prepareGrid(const GridFlags& flags, int& exitCode);

/// One cell as the figure shows it: the render, in 8 bits.
DrawPicture renderCell(const Scene& scene, const std::atomic<bool>* cancel);

/// Composes `cells` and writes the figure to the flags' output (throws Error when the write
/// fails); unless quiet, the closing line.
void writeGrid(const GridFlags& flags, const GridJob& job, const std::vector<DrawPicture>& cells,
               double seconds);

/// Adds the `grid` subcommand to `app`, storing into `flags`.
CLI::App* addGridCommand(CLI::App& app, GridFlags& flags);

/// Runs `illum grid`; returns the exit code.
int runGrid(const GridFlags& flags);

}  // namespace illum::app
