// SPDX-License-Identifier: Apache-2.0
#include "illum/scene/embree_device.h"

#include <string>

#include <fmt/format.h>

#include "illum/scene/scene_data.h"
#include "illum/util/error.h"
#include "illum/util/huge_pages.h"

namespace illum::detail {

Geometry::~Geometry() {
    if (scene) rtcReleaseScene(scene);
    if (frameChild) rtcReleaseScene(frameChild);
    if (device) rtcReleaseDevice(device);  // the parts retain it for themselves
}

GeometryPart::~GeometryPart() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
}

namespace {

thread_local std::string embreeMessage;

void errorCallback(void* /*user*/, RTCError /*code*/, const char* message) {
    embreeMessage = message ? message : "unknown error";
}

bool addBytes(void* user, ssize_t bytes, bool /*post*/) {
    static_cast<std::atomic<std::int64_t>*>(user)->fetch_add(bytes, std::memory_order_relaxed);
    return true;
}

}  // namespace

RTCDevice newDevice() {
    // Huge pages for Embree's BVH and vertex copies where the system grants them: fewer page
    // faults and TLB misses in a fresh process (measured in bench/). Not in a process that
    // stopped asking for them, where fresh ones cost more than they save (util/huge_pages.h).
    RTCDevice device = rtcNewDevice(askingForHugePages() ? "verbose=0,hugepages=1" : "verbose=0");
    if (!device) throw Error("cannot create the Embree device");
    rtcSetDeviceErrorFunction(device, errorCallback, nullptr);
    return device;
}

void checkEmbree(RTCDevice device, const char* what) {
    const RTCError code = rtcGetDeviceError(device);
    if (code != RTC_ERROR_NONE)
        throw Error(fmt::format("Embree failed to {}: {}", what, embreeMessage));
}

void countBytes(RTCDevice device, std::atomic<std::int64_t>& bytes) {
    rtcSetDeviceMemoryMonitorFunction(device, addBytes, &bytes);
}

}  // namespace illum::detail
