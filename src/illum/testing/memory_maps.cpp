// SPDX-License-Identifier: Apache-2.0
#include "illum/testing/memory_maps.h"

#include <cstdint>
#include <fstream>
#include <sstream>

namespace illum::testing {

std::string vmFlagsAt(const void* p) {
    const auto at = reinterpret_cast<std::uintptr_t>(p);
    std::ifstream smaps("/proc/self/smaps");
    std::string line;
    bool inside = false;
    while (std::getline(smaps, line)) {
        std::uintptr_t from = 0, to = 0;
        char dash = 0;
        std::istringstream head(line);
        if (head >> std::hex >> from >> dash >> to && dash == '-') {  // a mapping's first line
            inside = from <= at && at < to;
        } else if (inside && line.rfind("VmFlags:", 0) == 0) {
            return line;
        }
    }
    return "";
}

bool advisedHugeAt(const void* p) { return (vmFlagsAt(p) + " ").find(" hg ") != std::string::npos; }

}  // namespace illum::testing
