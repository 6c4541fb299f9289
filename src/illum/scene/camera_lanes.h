// SPDX-License-Identifier: Apache-2.0
#pragma once

// Camera::rawRaysBlockLanes and rawRaysAtLanes, for the files built for AVX2 and AVX-512 only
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

#ifdef __AVX512F__
template <typename Real>
inline void Camera::rawRaysAtLanes(int count, const float* px, const double* py, float originX[16],
                                   float originY[16], float originZ[16], float directionX[16],
                                   float directionY[16], float directionZ[16]) const {
    static_assert(kLaneCount<Real> == 16);
    // rawRaysAt's operations, 16 lanes at once: sy in double, rounded to float, then the float
    // sums in its order. (The masked forms: GCC 12's plain ones read an "undefined" register
    // that -Wuninitialized flags.)
    const auto live = static_cast<__mmask16>((1u << count) - 1u);
    const auto half = static_cast<__mmask8>(0xFF);
    const auto all = static_cast<__mmask16>(0xFFFF);
    const auto syOf = [&](const double* at, __mmask8 lanes) {
        const __m512d y = _mm512_maskz_loadu_pd(lanes, at);
        const __m512d s =
            (_mm512_set1_pd(1.0) - _mm512_set1_pd(2.0) * y * _mm512_set1_pd(invHeight_)) *
            _mm512_set1_pd(halfHeight_);
        return _mm512_maskz_cvtpd_ps(half, s);
    };
    const Real sy = Real(_mm512_maskz_insertf32x8(
        all, _mm512_maskz_insertf32x8(all, _mm512_setzero_ps(), syOf(py, live & 0xFFu), 0),
        syOf(py + 8, static_cast<__mmask8>(live >> 8u)), 1));
    const Real x = Real(_mm512_maskz_loadu_ps(live, px));
    const Real sx =
        (x * static_cast<float>(2.0 * invWidth_) - 1.0f) * static_cast<float>(halfWidth_);
    const V3<float>& base = orthographic_ ? eyeF_ : forwardF_;
    const V3<float>& fixed = orthographic_ ? forwardF_ : eyeF_;
    float* varying[3] = {directionX, directionY, directionZ};
    float* constant[3] = {originX, originY, originZ};
    if (orthographic_) std::swap(varying, constant);
    const auto store = [&](float* to, Real v) { _mm512_mask_storeu_ps(to, live, __m512(v)); };
    store(varying[0], (base.x + sy * upF_.x) + sx * rightF_.x);
    store(varying[1], (base.y + sy * upF_.y) + sx * rightF_.y);
    store(varying[2], (base.z + sy * upF_.z) + sx * rightF_.z);
    store(constant[0], splat<Real>(fixed.x));
    store(constant[1], splat<Real>(fixed.y));
    store(constant[2], splat<Real>(fixed.z));
}
#endif

}  // namespace illum
