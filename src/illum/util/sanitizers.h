// SPDX-License-Identifier: Apache-2.0
#pragma once

// ILLUM_UNDER_SANITIZER: defined to 1 when this translation unit is built with AddressSanitizer,
// ThreadSanitizer or MemorySanitizer, which replace the C library's allocation functions
// (so the code that tunes or replaces them stands aside).

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define ILLUM_UNDER_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define ILLUM_UNDER_SANITIZER 1
#endif
