// SPDX-License-Identifier: Apache-2.0
// srgbCodes in 8 lanes at a time, compiled with -mavx2 -mfma (src/CMakeLists.txt) and called
// only where the CPU has them (math/isa.h).
#include <immintrin.h>

#include <cstddef>

#include "illum/render/srgb_codes.h"

namespace illum::detail {

void srgbCodesAvx2(const float* linear, int rows, const std::uint8_t* table, float steps,
                   std::uint8_t* out) {
    const __m256 scale = _mm256_set1_ps(steps);  // the scale and the last index
    for (std::ptrdiff_t row = 0; row < rows; ++row) {
        __m256i code[2];
        for (std::size_t half = 0; half < 2; ++half) {
            // maxps gives its second operand, 0, for NaN.
            const __m256 scaled =
                _mm256_mul_ps(_mm256_loadu_ps(linear + 16 * row + 8 * half), scale);
            const __m256i index = _mm256_cvttps_epi32(
                _mm256_min_ps(_mm256_max_ps(scaled, _mm256_setzero_ps()), scale));
            code[half] = _mm256_and_si256(
                _mm256_i32gather_epi32(reinterpret_cast<const int*>(table), index, 1),
                _mm256_set1_epi32(0xff));
        }
        // 16 words in the order lanes 0-3, 8-11, 4-7, 12-15; the qwords put back in lane
        // order, then bytes.
        const __m256i words = _mm256_permute4x64_epi64(_mm256_packus_epi32(code[0], code[1]),
                                                       _MM_SHUFFLE(3, 1, 2, 0));
        _mm_storeu_si128(
            reinterpret_cast<__m128i*>(out + 16 * row),
            _mm_packus_epi16(_mm256_castsi256_si128(words), _mm256_extracti128_si256(words, 1)));
    }
}

}  // namespace illum::detail
