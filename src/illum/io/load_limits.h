// SPDX-License-Identifier: Apache-2.0
#pragma once

// Limits on reading model files (OBJ, and every other format): the memory a model may take,
// estimated from its file's size before a byte is read, and a flag that stops a read part way
// (Ctrl-C). The command line sets them around its scene loading with ScopedLoadLimits; a
// library caller without them reads without limits.

#include <atomic>
#include <cstdint>
#include <string>

#include "illum/util/error.h"

namespace illum {

struct LoadLimits {
    std::uint64_t maxBytes = 0;                 ///< 0: no limit
    std::string maxBytesSource;                 ///< how the limit was set, for the message
    const std::atomic<bool>* cancel = nullptr;  ///< raised: the read throws LoadInterrupted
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

/// Throws Error at `file` when reading it, `fileBytes` long, needs more than the limit
/// (`estimatedBytes`, from the format's measured ratio of memory to file size).
void checkLoadMemory(const LoadLimits& limits, const std::string& file, std::uint64_t fileBytes,
                     std::uint64_t estimatedBytes);

}  // namespace illum
