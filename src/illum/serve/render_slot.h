// SPDX-License-Identifier: Apache-2.0
#pragma once

// The viewer renders one request at a time (a render uses every core): the slot the renders
// wait for, and the channels on which a newer request cancels an older one. Internal to serve.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "illum/image/image.h"

namespace illum::serve {

/// The renderer, for one render at a time, and the renders queued behind it.
class RenderSlot {
  public:
    explicit RenderSlot(int maxWaiting) : maxWaiting_(maxWaiting) {}

    /// Waits for the slot and takes it; false (the slot not taken) where `cancel` is set
    /// meanwhile. Failure (503) where maxWaiting renders wait already.
    bool take(const std::atomic<bool>& cancel);
    /// Gives the slot back and wakes the renders waiting for it.
    void give();
    /// Wakes the renders waiting, so that one cancelled leaves.
    void wake();
    /// The image the render holding the slot renders into, kept for the next one up to
    /// kKeptPixels: frame after frame of one size, no fresh pages to fault in and clear.
    Image& image() { return scratch_; }

  private:
    static constexpr std::size_t kKeptPixels = std::size_t{1920} * 1080;

    int maxWaiting_;
    std::mutex mutex_;
    std::condition_variable free_;
    bool taken_ = false;
    int waiting_ = 0;
    Image scratch_;
};

/// The renders' channels: on each, the newest request (by `seq`, else by arrival) cancels the
/// older ones, and one older than the newest seen is dropped.
class RenderChannels {
  public:
    explicit RenderChannels(int maxChannels) : maxChannels_(maxChannels) {}

    /// The cancel flag of a render of request `seq` (0: none) on `channel` (not empty),
    /// cancelling the channel's render before it; null where a newer request came first.
    /// Failure (400) for a channel beyond maxChannels.
    std::shared_ptr<std::atomic<bool>> admit(const std::string& channel, std::uint64_t seq);

  private:
    struct Channel {
        std::uint64_t latest = 0;  ///< the newest request's seq
        std::shared_ptr<std::atomic<bool>> cancel;
    };
    int maxChannels_;
    std::mutex mutex_;
    std::map<std::string, Channel> channels_;
};

}  // namespace illum::serve
