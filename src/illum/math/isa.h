// SPDX-License-Identifier: Apache-2.0
#pragma once

// The instruction sets the renderer's float lanes are compiled for, and the one a render uses:
// the widest this CPU runs, as Embree picks its own, or the one the environment variable
// ILLUM_ISA names (sse, avx2, avx512; "auto" or unset: the widest), for tests and benchmarks.
// The release build stays portable (no -march): the wider lanes live in files of their own,
// compiled with -mavx2 -mfma or -mavx512f …, and are only called where the CPU has them.

#include <array>
#include <string_view>

#include "illum/util/enum_names.h"

namespace illum {

enum class Isa {
    sse,     ///< 4 float lanes (SSE2, the x86-64 baseline)
    avx2,    ///< 8 lanes (AVX2 and FMA)
    avx512,  ///< 16 lanes (AVX-512 F, DQ, BW, VL: Skylake-X and later)
};

template <>
struct EnumNames<Isa> {
    static constexpr std::array<EnumName<Isa>, 3> kTable = {
        {{Isa::sse, "sse"}, {Isa::avx2, "avx2"}, {Isa::avx512, "avx512"}}};
};

/// The float lanes of `isa`: 4, 8 or 16.
constexpr int laneCount(Isa isa) { return isa == Isa::avx512 ? 16 : isa == Isa::avx2 ? 8 : 4; }

/// Whether this CPU (and the operating system, which must save the wide registers) runs `isa`.
bool isaSupported(Isa isa);

/// The widest instruction set this CPU runs.
Isa widestIsa();

/// The instruction set to render with: ILLUM_ISA's where set, else widestIsa(). Throws Error
/// for a name it does not know and for an instruction set this CPU lacks.
Isa activeIsa();

/// activeIsa() for a value `name` of ILLUM_ISA (nullptr: unset).
Isa isaFromSetting(const char* name);

}  // namespace illum
