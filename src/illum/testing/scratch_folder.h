// SPDX-License-Identifier: Apache-2.0
#pragma once

// A fresh folder for one test (under gtest's temporary folder), removed with its contents
// when the guard goes.

#include <stdlib.h>  // mkdtemp

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

namespace illum::testing {

class ScratchFolder {
  public:
    /// `prefix`: the start of the folder's name.
    explicit ScratchFolder(const std::string& prefix = "illum-") {
        std::string name = ::testing::TempDir() + prefix + "XXXXXX";
        if (!::mkdtemp(name.data())) throw std::runtime_error("mkdtemp failed");
        path_ = name;
    }
    ~ScratchFolder() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;

    /// The path of `name` in the folder.
    std::string file(const std::string& name) const { return (path_ / name).string(); }
    const std::filesystem::path& path() const { return path_; }
    /// The names in the folder, hidden ones (temporary files) included.
    std::vector<std::string> names() const {
        std::vector<std::string> result;
        for (const auto& entry : std::filesystem::directory_iterator(path_))
            result.push_back(entry.path().filename().string());
        return result;
    }

  private:
    std::filesystem::path path_;
};

}  // namespace illum::testing
