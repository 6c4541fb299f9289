// SPDX-License-Identifier: Apache-2.0
#include "illum/math/isa.h"

#include <cstdlib>
#include <string>

#include "illum/util/error.h"

namespace illum {

bool isaSupported(Isa isa) {
    // libgcc's CPU model checks the OS's register state (XGETBV) too, as Embree does.
    switch (isa) {
        case Isa::sse:
            return true;
        case Isa::avx2:
            return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
        case Isa::avx512:
            return isaSupported(Isa::avx2) && __builtin_cpu_supports("avx512f") &&
                   __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw") &&
                   __builtin_cpu_supports("avx512vl");
    }
    return false;
}

Isa widestIsa() {
    static const Isa widest = isaSupported(Isa::avx512) ? Isa::avx512
                              : isaSupported(Isa::avx2) ? Isa::avx2
                                                        : Isa::sse;
    return widest;
}

Isa isaFromSetting(const char* name) {
    if (!name || std::string_view(name).empty() || std::string_view(name) == "auto")
        return widestIsa();
    const std::optional<Isa> isa = enumFromName<Isa>(name);
    if (!isa)
        throw Error("ILLUM_ISA=" + std::string(name) +
                    ": unknown instruction set (expected auto, sse, avx2 or avx512)");
    if (!isaSupported(*isa))
        throw Error("ILLUM_ISA=" + std::string(name) +
                    ": this CPU does not run it (the widest it runs is " +
                    std::string(nameOf(widestIsa())) + ")");
    return *isa;
}

Isa activeIsa() { return isaFromSetting(std::getenv("ILLUM_ISA")); }

}  // namespace illum
