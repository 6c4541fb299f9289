// SPDX-License-Identifier: Apache-2.0
#pragma once

// What `illum render` makes of an animation (docs/animation.md): the frames to render
// (--frames A:B[:STEP]) and the file of each frame (-o frames/f-####.png).

#include <optional>
#include <string>
#include <vector>

namespace illum::app {

/// Frames A, A + STEP, … up to B (inclusive), as `--frames A:B[:STEP]` names them.
struct FrameRange {
    int first = 0;
    int last = 0;
    int step = 1;

    std::vector<int> frames() const;
};

/// Parses "A:B" or "A:B:STEP" (A ≤ B, STEP ≥ 1, every frame below `count`); the message of
/// the error is returned in `error` and nullopt.
std::optional<FrameRange> parseFrameRange(const std::string& text, int count, std::string& error);

/// True when `path` names frames: it holds a run of '#'.
bool isFramePattern(const std::string& path);
/// Checks the pattern: one run of '#', in the file's name and not its folder; "" when good.
std::string framePatternError(const std::string& path);
/// The file of frame `frame`: the run of '#' replaced by the number, zero-padded to the run's
/// length ("f-####.png", 7 → "f-0007.png"; a number longer than the run is written whole).
std::string framePath(const std::string& pattern, int frame);

}  // namespace illum::app
