// SPDX-License-Identifier: Apache-2.0
#pragma once

// The OBJ reader's tokenizer (an internal header of the io layer): a cursor `p` moving over
// the text up to `end`, whole keywords, numbers, and positions in the file from pointers into
// it. The cursor functions are inline: the statement loop calls them for every character of
// a file that may hold millions of lines.

#include <bit>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <fast_float/fast_float.h>

#include "illum/util/error.h"

namespace illum::obj {

/// A malformed statement: where in the text, and what is wrong.
struct ParseError {
    const char* at = nullptr;
    std::string message;
};

/// Records `message` at `at` unless an earlier error is recorded; false, for `return fail(...)`.
inline bool fail(std::optional<ParseError>& error, const char* at, std::string message) {
    if (!error) error = ParseError{at, std::move(message)};
    return false;
}

inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

inline void skipSpaces(const char*& p, const char* end) {
    while (p < end && isSpace(*p)) ++p;
}

/// The end of the line's statement: the text's end, a newline or a comment.
inline bool atLineEnd(const char* p, const char* end) {
    return p >= end || *p == '\n' || *p == '#';
}

/// The end of a token: the statement's end or a space.
inline bool atTokenEnd(const char* p, const char* end) { return atLineEnd(p, end) || isSpace(*p); }

/// The whole word at `p` (up to a space or the line's end), so that keywords match whole:
/// "vt" is never taken for "v".
inline std::string_view word(const char*& p, const char* end) {
    const char* start = p;
    while (p < end && !isSpace(*p) && *p != '\n') ++p;
    return {start, static_cast<std::size_t>(p - start)};
}

/// The rest of the line, trimmed (names of materials and libraries may contain spaces).
inline std::string restOfLine(const char*& p, const char* end) {
    skipSpaces(p, end);
    const char* start = p;
    while (p < end && *p != '\n') ++p;
    const char* last = p;
    while (last > start && isSpace(last[-1])) --last;
    return {start, static_cast<std::size_t>(last - start)};
}

/// A finite number after optional spaces, ending where a token ends.
inline bool readFloat(const char*& p, const char* end, float& out,
                      std::optional<ParseError>& error) {
    skipSpaces(p, end);
    const char* start = p;
    if (p < end && *p == '+') ++p;  // from_chars takes no '+'
    const auto [next, ec] = fast_float::from_chars(p, end, out);
    if (ec != std::errc() || !atTokenEnd(next, end)) return fail(error, start, "expected a number");
    if (!std::isfinite(out)) return fail(error, start, "the number must be finite");
    p = next;
    return true;
}

/// `count` numbers appended to `out`, then up to `optional` more read and dropped (vt's w,
/// v's colour), then the line's end.
template <class Floats>
bool readFloats(const char*& p, const char* end, int count, int optional, Floats& out,
                std::optional<ParseError>& error) {
    for (int i = 0; i < count; ++i) {
        float f = 0.0f;
        if (!readFloat(p, end, f, error)) return false;
        out.push_back(f);
    }
    for (int i = 0; i < optional; ++i) {
        skipSpaces(p, end);
        if (atLineEnd(p, end)) break;
        float f = 0.0f;
        if (!readFloat(p, end, f, error)) return false;
    }
    skipSpaces(p, end);
    if (!atLineEnd(p, end)) return fail(error, p, "unexpected text after the numbers");
    return true;
}

/// A whole number at `p` (no spaces skipped), as std::from_chars reads it (an optional '-',
/// digits); false, with `p` unmoved, when there is none. Up to 18 digits (every index that
/// fits) in a loop of its own; longer ones through from_chars, whose range error stays theirs.
inline bool readInteger(const char*& p, const char* end, std::int64_t& out) {
    const auto digit = [](char c) { return static_cast<unsigned>(c - '0') < 10u; };
    const char* q = p;
    const bool negative = q < end && *q == '-';
    if (negative) ++q;
    const char* digits = q;
    std::uint64_t value = 0;
    if (end - q >= 8) {
        // The first 8 bytes at once (little-endian: the first in the lowest byte): a byte is
        // a digit where its high nibble is 3 and stays 3 with 6 added (a carry out of a
        // byte that is not a digit only reaches the bytes after it). The leading digits'
        // values, shifted up to the top bytes, combine in three multiplications.
        static_assert(std::endian::native == std::endian::little);
        std::uint64_t chunk = 0;
        std::memcpy(&chunk, q, sizeof chunk);
        constexpr std::uint64_t kHigh = 0xF0F0F0F0F0F0F0F0u, kThrees = 0x3030303030303030u;
        const std::uint64_t other =
            ((chunk & kHigh) ^ kThrees) | (((chunk + 0x0606060606060606u) & kHigh) ^ kThrees);
        const int n = other == 0 ? 8 : std::countr_zero(other) / 8;
        if (n > 0) {
            std::uint64_t v = (chunk & 0x0F0F0F0F0F0F0F0Fu) << (8 * (8 - n));
            v = (v * 10 + (v >> 8)) & 0x00FF00FF00FF00FFu;
            v = (v * (1 + (100ull << 16)) >> 16) & 0x0000FFFF0000FFFFu;
            value = v * (1 + (10000ull << 32)) >> 32;
            q += n;
        }
    }
    while (q < end && digit(*q) && q - digits < 18)
        value = value * 10 + static_cast<unsigned>(*q++ - '0');
    if (q == digits) return false;
    if (q < end && digit(*q)) {
        const auto [next, ec] = std::from_chars(p, end, out);
        if (ec != std::errc()) return false;
        p = next;
        return true;
    }
    out = negative ? -static_cast<std::int64_t>(value) : static_cast<std::int64_t>(value);
    p = q;
    return true;
}

/// The position of corner `corner` (0-based) on the face line starting at `faceLine`, for
/// errors found after the line was read.
const char* cornerAt(const char* faceLine, const char* end, std::size_t corner);

/// Positions in the file from pointers into it, through the line counts of the pieces it
/// was read in (counting from the file's start would read all of it again).
class Positions {
  public:
    struct Piece {
        const char* begin;
        std::size_t lines;  ///< the lines the piece holds
    };
    Positions(std::string name, const std::vector<Piece>& pieces);

    /// file:line:col of `p` (`column` false: col 0); line 0 before the first piece.
    SourceLocation at(const char* p, bool column = true) const;
    /// The file's name, for diagnostics about the whole file.
    const std::string& name() const { return name_; }

  private:
    std::string name_;
    std::vector<const char*> begins_;
    std::vector<std::size_t> firstLine_;
};

}  // namespace illum::obj
