// SPDX-License-Identifier: Apache-2.0
#pragma once

// Reading the .pfm files illum writes (tests, tools, comparisons of renders).

#include <string>

#include "illum/image/image.h"

namespace illum {

/// Reads a little-endian colour .pfm as written by writeImage; throws Error naming the file.
Image readPfm(const std::string& path);

}  // namespace illum
