// SPDX-License-Identifier: Apache-2.0
#pragma once

// What was loaded from a file, shared while anyone holds it (an internal header of the io
// layer): the OBJ models (loadObjCached) and the textures (loadTexture). An entry is keyed by
// the file's canonical path, size and modification time, so a changed file is read again.

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <system_error>

#include <fmt/format.h>

namespace illum {

/// A key that changes when the file does.
inline std::string fileCacheKey(const std::string& path) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    const auto time = std::filesystem::last_write_time(path, ec).time_since_epoch().count();
    return fmt::format("{}|{}|{}", std::filesystem::weakly_canonical(path, ec).string(), size,
                       time);
}

/// The T loaded from `path`: the one still held by someone, else `load()`'s (a
/// std::shared_ptr<const T>), remembered weakly. Thread-safe; two threads may both load.
template <typename T, typename Load>
std::shared_ptr<const T> cachedLoad(const std::string& path, Load&& load) {
    static std::mutex mutex;
    static std::map<std::string, std::weak_ptr<const T>> cache;
    const std::string key = fileCacheKey(path);
    {
        const std::lock_guard lock(mutex);
        if (auto hit = cache[key].lock()) return hit;
    }
    std::shared_ptr<const T> loaded = load();
    const std::lock_guard lock(mutex);
    cache[key] = loaded;
    return loaded;
}

}  // namespace illum
