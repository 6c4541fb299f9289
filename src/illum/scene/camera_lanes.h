// SPDX-License-Identifier: Apache-2.0
#pragma once

// Camera::rawRaysBlockLanes, for the files built for AVX2 and AVX-512 only
// (render/rays_avx2.cpp, render/rays_avx512.cpp), whose entry points are flattened
// (render/shade_lanes.h says why). Internal to the renderer.

#include <immintrin.h>

#include <utility>

#include "illum/math/lanes.h"
#include "illum/scene/camera.h"

namespace illum {

template <typename Real>
inline void Camera::rawRaysBlockLanes(int x, int y, double ox, double oy, float originX[16],
                                      float originY[16], float originZ[16], float directionX[16],
                                      float directionY[16], float directionZ[16]) const {
    constexpr int kW = kLaneCount<Real>;
    static_assert(kW == 8 || kW == 16);
    // rawRays16's operations lane by lane, in registers throughout (values built in memory a
    // lane at a time made the vector loads after them wait, as narrow stores do): the image
    // positions in double, x + i + ox and y + r + oy; sx·r of the lane's column and base + sy·u
    // of its row, each rounded to float as there, then added.
    const __m128i steps = _mm_setr_epi32(0, 1, 2, 3);
    const __m256d across = _mm256_add_pd(
        _mm256_cvtepi32_pd(_mm_add_epi32(_mm_set1_epi32(x), steps)), _mm256_set1_pd(ox));
    const __m256d down = _mm256_add_pd(_mm256_cvtepi32_pd(_mm_add_epi32(_mm_set1_epi32(y), steps)),
                                       _mm256_set1_pd(oy));
    const Float4 px = _mm256_cvtpd_ps(across);
    const Float4 sy = _mm256_cvtpd_ps(_mm256_mul_pd(
        _mm256_sub_pd(_mm256_set1_pd(1.0), _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(2.0), down),
                                                         _mm256_set1_pd(invHeight_))),
        _mm256_set1_pd(halfHeight_)));
    const Float4 sx =
        (px * static_cast<float>(2.0 * invWidth_) - 1.0f) * static_cast<float>(halfWidth_);
    const V3<float>& base = orthographic_ ? eyeF_ : forwardF_;
    const V3<float>& fixed = orthographic_ ? forwardF_ : eyeF_;
    const Float4 columnX = sx * rightF_.x, columnY = sx * rightF_.y, columnZ = sx * rightF_.z;
    const Float4 rowX = base.x + sy * upF_.x, rowY = base.y + sy * upF_.y,
                 rowZ = base.z + sy * upF_.z;
    float* varying[3] = {directionX, directionY, directionZ};
    float* constant[3] = {originX, originY, originZ};
    if (orthographic_) std::swap(varying, constant);
    const Real fixedAxis[3] = {splat<Real>(fixed.x), splat<Real>(fixed.y), splat<Real>(fixed.z)};
    const auto store = [&](int at, int axis, Real row, Real column) {
        storeLanes(varying[axis] + at, row + column);
        storeLanes(constant[axis] + at, fixedAxis[axis]);
    };
    // Lane 4r + i: row r's value plus column i's, spread by permutes. (The masked forms, all
    // lanes on: GCC 12's plain ones read an "undefined" register that -Wuninitialized flags.)
    if constexpr (kW == 16) {
        const __m512 none = _mm512_setzero_ps();
        const auto all = static_cast<__mmask16>(0xFFFF);
        const __m512i spread = _mm512_set_epi32(3, 3, 3, 3, 2, 2, 2, 2, 1, 1, 1, 1, 0, 0, 0, 0);
        const auto columns = [&](Float4 v) { return _mm512_mask_broadcast_f32x4(none, all, v); };
        const auto rows = [&](Float4 v) {
            return Real(_mm512_mask_permutexvar_ps(none, all, spread, columns(v)));
        };
        store(0, 0, rows(rowX), Real(columns(columnX)));
        store(0, 1, rows(rowY), Real(columns(columnY)));
        store(0, 2, rows(rowZ), Real(columns(columnZ)));
    } else {
        const auto columns = [](Float4 v) { return _mm256_set_m128(v, v); };
        const __m256i spread[2] = {_mm256_set_epi32(1, 1, 1, 1, 0, 0, 0, 0),
                                   _mm256_set_epi32(3, 3, 3, 3, 2, 2, 2, 2)};
        for (int half = 0; half < 2; ++half) {
            const auto rows = [&](Float4 v) {
                return Real(_mm256_permutevar8x32_ps(columns(v), spread[half]));
            };
            store(kW * half, 0, rows(rowX), Real(columns(columnX)));
            store(kW * half, 1, rows(rowY), Real(columns(columnY)));
            store(kW * half, 2, rows(rowZ), Real(columns(columnZ)));
        }
    }
}

}  // namespace illum
