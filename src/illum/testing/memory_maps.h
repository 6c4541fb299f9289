// SPDX-License-Identifier: Apache-2.0
#pragma once

// Test helper: what the kernel says of the mapping that holds an address (Linux's
// /proc/self/smaps), for the tests of memory asked for as huge pages.

#include <string>

namespace illum::testing {

/// The "VmFlags:" line of the mapping of /proc/self/smaps that holds `p`; "" if none does
/// (or elsewhere than Linux).
std::string vmFlagsAt(const void* p);

/// Whether that mapping is advised for huge pages (its VmFlags hold "hg").
bool advisedHugeAt(const void* p);

}  // namespace illum::testing
