// SPDX-License-Identifier: Apache-2.0
#include "illum/util/file_text.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "illum/util/error.h"

namespace illum {

std::string readFileText(const std::string& path, std::string_view what) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(SourceLocation{path, 0, 0}, "cannot open " + std::string(what));
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string resolveFilePath(const std::string& folder, const std::string& path) {
    std::string r = path;
    std::replace(r.begin(), r.end(), '\\', '/');
    const std::filesystem::path p(r);
    if (p.is_absolute() || folder.empty()) return p.string();
    return (std::filesystem::path(folder) / p).lexically_normal().string();
}

}  // namespace illum
