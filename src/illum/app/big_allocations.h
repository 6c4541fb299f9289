// SPDX-License-Identifier: Apache-2.0
#pragma once

// The programs' allocation functions for big blocks (big_allocations.cpp says why): built on
// Linux with glibc, not under a sanitizer.

#include <cstddef>

#include "illum/util/sanitizers.h"

#if defined(__linux__) && defined(__GLIBC__) && !defined(ILLUM_UNDER_SANITIZER)
#define ILLUM_BIG_ALLOCATIONS 1
#else
#define ILLUM_BIG_ALLOCATIONS 0
#endif

namespace illum::app {

/// From this size on, `operator new` and `posix_memalign` give 2 MiB-aligned memory asked for
/// as huge pages.
constexpr std::size_t kBigAllocation = std::size_t{4} << 20;

}  // namespace illum::app
