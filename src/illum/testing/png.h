// SPDX-License-Identifier: Apache-2.0
#pragma once

// Test helper: PNG files as 8-bit RGB (libspng), for golden images and CLI outputs.

#include <cstdint>
#include <string>
#include <vector>

namespace illum::testing {

struct Rgb8Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;
};

/// Decodes `path` to 8-bit RGB; throws std::runtime_error.
Rgb8Image readPng(const std::string& path);

/// Writes 8-bit RGB to `path` (for actual/diff images of failed comparisons).
void writePng(const Rgb8Image& image, const std::string& path);

}  // namespace illum::testing
