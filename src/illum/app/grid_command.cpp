// SPDX-License-Identifier: Apache-2.0
#include "illum/app/grid_command.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <tuple>

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "illum/app/exit_codes.h"
#include "illum/app/flag_values.h"
#include "illum/app/render_command.h"
#include "illum/app/render_parts.h"
#include "illum/app/scene_loading.h"
#include "illum/image/srgb.h"
#include "illum/io/scene_yaml.h"
#include "illum/output/figure_words.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"
#include "illum/util/error.h"

namespace illum::app {

namespace {

constexpr Colour8 kInk{26, 26, 26};

// Words of `text` broken into lines no wider than `width` at `size`.
std::vector<std::string> wrapText(const std::string& text, double width, double size,
                                  const Font& font) {
    std::vector<std::string> lines;
    std::string line;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find(' ', start);
        if (end == std::string::npos) end = text.size();
        const std::string word = text.substr(start, end - start);
        start = end + 1;
        if (word.empty()) continue;
        std::string longer = line;
        if (!longer.empty()) longer += ' ';
        longer += word;
        if (!line.empty() && font.width(longer, size) > width) {
            lines.push_back(line);
            line = word;
        } else {
            line = longer;
        }
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

// "n = 3, 5, 10": an axis's values after its symbol, as the lecture's captions list them;
// the paths of a zipped axis one after the other, "; " between.
std::string axisList(const GridAxis& axis) {
    std::string all;
    for (const GridPath& p : axis.paths) {
        std::string list;
        for (const std::string& v : p.values)
            list += (list.empty() ? "" : ", ") + axisValue(p.path, v);
        const std::string symbol = axisSymbol(p.path);
        all += (all.empty() ? "" : "; ") +
               (symbol.empty() ? list : fmt::format("{} = {}", symbol, list));
    }
    return all;
}

// The caption a grid has without --caption.
std::string defaultCaption(const GridAxis& rows, const GridAxis& cols) {
    std::string caption;
    if (!cols.paths.empty())
        caption = fmt::format(fmt::runtime(figureWord("grid.caption.columns")), axisList(cols));
    if (!rows.paths.empty())
        caption += (caption.empty() ? "" : " ") +
                   fmt::format(fmt::runtime(figureWord("grid.caption.rows")), axisList(rows));
    return caption;
}

// The label lines of position `i` along `axis`, one per path.
std::vector<std::string> labelLines(const GridAxis& axis, int i) {
    std::vector<std::string> lines;
    for (const GridPath& p : axis.paths)
        lines.push_back(axisLabel(p.path, p.values[static_cast<std::size_t>(i)]));
    return lines;
}

int gridUsage(const std::string& message) {
    fmt::print(stderr, "illum grid: error: {}\n", message);
    return kExitUsage;
}

}  // namespace

GridPath parseGridPath(const std::string& spec) {
    const std::size_t eq = spec.find('=');
    if (eq == std::string::npos)
        throw Error("expected PATH=v1,v2,..., e.g. materials.shiny.n=3,10,27");
    GridPath axis{spec.substr(0, eq), {}};
    if (axis.path.empty()) throw Error("the scene path before '=' is empty");
    const std::string list = spec.substr(eq + 1);
    if (list.empty()) throw Error(fmt::format("the list of values of '{}' is empty", axis.path));
    int depth = 0;
    std::string value;
    const auto push = [&]() {
        const auto first = value.find_first_not_of(' ');
        const auto last = value.find_last_not_of(' ');
        if (first == std::string::npos)
            throw Error(fmt::format("an empty value in the list of '{}'", axis.path));
        axis.values.push_back(value.substr(first, last - first + 1));
        value.clear();
    };
    for (char c : list) {
        if (c == '[' || c == '{') ++depth;
        if (c == ']' || c == '}') --depth;
        if (c == ',' && depth == 0) {
            push();
        } else {
            value += c;
        }
    }
    push();
    return axis;
}

namespace {

// composeGrid's layout with labels of at least `minSize` pixels; `labelSize` receives the
// size used.
Drawing layoutGrid(const GridAxis& rows, const GridAxis& cols,
                   const std::vector<DrawPicture>& cells, const std::string& title,
                   const std::string& caption, double minSize, double& labelSize) {
    const Font& font = Font::figureFont();
    const int nRows = rows.size(), nCols = cols.size();
    const int cellW = cells.front().width, cellH = cells.front().height;
    const int gap = std::max(4, static_cast<int>(std::lround(0.03 * std::min(cellW, cellH))));
    const int gridW = nCols * cellW + (nCols - 1) * gap;
    const int gridH = nRows * cellH + (nRows - 1) * gap;
    std::vector<std::vector<std::string>> rowLabels, colLabels;
    for (int r = 0; r < nRows && !rows.paths.empty(); ++r) rowLabels.push_back(labelLines(rows, r));
    for (int c = 0; c < nCols && !cols.paths.empty(); ++c) colLabels.push_back(labelLines(cols, c));
    // Labels at 4.5% of the panels' height (at least 14 px), so that with the title, the
    // labels' band and the caption around the panels they stay above 2% of the figure's
    // height, legible on a slide; smaller where a column's label would be wider than its
    // column.
    double size = std::max(14.0, 0.045 * std::max(gridH, gridW / 2));
    double widest = 0.0;
    for (const auto& lines : colLabels)
        for (const std::string& line : lines) widest = std::max(widest, font.width(line, size));
    if (widest > 0.96 * cellW) size = std::max(10.0, size * 0.96 * cellW / widest);
    size = std::max(size, minSize);
    labelSize = size;
    const double pad = std::round(0.6 * size);
    const double lineH = std::ceil(font.ascent(size) + font.descent(size));
    double rowLabelW = 0.0;
    for (const auto& lines : rowLabels)
        for (const std::string& line : lines)
            rowLabelW = std::max(rowLabelW, font.width(line, size));

    const double left = rowLabels.empty() ? pad : std::ceil(pad + rowLabelW + pad);
    const double width = left + gridW + pad;
    const double titleSize = 1.2 * size;
    const double captionSize = std::max(0.85 * size, 10.0);
    const std::vector<std::string> titleLines =
        title.empty() ? std::vector<std::string>{}
                      : wrapText(title, width - 2 * pad, titleSize, font);
    const std::vector<std::string> captionLines =
        caption.empty() ? std::vector<std::string>{}
                        : wrapText(caption, width - 2 * pad, captionSize, font);
    const double titleLineH = std::ceil(font.ascent(titleSize) + font.descent(titleSize));
    const double captionLineH = std::ceil(font.ascent(captionSize) + font.descent(captionSize));

    Drawing d;
    double y = pad;
    for (const std::string& line : titleLines) {
        d.items.emplace_back(DrawText{width / 2, y + font.ascent(titleSize), line, titleSize,
                                      TextAnchor::middle, kInk});
        y += titleLineH;
    }
    if (!titleLines.empty()) y += pad / 2;
    if (!colLabels.empty()) {
        const std::size_t lines = colLabels.front().size();
        for (int c = 0; c < nCols; ++c)
            for (std::size_t k = 0; k < lines; ++k)
                d.items.emplace_back(DrawText{
                    left + c * (cellW + gap) + cellW / 2.0,
                    y + static_cast<double>(k) * lineH + font.ascent(size),
                    colLabels[static_cast<std::size_t>(c)][k], size, TextAnchor::middle, kInk});
        y += static_cast<double>(lines) * lineH + pad / 2;
    }
    const double top = std::ceil(y);
    for (int r = 0; r < nRows; ++r) {
        const double rowTop = top + r * (cellH + gap);
        if (!rowLabels.empty()) {
            const auto& lines = rowLabels[static_cast<std::size_t>(r)];
            // The block of lines centred on the row.
            const double blockTop =
                rowTop + cellH / 2.0 - static_cast<double>(lines.size()) * lineH / 2.0;
            for (std::size_t k = 0; k < lines.size(); ++k)
                d.items.emplace_back(DrawText{
                    left - pad, blockTop + static_cast<double>(k) * lineH + font.ascent(size),
                    lines[k], size, TextAnchor::end, kInk});
        }
        for (int c = 0; c < nCols; ++c) {
            DrawPicture cell = cells[static_cast<std::size_t>(r) * static_cast<std::size_t>(nCols) +
                                     static_cast<std::size_t>(c)];
            cell.x = left + c * (cellW + gap);
            cell.y = rowTop;
            d.items.emplace_back(std::move(cell));
        }
    }
    y = top + gridH + pad;
    for (const std::string& line : captionLines) {
        d.items.emplace_back(DrawText{width / 2, y + font.ascent(captionSize), line, captionSize,
                                      TextAnchor::middle, kInk});
        y += captionLineH;
    }
    if (!captionLines.empty()) y += pad / 2;
    d.width = static_cast<int>(std::ceil(width));
    d.height = static_cast<int>(std::ceil(y));
    return d;
}

}  // namespace

Drawing composeGrid(const GridAxis& rows, const GridAxis& cols,
                    const std::vector<DrawPicture>& cells, const std::string& title,
                    const std::string& caption) {
    double size = 0.0;
    Drawing d = layoutGrid(rows, cols, cells, title, caption, 0.0, size);
    // Labels narrowed to fit their columns may fall under 2% of the figure's height: then
    // they are laid out again at 2.1% of it, wider than their columns if need be.
    for (int pass = 0; pass < 3 && size < 0.02 * d.height; ++pass)
        d = layoutGrid(rows, cols, cells, title, caption, 0.021 * d.height, size);
    return d;
}

CLI::App* addGridCommand(CLI::App& app, GridFlags& f) {
    CLI::App* cmd = app.add_subcommand(
        "grid",
        "Render a scene over the values of one or two scene paths, as a labelled figure (.png "
        "or .svg).\n"
        "Examples:\n"
        "  illum grid examples/lecture/phong-grid/sphere.yaml --rows materials.sphere.ks=0.1,"
        "0.25,0.5 \\\n"
        "      --cols materials.sphere.n=3,5,10,27,200 -o grid.png\n"
        "  illum grid scene.yaml --cols lights.0.attenuation=none,linear,quadratic -o att.svg");
    addSceneFlags(*cmd, f.scene);
    addTimeFlag(*cmd, f.scene);
    cmd->add_option("--rows", f.rows,
                    "A scene path and its values, one row each: PATH=v1,v2,... (PATH as --set "
                    "names it); repeated, the paths vary together")
        ->type_name("PATH=V,...")
        ->expected(1)
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    cmd->add_option("--cols", f.cols,
                    "A scene path and its values, one column each; repeated, they vary together")
        ->type_name("PATH=V,...")
        ->expected(1)
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    cmd->add_option("-o,--output", f.output, "The figure: .png or .svg (panels embedded as PNG)")
        ->required();
    cmd->add_option("--title", f.title, "A title above the panels");
    cmd->add_option("--caption", f.caption,
                    "A caption below the panels (default: the values, \"Left to right, n = 3, "
                    "5 ... Top to bottom, Ks = ...\"; \"\" for none)");
    cmd->add_flag("--allow-large", f.allowLarge,
                  fmt::format("Render more than {} cells", kMaxGridCells));
    cmd->add_option("--threads", f.threads, "Worker threads (default: every core)")
        ->check(CLI::Range(1, 1024));
    cmd->add_flag("-q,--quiet", f.quiet, "No closing line");
    addLangFlag(*cmd, f.lang);
    return cmd;
}

std::optional<GridJob> prepareGrid(const GridFlags& f, int& exitCode) {
    setFigureLanguage(langOf(f.lang));  // the labels' and the caption's words
    const auto usage = [&](const std::string& message) -> std::optional<GridJob> {
        exitCode = gridUsage(message);
        return std::nullopt;
    };
    if (f.rows.empty() && f.cols.empty()) return usage("give --rows, --cols or both");
    GridAxis rows, cols;
    for (const auto& [flag, specs, axis] :
         {std::tuple{"--rows", &f.rows, &rows}, std::tuple{"--cols", &f.cols, &cols}}) {
        for (const std::string& spec : *specs) {
            try {
                axis->paths.push_back(parseGridPath(spec));
            } catch (const Error& e) {
                return usage(fmt::format("{}: {}", flag, e.message()));
            }
            const GridPath& added = axis->paths.back();
            if (added.values.size() != axis->paths.front().values.size())
                return usage(fmt::format(
                    "{} {}: {} values, and the first {} has {} (the paths of one axis vary "
                    "together)",
                    flag, added.path, added.values.size(), flag,
                    axis->paths.front().values.size()));
        }
    }
    std::vector<std::string> seen;
    for (const GridAxis* axis : {&rows, &cols})
        for (const GridPath& p : axis->paths) {
            if (std::find(seen.begin(), seen.end(), p.path) != seen.end())
                return usage(fmt::format("'{}' is varied twice", p.path));
            seen.push_back(p.path);
        }
    const int nRows = rows.size(), nCols = cols.size();
    const int cellCount = nRows * nCols;
    if (cellCount > kMaxGridCells && !f.allowLarge)
        return usage(
            fmt::format("{} cells ({} x {}) is more than {}: --allow-large renders "
                        "them",
                        cellCount, nRows, nCols, kMaxGridCells));
    if (!isDrawingPath(f.output))
        return usage(fmt::format("-o: '{}': a figure is written as .png or .svg", f.output));
    const std::filesystem::path parent = std::filesystem::path(f.output).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent)) {
        fmt::print(stderr, "illum grid: error: -o: the folder '{}' does not exist\n",
                   parent.string());
        exitCode = kExitOutput;
        return std::nullopt;
    }

