// SPDX-License-Identifier: Apache-2.0
#pragma once

// Big arrays about to be written once (a model's statements and mesh as it is read), their
// memory made ready in one request instead of a page fault a 4 KiB page: on a virtual
// machine a fault costs microseconds, more than writing the page (bench/README.md, "S2:
// reading the OBJ"). Linux only; elsewhere, and on kernels without the requests, nothing
// changes but the speed.

#include <cstddef>
#include <vector>

namespace illum {

/// Huge pages (transparent, where the system grants them on request: Linux's "madvise" mode,
/// Debian's default) over the whole 2 MiB pages inside [p, p + bytes), then every whole page
/// of it mapped writable at once.
void prepareForWriting(void* p, std::size_t bytes);

/// `out.reserve(n)`, the memory reserved prepared as prepareForWriting does. Only for exact
/// sizes: every page reserved becomes resident.
template <class T>
void reserveForWriting(std::vector<T>& out, std::size_t n) {
    out.reserve(n);
    prepareForWriting(out.data(), out.capacity() * sizeof(T));
}

}  // namespace illum
