// SPDX-License-Identifier: Apache-2.0
#include "illum/io/load_limits.h"

#include <filesystem>
#include <system_error>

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

FileAccess FileAccess::underAndOpenedBy(const std::string& folder,
                                        const std::function<void()>& load) {
    FileAccess access;
    if (!folder.empty()) {
        std::error_code ec;
        access.root =
            std::filesystem::weakly_canonical(std::filesystem::absolute(folder), ec).string();
        while (access.root.size() > 1 && access.root.back() == '/') access.root.pop_back();
    }
    FileAccess recorder;
    recorder.record = &access.allowed;
    LoadLimits limits = loadLimits();
    limits.files = &recorder;
    const ScopedLoadLimits scope(limits);
    load();
    return access;
}

void checkFileAccess(const LoadLimits& limits, const std::string& file) {
    if (!limits.files) return;
    const FileAccess& access = *limits.files;
    std::error_code ec;
    // Symbolic links resolved: a link under the folder to a file outside it is outside.
    const std::string canonical =
        std::filesystem::weakly_canonical(std::filesystem::absolute(file, ec), ec).string();
    if (access.record) {
        access.record->insert(canonical);
        return;
    }
    if (access.allowed.count(canonical) > 0) return;
    if (!access.root.empty() &&
        canonical.compare(0, access.root.size() + 1, access.root + "/") == 0)
        return;
    throw Error(
        SourceLocation{file, 0, 0},
        access.root.empty()
            ? std::string("the viewer opens no file but those of the scene it serves")
            : fmt::format("the viewer opens only files under the scene's folder, {}", access.root));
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