    exitCode = kExitOk;
    const std::optional<AnimatedScene> base = loadAnimatedScene(f.scene, "grid", exitCode);
    if (!base) return std::nullopt;
    const std::string text = base->exportText();
    for (const auto& [flag, axis] : {std::pair{"--rows", &rows}, {"--cols", &cols}})
        for (const GridPath& p : axis->paths)
            if (const std::string problem = overridePathProblem(text, p.path); !problem.empty())
                return usage(fmt::format("{}: {}", flag, problem));

    // Every cell's scene, loaded and checked before anything renders.
    GridJob job;
    std::vector<SceneDescription>& descriptions = job.cells;
    for (int r = 0; r < nRows; ++r)
        for (int c = 0; c < nCols; ++c) {
            SceneFlags cellFlags = f.scene;
            for (const auto& [flag, axis, at] :
                 {std::tuple{"--rows", &rows, r}, std::tuple{"--cols", &cols, c}})
                for (const GridPath& p : axis->paths) {
                    const std::string spec = p.path + "=" + p.values[static_cast<std::size_t>(at)];
                    cellFlags.flagOverrides.emplace_back(spec, std::string(flag) + " " + spec);
                }
            const std::optional<AnimatedScene> cell =
                loadAnimatedScene(cellFlags, "grid", exitCode);
            if (!cell) return std::nullopt;
            std::optional<SceneDescription> description = sceneAt(
                *cell, cellFlags, f.scene.time.value_or(0.0), "grid", exitCode, r == 0 && c == 0);
            if (!description) return std::nullopt;
            descriptions.push_back(std::move(*description));
        }
    // The figure is held whole in memory, as 8-bit cells and then the composed picture.
    constexpr int kMaxCellSide = 16384;
    const int cellWidth = descriptions.front().output.width;
    const int cellHeight = descriptions.front().output.height;
    for (const SceneDescription& d : descriptions)
        if (d.output.width != cellWidth || d.output.height != cellHeight)
            return usage(fmt::format(
                "the cells differ in size ({}x{} and {}x{}): every cell is one image size",
                cellWidth, cellHeight, d.output.width, d.output.height));
    if (cellWidth > kMaxCellSide || cellHeight > kMaxCellSide)
        return usage(
            fmt::format("a cell of {}x{} pixels: a figure's cells are at most {} "
                        "pixels a side",
                        cellWidth, cellHeight, kMaxCellSide));
    const double figurePixels = static_cast<double>(cellWidth) * cellHeight * cellCount;
    if (figurePixels > 268435456.0)  // 2^28 pixels: 768 MiB at 3 bytes, as cells and figure
        return usage(fmt::format("{} cells of {}x{} pixels is more than 2^28 pixels in all",
                                 cellCount, cellWidth, cellHeight));
    job.rows = std::move(rows);
    job.cols = std::move(cols);
    job.cellWidth = cellWidth;
    job.cellHeight = cellHeight;
    return job;
}

