// SPDX-License-Identifier: Apache-2.0
#include "illum/app/frame_sequence.h"

#include <charconv>
#include <filesystem>

#include <fmt/format.h>

namespace illum::app {

std::vector<int> FrameRange::frames() const {
    std::vector<int> out;
    for (int k = first; k <= last; k += step) out.push_back(k);
    return out;
}

std::optional<FrameRange> parseFrameRange(const std::string& text, int count, std::string& error) {
    std::vector<int> parts;
    std::string_view rest(text);
    while (true) {
        const std::size_t colon = rest.find(':');
        const std::string_view part = rest.substr(0, colon);
        int value = 0;
        const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
        if (part.empty() || ec != std::errc() || end != part.data() + part.size()) {
            error = fmt::format("expected A:B or A:B:STEP (whole numbers), got '{}'", text);
            return std::nullopt;
        }
        parts.push_back(value);
        if (colon == std::string_view::npos) break;
        rest.remove_prefix(colon + 1);
    }
    if (parts.size() < 2 || parts.size() > 3) {
        error = fmt::format("expected A:B or A:B:STEP, got '{}'", text);
        return std::nullopt;
    }
    FrameRange range{parts[0], parts[1], parts.size() == 3 ? parts[2] : 1};
    if (range.first < 0 || range.first > range.last || range.last >= count) {
        error = fmt::format("'{}' is not within the animation's frames, 0:{} (A <= B)", text,
                            count - 1);
        return std::nullopt;
    }
    if (range.step < 1) {
        error = fmt::format("the step must be at least 1, got {}", range.step);
        return std::nullopt;
    }
    return range;
}

bool isFramePattern(const std::string& path) { return path.find('#') != std::string::npos; }

std::string framePatternError(const std::string& path) {
    const std::string name = std::filesystem::path(path).filename().string();
    if (name.find('#') == std::string::npos)
        return fmt::format("'{}': the frame number's '#' must be in the file's name", path);
    const std::size_t first = name.find('#');
    const std::size_t end = name.find_first_not_of('#', first);
    if (end != std::string::npos && name.find('#', end) != std::string::npos)
        return fmt::format("'{}': one run of '#' for the frame number, e.g. f-####.png", path);
    if (path.find('#') < path.size() - name.size())
        return fmt::format("'{}': the frame number's '#' must be in the file's name", path);
    return "";
}

std::string framePath(const std::string& pattern, int frame) {
    const std::size_t first = pattern.rfind('#');
    std::size_t start = first;
    while (start > 0 && pattern[start - 1] == '#') --start;
    const std::size_t width = first - start + 1;
    return pattern.substr(0, start) + fmt::format("{:0{}d}", frame, width) +
           pattern.substr(first + 1);
}

}  // namespace illum::app
