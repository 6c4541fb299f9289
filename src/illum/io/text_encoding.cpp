// SPDX-License-Identifier: Apache-2.0
#include "illum/io/text_encoding.h"

#include <algorithm>
#include <cstdint>

#include "illum/util/error.h"

namespace illum {

namespace {

// ASCII text as UTF-16 without a mark: every other byte zero and the others printable or
// spacing, over the first 256 bytes (binary garbage has zeros too, not in this pattern).
bool looksLikeUtf16(const unsigned char* b, std::size_t size) {
    const std::size_t n = std::min<std::size_t>(size, 256) & ~std::size_t{1};
    if (n < 4) return false;
    const auto text = [](unsigned char c) {
        return c == '\t' || c == '\n' || c == '\r' || (c >= 0x20 && c < 0x7F);
    };
    for (const std::size_t zero : {std::size_t{1}, std::size_t{0}}) {
        bool all = true;
        for (std::size_t i = 0; i < n && all; i += 2)
            all = b[i + zero] == 0 && text(b[i + 1 - zero]);
        if (all) return true;
    }
    return false;
}

}  // namespace

TextEncoding detectEncoding(const char* data, std::size_t size, const std::string& file) {
    const auto* b = reinterpret_cast<const unsigned char*>(data);
    if (size >= 3 && b[0] == 0xEF && b[1] == 0xBB && b[2] == 0xBF) return TextEncoding::utf8Bom;
    if (size >= 2 && b[0] == 0xFF && b[1] == 0xFE) return TextEncoding::utf16Le;
    if (size >= 2 && b[0] == 0xFE && b[1] == 0xFF) return TextEncoding::utf16Be;
    if (looksLikeUtf16(b, size))
        throw Error(SourceLocation{file, 1, 1},
                    "the text looks like UTF-16 without a byte-order mark; save it as UTF-8, or "
                    "as UTF-16 with its mark");
    return TextEncoding::utf8;
}

std::size_t byteOrderMarkSize(TextEncoding encoding) {
    switch (encoding) {
        case TextEncoding::utf8Bom:
            return 3;
        case TextEncoding::utf16Le:
        case TextEncoding::utf16Be:
            return 2;
        case TextEncoding::utf8:
            break;
    }
    return 0;
}

std::string utf16ToUtf8(const char* data, std::size_t size, bool bigEndian,
                        const std::string& file) {
    const auto* b = reinterpret_cast<const unsigned char*>(data);
    std::string out;
    out.reserve(size / 2 + size / 16);
    int line = 1, column = 1;
    const auto unit = [&](std::size_t i) -> std::uint32_t {
        return bigEndian ? (std::uint32_t{b[i]} << 8U) | b[i + 1]
                         : (std::uint32_t{b[i + 1]} << 8U) | b[i];
    };
    const auto fail = [&](const char* what) {
        throw Error(SourceLocation{file, line, column}, what);
    };
    std::size_t i = 0;
    for (; i + 1 < size; i += 2) {
        std::uint32_t c = unit(i);
        if (c >= 0xD800 && c <= 0xDBFF) {
            if (i + 3 >= size) fail("invalid UTF-16: a high surrogate at the end of the text");
            const std::uint32_t low = unit(i + 2);
            if (low < 0xDC00 || low > 0xDFFF)
                fail("invalid UTF-16: a high surrogate without its pair");
            c = 0x10000 + ((c - 0xD800) << 10U) + (low - 0xDC00);
            i += 2;
        } else if (c >= 0xDC00 && c <= 0xDFFF) {
            fail("invalid UTF-16: a low surrogate without its pair");
        }
        if (c < 0x80) {
            out.push_back(static_cast<char>(c));
        } else if (c < 0x800) {
            out.push_back(static_cast<char>(0xC0 | (c >> 6U)));
            out.push_back(static_cast<char>(0x80 | (c & 0x3FU)));
        } else if (c < 0x10000) {
            out.push_back(static_cast<char>(0xE0 | (c >> 12U)));
            out.push_back(static_cast<char>(0x80 | ((c >> 6U) & 0x3FU)));
            out.push_back(static_cast<char>(0x80 | (c & 0x3FU)));
        } else {
            out.push_back(static_cast<char>(0xF0 | (c >> 18U)));
            out.push_back(static_cast<char>(0x80 | ((c >> 12U) & 0x3FU)));
            out.push_back(static_cast<char>(0x80 | ((c >> 6U) & 0x3FU)));
            out.push_back(static_cast<char>(0x80 | (c & 0x3FU)));
        }
        if (c == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    if (i < size) fail("invalid UTF-16: an odd number of bytes");
    return out;
}

}  // namespace illum
