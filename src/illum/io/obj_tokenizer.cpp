// SPDX-License-Identifier: Apache-2.0
#include "illum/io/obj_tokenizer.h"

#include <algorithm>

namespace illum::obj {

namespace {

int columnOf(const char* begin, const char* at) {
    const char* lineStart = at;
    while (lineStart > begin && lineStart[-1] != '\n') --lineStart;
    return 1 + static_cast<int>(at - lineStart);
}

}  // namespace

const char* cornerAt(const char* faceLine, const char* end, std::size_t corner) {
    const char* p = faceLine;
    skipSpaces(p, end);
    word(p, end);  // "f"
    for (std::size_t i = 0;; ++i) {
        skipSpaces(p, end);
        if (i == corner || atLineEnd(p, end)) return p;
        word(p, end);
    }
}

Positions::Positions(std::string name, const std::vector<Piece>& pieces)
    : name_(std::move(name)), firstLine_(pieces.size() + 1, 1) {
    begins_.reserve(pieces.size());
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        begins_.push_back(pieces[i].begin);
        firstLine_[i + 1] = firstLine_[i] + pieces[i].lines;
    }
}

SourceLocation Positions::at(const char* p, bool column) const {
    // The piece holding p: the last whose begin is at or before it.
    const auto it = std::upper_bound(begins_.begin(), begins_.end(), p);
    if (it == begins_.begin()) return {name_, 0, 0};
    const auto i = static_cast<std::size_t>(it - begins_.begin()) - 1;
    const char* begin = begins_[i];
    const auto line = firstLine_[i] + static_cast<std::size_t>(std::count(begin, p, '\n'));
    return {name_, static_cast<int>(line), column ? columnOf(begin, p) : 0};
}

}  // namespace illum::obj
