// SPDX-License-Identifier: Apache-2.0
// srgbCodes in 16 lanes, compiled with -mavx512f -mavx512dq -mavx512bw -mavx512vl
// (src/CMakeLists.txt) and called only where the CPU has them (math/isa.h).
#include <immintrin.h>

#include <cstddef>

#include "illum/render/srgb_codes.h"

namespace illum::detail {

void srgbCodesAvx512(const float* linear, int rows, const std::uint8_t* table, float steps,
                     std::uint8_t* out) {
    // (The masked forms, all lanes set: GCC 12's unmasked ones start from an undefined
    // register, which -Wuninitialized reports.)
    constexpr __mmask16 kAll = 0xffff;
    const __m512 scale = _mm512_set1_ps(steps);  // the scale and the last index
    for (std::ptrdiff_t row = 0; row < rows; ++row) {
        // maxps gives its second operand, 0, for NaN.
        const __m512 scaled = _mm512_mul_ps(_mm512_loadu_ps(linear + 16 * row), scale);
        const __m512i index = _mm512_maskz_cvttps_epi32(
            kAll, _mm512_maskz_min_ps(kAll, _mm512_maskz_max_ps(kAll, scaled, _mm512_setzero_ps()),
                                      scale));
        // Each lane's 4 bytes from its index; the low one is the code (vpmovdb keeps it).
        const __m512i code =
            _mm512_mask_i32gather_epi32(_mm512_setzero_si512(), kAll, index, table, 1);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 16 * row),
                         _mm512_maskz_cvtepi32_epi8(kAll, code));
    }
}

}  // namespace illum::detail
