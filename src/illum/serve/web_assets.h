// SPDX-License-Identifier: Apache-2.0
#pragma once

// The viewer's page (web/), built into the binary by cmake/embed_web.cmake.

#include <cstddef>
#include <string_view>

namespace illum::web {

struct Asset {
    const char* name;  ///< "index.html", "app.js", …
    const char* type;  ///< its Content-Type
    const unsigned char* data;
    std::size_t size;
};

/// The asset called `name`, or null.
const Asset* find(std::string_view name);

}  // namespace illum::web
