// SPDX-License-Identifier: Apache-2.0
#include "illum/io/load_limits.h"

#include <fmt/format.h>

namespace illum {

namespace {

const LoadLimits kNoLimits{};
thread_local const LoadLimits* currentLimits = nullptr;

}  // namespace

LoadInterrupted::LoadInterrupted(const std::string& file)
    : Error(SourceLocation{file, 0, 0}, "reading stopped (interrupted)") {}

ScopedLoadLimits::ScopedLoadLimits(LoadLimits limits)
    : limits_(std::move(limits)), outer_(currentLimits) {
    currentLimits = &limits_;
}

ScopedLoadLimits::~ScopedLoadLimits() { currentLimits = outer_; }

const LoadLimits& loadLimits() { return currentLimits ? *currentLimits : kNoLimits; }

void checkCancelled(const LoadLimits& limits, const std::string& file) {
    if (limits.cancel && limits.cancel->load(std::memory_order_relaxed))
        throw LoadInterrupted(file);
}

void checkLoadMemory(const LoadLimits& limits, const std::string& file, std::uint64_t fileBytes,
                     std::uint64_t estimatedBytes) {
    if (limits.maxBytes == 0 || estimatedBytes <= limits.maxBytes) return;
    constexpr double kMiB = 1024.0 * 1024.0;
    throw Error(SourceLocation{file, 0, 0},
                fmt::format("the file is {:.1f} MiB; reading it needs about {:.1f} MiB, more "
                            "than the {:.1f} MiB {}",
                            static_cast<double>(fileBytes) / kMiB,
                            static_cast<double>(estimatedBytes) / kMiB,
                            static_cast<double>(limits.maxBytes) / kMiB,
                            limits.maxBytesSource.empty() ? "allowed" : limits.maxBytesSource));
}

}  // namespace illum