DrawPicture renderCell(const Scene& scene, const std::atomic<bool>* cancel) {
    RenderOptions options;
    options.cancel = cancel;
    const Image image = render(scene, options);
    const Encoding encoding = scene.description().output.encoding;
    return DrawPicture{
        0, 0, image.width, image.height, toRgb8(image, encoding), encoding == Encoding::srgb};
}

void writeGrid(const GridFlags& f, const GridJob& job, const std::vector<DrawPicture>& cells,
               double seconds) {
    const Drawing figure = composeGrid(job.rows, job.cols, cells, f.title.value_or(""),
                                       f.caption.value_or(defaultCaption(job.rows, job.cols)));
    writeDrawing(figure, f.output);
    if (!f.quiet)
        fmt::print(stderr, "illum grid: {} x {} cells of {}x{}, rendered in {:.1f} ms -> {}\n",
                   job.rows.size(), job.cols.size(), job.cellWidth, job.cellHeight, seconds * 1e3,
                   f.output);
}

int runGrid(const GridFlags& f) {
    int exitCode = kExitOk;
    std::optional<GridJob> job = prepareGrid(f, exitCode);
    if (!job) return exitCode;
    std::vector<SceneDescription>& descriptions = job->cells;
    const StopSignals signals;
    try {
        const auto start = std::chrono::steady_clock::now();
        // The first cell is built whole; the others share its built geometry where only
        // materials, lights, the camera or the model change (Scene's reuse).
        std::vector<std::unique_ptr<Scene>> scenes(descriptions.size());
        std::vector<DrawPicture> cells(descriptions.size());
        const auto work = [&]() {
            scenes[0] = std::make_unique<Scene>(std::move(descriptions[0]));
            tbb::parallel_for(std::size_t{1}, scenes.size(), [&](std::size_t i) {
                scenes[i] = std::make_unique<Scene>(std::move(descriptions[i]), scenes[0].get());
            });
            // Cells in parallel, each one's tiles too (TBB nests them); each cell's pixels
            // are the same for any thread count, as a single render's are.
            tbb::parallel_for(std::size_t{0}, scenes.size(), [&](std::size_t i) {
                cells[i] = renderCell(*scenes[i], &cancelRender);
            });
        };
        if (f.threads > 0) {
            tbb::task_arena arena(f.threads);
            arena.execute(work);
        } else {
            work();
        }
        if (cancelRender.load()) throw Error("interrupted");
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        writeGrid(f, *job, cells, seconds);
    } catch (const Error& e) {
        if (cancelRender.load()) return stoppedExit("nothing written");
        fmt::print(stderr, "illum grid: {}\n", e.what());
        return e.location().file == f.output ? kExitOutput : kExitBadInput;
    }
    return kExitOk;
}

}  // namespace illum::app
