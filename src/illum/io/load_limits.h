// SPDX-License-Identifier: Apache-2.0
#pragma once

// Limits on reading model files (OBJ, and every other format): the memory a model may take,
// estimated from its file's size before a byte is read, and a flag that stops a read part way
// (Ctrl-C). The command line sets them around its scene loading with ScopedLoadLimits; a
// library caller without them reads without limits.

#include <atomic>
#include <cstdint>
#include <functional>
#include <set>
#include <string>

#include "illum/util/error.h"

namespace illum {

/// The files a load may open (illum serve: the page's overrides may name only files under the
/// scene's folder, docs/serve.md). Paths are compared canonical, symbolic links resolved.
struct FileAccess {
    std::string root;               ///< a canonical folder whose files may be opened; "": none
    std::set<std::string> allowed;  ///< canonical files that may be opened besides
    /// When set, nothing is refused and every file opened is added to it (the scene's own
    /// files, recorded to become `allowed`).
    std::set<std::string>* record = nullptr;

    /// The files under `folder` (canonical; "": none), and those `load()` opens on this
    /// thread (a scene's own files, which may lie elsewhere).
    static FileAccess underAndOpenedBy(const std::string& folder,
                                       const std::function<void()>& load);
};

struct LoadLimits {
    std::uint64_t maxBytes = 0;                 ///< 0: no limit
    std::string maxBytesSource;                 ///< how the limit was set, for the message
    const std::atomic<bool>* cancel = nullptr;  ///< raised: the read throws LoadInterrupted
    const FileAccess* files = nullptr;          ///< the files that may be opened; null: any
};

/// A read stopped because the limits' cancel flag was raised.
class LoadInterrupted : public Error {
  public:
    explicit LoadInterrupted(const std::string& file);
};

/// The limits of reads on this thread while the object lives (they nest).
class ScopedLoadLimits {
  public:
    explicit ScopedLoadLimits(LoadLimits limits);
    ~ScopedLoadLimits();
    ScopedLoadLimits(const ScopedLoadLimits&) = delete;
    ScopedLoadLimits& operator=(const ScopedLoadLimits&) = delete;

  private:
    LoadLimits limits_;
    const LoadLimits* outer_;
};

/// This thread's limits (none when no ScopedLoadLimits lives).
const LoadLimits& loadLimits();

/// Throws LoadInterrupted naming `file` when `limits`' cancel flag is raised.
void checkCancelled(const LoadLimits& limits, const std::string& file);

/// Throws Error at `file` when `limits` do not let it be opened (FileAccess), before a model,
/// a texture or an MTL library is opened or taken from the cache.
void checkFileAccess(const LoadLimits& limits, const std::string& file);

/// Throws Error at `file` when reading it, `fileBytes` long, needs more than the limit
/// (`estimatedBytes`, from the format's measured ratio of memory to file size).
void checkLoadMemory(const LoadLimits& limits, const std::string& file, std::uint64_t fileBytes,
                     std::uint64_t estimatedBytes);

}  // namespace illum
