// SPDX-License-Identifier: Apache-2.0
// The checks of a PLY or OFF header before assimp reads the file (assimp_parts.h,
// checkDeclaredCounts).

#include <algorithm>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "illum/io/assimp_parts.h"

namespace illum::assimp_io {

void checkDeclaredCounts(std::string_view head, std::uint64_t size, const std::string& ext,
                         const std::string& name) {
    std::uint64_t declared = 0;  // elements (PLY), vertices + faces (OFF)
    std::uint64_t largest = 0;
    constexpr std::uint64_t kMaxCount = std::numeric_limits<std::uint64_t>::max();
    const auto add = [](std::uint64_t a, std::uint64_t b) {
        return b > kMaxCount - a ? kMaxCount : a + b;
    };
    // Binary PLY: each element's properties' smallest size (a list: its count's), so that
    // the bytes needed are Σ count × size; ASCII and OFF: a byte an element.
    bool binary = false;
    std::vector<std::pair<std::uint64_t, std::uint64_t>> elements;  // (count, bytes each)
    const auto sizeOf = [](const std::string& type) -> std::uint64_t {
        if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
        if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
        if (type == "double" || type == "float64") return 8;
        return 4;  // int, uint, float and their sized names
    };
    int declaredLine = 0;
    std::uint64_t headerEnd = 0;  // the offset after the header's last line
    bool sawOff = false;
    std::vector<std::uint64_t> offCounts;
    std::size_t at = 0;
    for (int line = 1; at < head.size() && headerEnd == 0; ++line) {
        const std::size_t end = std::min(head.find('\n', at), head.size());
        std::istringstream words{std::string(head.substr(at, end - at))};
        at = end + 1;
        std::string first;
        if (!(words >> first) || first[0] == '#') continue;
        if (ext == "ply") {
            std::string kind;
            std::uint64_t count = 0;
            if (first == "end_header") headerEnd = std::min(at, head.size());
            if (first == "format" && words >> kind) binary = kind.rfind("binary", 0) == 0;
            if (first == "property" && !elements.empty() && words >> kind) {
                std::string countType;
                elements.back().second +=
                    sizeOf(kind == "list" && words >> countType ? countType : kind);
            }
            if (first == "element" && words >> kind >> count) {
                elements.emplace_back(count, 0);
                declared = add(declared, count);
                if (count >= largest) {  // the error names the largest count's line
                    largest = count;
                    declaredLine = line;
                }
            }
            continue;
        }
        // OFF: "[ST][C][N][4][n]OFF", then "vertices faces edges" on that line or the next
        // ones (assimp reads them across line ends too).
        if (!sawOff) {
            if (first.find("OFF") == std::string::npos) return;  // assimp will say
            sawOff = true;
            if (!(words >> first)) continue;
        }
        do {
            std::istringstream number(first);
            std::uint64_t n = 0;
            if (!(number >> n)) return;
            offCounts.push_back(n);
            if (offCounts.size() == 1) declaredLine = line;
        } while (offCounts.size() < 2 && words >> first);
        if (offCounts.size() == 2) {
            declared = add(offCounts[0], offCounts[1]);
            headerEnd = std::min(at, head.size());
        }
    }
    // assimp 5.2's PLY reader runs past the end of a header without end_header (a crash
    // fuzz_model found: fuzz/README.md, "Findings").
    if (ext == "ply" && headerEnd == 0)
        throw Error(SourceLocation{name, 0, 0},
                    "the PLY header has no end_header line (in its first 64 KiB)");
    if (declaredLine == 0 || headerEnd == 0 || headerEnd > size) return;
    const std::uint64_t left = size - headerEnd;
    std::uint64_t needed = declared;
    if (binary) {
        needed = 0;
        for (const auto& [count, bytes] : elements) {
            const std::uint64_t each = std::max<std::uint64_t>(bytes, 1);
            needed = add(needed, count > kMaxCount / each ? kMaxCount : count * each);
        }
    }
    if (needed > left)
        throw Error(SourceLocation{name, declaredLine, 0},
                    fmt::format("the header declares {} elements, at least {} bytes, but {} "
                                "follow it",
                                declared, needed, left));
}

}  // namespace illum::assimp_io
