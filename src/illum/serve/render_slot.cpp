// SPDX-License-Identifier: Apache-2.0
#include "illum/serve/render_slot.h"

#include <fmt/format.h>

#include "illum/serve/api_request.h"

namespace illum::serve {

bool RenderSlot::take(const std::atomic<bool>& cancel) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (waiting_ >= maxWaiting_) refuse(503, "busy: too many renders waiting");
    ++waiting_;
    free_.wait(lock, [&] { return !taken_ || cancel.load(); });
    --waiting_;
    if (cancel.load()) return false;
    taken_ = true;
    return true;
}

void RenderSlot::give() {
    if (scratch_.pixels.size() > 3 * kKeptPixels) scratch_ = Image();
    const std::lock_guard<std::mutex> lock(mutex_);
    taken_ = false;
    free_.notify_all();
}

void RenderSlot::wake() {
    const std::lock_guard<std::mutex> lock(mutex_);
    free_.notify_all();
}

std::shared_ptr<std::atomic<bool>> RenderChannels::admit(const std::string& channel,
                                                         std::uint64_t seq) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!channels_.count(channel) && channels_.size() >= static_cast<std::size_t>(maxChannels_))
        refuse(400, fmt::format("at most {} channels", maxChannels_), "channel");
    Channel& c = channels_[channel];
    // Requests can arrive out of order (each on its own connection): one older than the
    // newest seen is dropped, and never cancels a newer one.
    if (seq != 0 && seq <= c.latest) return nullptr;
    auto cancel = std::make_shared<std::atomic<bool>>(false);
    if (c.cancel) c.cancel->store(true);
    c.cancel = cancel;
    c.latest = seq != 0 ? seq : c.latest + 1;
    return cancel;
}

}  // namespace illum::serve
