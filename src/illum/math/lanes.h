// SPDX-License-Identifier: Apache-2.0
#pragma once

// Float lanes for the renderer's batched shading, and the few operations the shading templates
// use, overloaded for plain double so that one template serves both the scalar breakdown and
// the renderer. Four lanes (Float4) are one SSE register, the x86-64 baseline: every file may
// use them. Eight (Float8, AVX2) and sixteen (Float16, AVX-512) are compiled only in the files
// built for those instruction sets (math/isa.h: the renderer picks one at run time); their
// square root exists only where the compiler targets them (__AVX__, __AVX512F__), so using
// them anywhere else does not build.

#include <emmintrin.h>
#if defined(__AVX__) || defined(__AVX512F__)
#include <immintrin.h>
#endif

#include <cmath>
#include <cstring>
#include <type_traits>

namespace illum {

/// Four floats processed together (GCC vector extension; the same type as SSE's __m128).
using Float4 = float __attribute__((vector_size(16)));
/// Lane masks of Float4 comparisons: −1 (true) or 0 per lane.
using Mask4 = int __attribute__((vector_size(16)));
/// Eight floats (one AVX register), for the files compiled for AVX2.
using Float8 = float __attribute__((vector_size(32)));
using Mask8 = int __attribute__((vector_size(32)));
/// Sixteen floats (one AVX-512 register), for the files compiled for AVX-512.
using Float16 = float __attribute__((vector_size(64)));
using Mask16 = int __attribute__((vector_size(64)));

inline constexpr int kLanes4 = 4;

/// Whether `Real` is one of the float lane types (not double).
template <typename Real>
inline constexpr bool kIsLanes =
    std::is_same_v<Real, Float4> || std::is_same_v<Real, Float8> || std::is_same_v<Real, Float16>;

/// How many lanes `Real` has: 4, 8 or 16, and 1 for double.
template <typename Real>
inline constexpr int kLaneCount = kIsLanes<Real> ? static_cast<int>(sizeof(Real) / sizeof(float))
                                                 : 1;

/// The mask type of `Real`'s comparisons (bool for double).
template <typename Real>
using MaskOf = decltype(Real{} < Real{});

template <typename Real>
inline Real broadcast(double value) {
    if constexpr (std::is_same_v<Real, double>) {
        return value;
    } else {
        return Real{} + static_cast<float>(value);
    }
}

/// `value` in every lane, as it is (−0 stays −0, unlike 0 + value).
template <typename Real>
inline Real splat(float value) {
    Real v;
    for (int i = 0; i < kLaneCount<Real>; ++i) v[i] = value;
    return v;
}

/// Lanes read from and written to `kLaneCount<Real>` consecutive floats (any alignment).
template <typename Real>
inline Real loadLanes(const float* p) {
    Real v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
template <typename Real>
inline void storeLanes(float* p, Real v) {
    std::memcpy(p, &v, sizeof v);
}

inline double sqrtOf(double x) { return std::sqrt(x); }
inline Float4 sqrtOf(Float4 x) { return _mm_sqrt_ps(x); }
#ifdef __AVX__
inline Float8 sqrtOf(Float8 x) { return _mm256_sqrt_ps(x); }
#endif
#ifdef __AVX512F__
// The masked form, all lanes on: GCC 12's _mm512_sqrt_ps reads an "undefined" register that
// its own -Wuninitialized then flags.
inline Float16 sqrtOf(Float16 x) {
    return _mm512_mask_sqrt_ps(x, static_cast<__mmask16>(0xFFFF), x);
}
#endif

// select(m, a, b): a where m holds, else b. The vector form is GCC's lane-wise ?:.
inline double select(bool m, double a, double b) { return m ? a : b; }
template <typename Real, std::enable_if_t<kIsLanes<Real>, int> = 0>
inline Real select(MaskOf<Real> m, Real a, Real b) {
    return m ? a : b;
}

inline double maxOf(double a, double b) { return a > b ? a : b; }
inline double minOf(double a, double b) { return a < b ? a : b; }
template <typename Real, std::enable_if_t<kIsLanes<Real>, int> = 0>
inline Real maxOf(Real a, Real b) {
    return a > b ? a : b;
}
template <typename Real, std::enable_if_t<kIsLanes<Real>, int> = 0>
inline Real minOf(Real a, Real b) {
    return a < b ? a : b;
}

/// Whether any lane of mask `m` holds.
template <typename Mask>
inline bool anyOf(Mask m) {
    if constexpr (std::is_same_v<Mask, bool>) {
        return m;
    } else {
        int any = 0;
        for (std::size_t i = 0; i < sizeof(Mask) / sizeof(int); ++i) any |= m[i];
        return any != 0;
    }
}

/// Whether every lane of mask `m` holds.
template <typename Mask>
inline bool allOf(Mask m) {
    if constexpr (std::is_same_v<Mask, bool>) {
        return m;
    } else {
        int all = -1;
        for (std::size_t i = 0; i < sizeof(Mask) / sizeof(int); ++i) all &= m[i];
        return all == -1;
    }
}

// The same for the lane masks, in a few instructions each: GCC turns the loops above into a
// chain of a lane extraction and an OR per lane. Any bit of a lane counts for anyOf, all 32
// for allOf, as there. Mask8's and Mask16's exist only where the compiler targets AVX and
// AVX-512, as their square roots do.
inline bool anyOf(Mask4 m) {
    return _mm_movemask_epi8(_mm_cmpeq_epi32(__m128i(m), _mm_setzero_si128())) != 0xFFFF;
}
inline bool allOf(Mask4 m) {
    return _mm_movemask_epi8(_mm_cmpeq_epi32(__m128i(m), _mm_set1_epi32(-1))) == 0xFFFF;
}
#ifdef __AVX__
inline bool anyOf(Mask8 m) { return _mm256_testz_si256(__m256i(m), __m256i(m)) == 0; }
inline bool allOf(Mask8 m) { return _mm256_testc_si256(__m256i(m), _mm256_set1_epi32(-1)) != 0; }
#endif
#ifdef __AVX512F__
inline bool anyOf(Mask16 m) { return _mm512_test_epi32_mask(__m512i(m), __m512i(m)) != 0; }
inline bool allOf(Mask16 m) {
    return _mm512_cmpeq_epi32_mask(__m512i(m), _mm512_set1_epi32(-1)) == 0xFFFF;
}
#endif

/// x^n for x ≥ 0 and one exponent for every lane: binary powering for whole n up to 1024
/// (exact to rounding, far cheaper than pow), std::pow per lane otherwise; 0^0 = 1.
template <typename Real>
inline Real powerOf(Real x, double n) {
    if (n >= 0.0 && n <= 1024.0 && n == std::floor(n)) {
        auto e = static_cast<unsigned>(n);
        Real result = broadcast<Real>(1.0);
        Real base = x;
        while (e) {
            if (e & 1u) result *= base;
            e >>= 1u;
            if (e) base *= base;
        }
        return result;
    }
    if constexpr (std::is_same_v<Real, double>) {
        return std::pow(x, n);
    } else {
        Real r;
        for (int i = 0; i < kLaneCount<Real>; ++i) r[i] = std::pow(x[i], static_cast<float>(n));
        return r;
    }
}

/// A 3-vector of lanes (or of doubles): positions, directions and RGB triples alike.
template <typename Real>
struct V3 {
    Real x, y, z;

    friend V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
    friend V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
    friend V3 operator-(const V3& a) { return {-a.x, -a.y, -a.z}; }
    friend V3 operator*(const V3& a, const V3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
    friend V3 operator*(const V3& a, Real s) { return {a.x * s, a.y * s, a.z * s}; }
    friend V3 operator*(Real s, const V3& a) { return {a.x * s, a.y * s, a.z * s}; }
    friend V3 operator/(const V3& a, Real s) { return {a.x / s, a.y / s, a.z / s}; }
    V3& operator+=(const V3& b) {
        x += b.x;
        y += b.y;
        z += b.z;
        return *this;
    }
};

template <typename Real>
inline Real dot(const V3<Real>& a, const V3<Real>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

/// The same scalar triple in every lane.
template <typename Real, typename Triple>
inline V3<Real> broadcast3(const Triple& t) {
    return {broadcast<Real>(t[0]), broadcast<Real>(t[1]), broadcast<Real>(t[2])};
}

/// Sets lane `k` of `v` to the triple `t` (an Rgb, a Vec3 or three floats), rounded to float.
template <typename Real, typename Triple>
inline void setLane(V3<Real>& v, int k, const Triple& t) {
    v.x[k] = static_cast<float>(t[0]);
    v.y[k] = static_cast<float>(t[1]);
    v.z[k] = static_cast<float>(t[2]);
}

template <typename Real, typename M>
inline V3<Real> select3(M m, const V3<Real>& a, const V3<Real>& b) {
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

}  // namespace illum
