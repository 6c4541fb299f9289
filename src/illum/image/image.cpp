// SPDX-License-Identifier: Apache-2.0
#include "illum/image/image.h"

#include <new>

#include "illum/util/huge_pages.h"

namespace illum {

void* allocateImageMemory(std::size_t bytes) {
    constexpr std::size_t kHugePage = kHugePageBytes;
    if (bytes < 2 * kHugePage) {
        void* p = std::malloc(bytes == 0 ? 1 : bytes);
        if (!p) throw std::bad_alloc();
        return p;
    }
    const std::size_t rounded = wholeHugePages(bytes);
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (!p) throw std::bad_alloc();
    adviseHugePages(p, rounded);
    return p;
}

}  // namespace illum
