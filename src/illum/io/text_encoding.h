// SPDX-License-Identifier: Apache-2.0
#pragma once

// The encodings a text model file may come in (an internal header of the io layer): UTF-8
// (or ASCII) as it is, UTF-8 after a byte-order mark, and UTF-16, little- or big-endian,
// after its byte-order mark (as Windows tools write "Unicode" text), converted to UTF-8.

#include <cstddef>
#include <string>

namespace illum {

enum class TextEncoding { utf8, utf8Bom, utf16Le, utf16Be };

/// The encoding the first bytes announce; utf8 without a mark. Throws Error naming `file` for
/// text that looks like UTF-16 without a mark (ASCII with every other byte zero over its first
/// 256 bytes), which could not be read either way.
TextEncoding detectEncoding(const char* data, std::size_t size, const std::string& file);

/// The length of the mark that starts the text: 3, 2 or 0.
std::size_t byteOrderMarkSize(TextEncoding encoding);

/// UTF-16 bytes (after the mark) as UTF-8. Throws Error at file:line:col for an odd number
/// of bytes or a surrogate without its pair.
std::string utf16ToUtf8(const char* data, std::size_t size, bool bigEndian,
                        const std::string& file);

}  // namespace illum
