// SPDX-License-Identifier: Apache-2.0
#include "illum/io/pfm_reader.h"

#include <fstream>

#include "illum/util/error.h"

namespace illum {

Image readPfm(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string magic;
    int width = 0, height = 0;
    double scale = 0.0;
    in >> magic >> width >> height >> scale;
    in.get();
    if (!in || magic != "PF" || width <= 0 || height <= 0 || scale >= 0.0)
        throw Error(SourceLocation{path, 0, 0}, "not a little-endian colour PFM");
    Image image(width, height);
    const std::size_t row = static_cast<std::size_t>(width) * 3 * sizeof(float);
    for (int y = height - 1; y >= 0; --y)
        in.read(reinterpret_cast<char*>(image.at(0, y)), static_cast<std::streamsize>(row));
    if (!in) throw Error(SourceLocation{path, 0, 0}, "truncated PFM");
    return image;
}

}  // namespace illum
