// SPDX-License-Identifier: Apache-2.0
#pragma once

// Files as text, and the paths written inside them: one reader and one resolver for every
// loader (scenes, probes, OBJ, MTL, textures).

#include <string>
#include <string_view>

namespace illum {

/// The whole file at `path`, bytes as they are; throws Error("path: cannot open <what>").
std::string readFileText(const std::string& path, std::string_view what = "the file");

/// `path` as written in a file in `folder`: backslashes (paths written on Windows) become
/// slashes; an absolute path stays as it is, a relative one is taken from `folder` (nothing
/// when `folder` is empty) and normalised lexically ("a/./b/../c" → "a/c").
std::string resolveFilePath(const std::string& folder, const std::string& path);

}  // namespace illum
