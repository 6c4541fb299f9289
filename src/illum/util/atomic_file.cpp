// SPDX-License-Identifier: Apache-2.0
#include "illum/util/atomic_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "illum/util/error.h"

namespace illum {

namespace fs = std::filesystem;

AtomicFile::AtomicFile(const std::string& path) : target_(path) {
    const fs::path p(path);
    temp_ =
        (p.parent_path() / fmt::format(".{}.tmp-{}", p.filename().string(), ::getpid())).string();
}

AtomicFile::~AtomicFile() {
    if (!committed_) {
        std::error_code ignored;
        fs::remove(temp_, ignored);
    }
}

void AtomicFile::commit() {
    std::error_code ec;
    fs::rename(temp_, target_, ec);
    if (ec) throw Error(SourceLocation{target_, 0, 0}, "cannot write: " + ec.message());
    committed_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& data) {
    AtomicFile file(path);
    {
        std::ofstream out(file.temp(), std::ios::binary);
        out << data;
        if (!out.flush()) throw Error(SourceLocation{path, 0, 0}, "cannot write");
    }
    file.commit();
}

}  // namespace illum
