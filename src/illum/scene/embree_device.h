// SPDX-License-Identifier: Apache-2.0
#pragma once

// Embree's device for the scene's builds: its errors as Error, and the bytes it holds.
// Internal to scene.

#include <embree3/rtcore.h>

#include <atomic>
#include <cstdint>

namespace illum::detail {

/// A new device (on huge pages where the process asks for them, util/huge_pages.h) whose
/// errors checkEmbree reports.
RTCDevice newDevice();
/// Throws Error ("Embree failed to `what`: ...") where the last call on `device` failed. Embree
/// reports errors through a C callback, which must not throw through Embree's frames: its
/// message is kept and checked after each call that can fail.
void checkEmbree(RTCDevice device, const char* what);
/// Adds what `device` allocates and frees from now on to `bytes` (Embree's memory monitor).
void countBytes(RTCDevice device, std::atomic<std::int64_t>& bytes);

}  // namespace illum::detail
