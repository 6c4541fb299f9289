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
#include <cstdint>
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

// ---- Byte lanes ------------------------------------------------------------------------------
// Sixteen bytes processed together (one SSE2 register, the x86-64 baseline): adaptive
// sampling's planes of 8-bit codes and hit identities, and its neighbourhood comparisons. The
// operations the renderer needs, named, so that no code outside math/ and the per-instruction-
// set files spells an intrinsic.

/// Sixteen unsigned bytes (the same type as SSE2's __m128i, reinterpreted).
using Bytes16 = std::uint8_t __attribute__((vector_size(16)));
/// Four 32-bit unsigned lanes (sixteen bytes seen as four words).
using Words4 = std::uint32_t __attribute__((vector_size(16)));
/// Four 32-bit signed lanes: Float4's conversions to integers.
using Int4 = std::int32_t __attribute__((vector_size(16)));

inline __m128i asM128i(Bytes16 v) { return reinterpret_cast<__m128i>(v); }
inline Bytes16 asBytes(__m128i v) { return reinterpret_cast<Bytes16>(v); }

/// Sixteen bytes from and to memory at any alignment.
inline Bytes16 loadBytes16(const void* p) {
    return asBytes(_mm_loadu_si128(static_cast<const __m128i*>(p)));
}
inline void storeBytes16(void* p, Bytes16 v) {
    _mm_storeu_si128(static_cast<__m128i*>(p), asM128i(v));
}
/// `value` in every byte.
inline Bytes16 splatBytes(std::uint8_t value) {
    return asBytes(_mm_set1_epi8(static_cast<char>(value)));
}
/// Four words (byte 4i to 4i + 3 the word i, little-endian).
inline Bytes16 bytesOfWords(std::uint32_t w0, std::uint32_t w1, std::uint32_t w2,
                            std::uint32_t w3) {
    return asBytes(_mm_setr_epi32(static_cast<int>(w0), static_cast<int>(w1), static_cast<int>(w2),
                                  static_cast<int>(w3)));
}

/// Lane-wise unsigned extremes, and a − b saturated at 0.
inline Bytes16 maxOf(Bytes16 a, Bytes16 b) { return asBytes(_mm_max_epu8(asM128i(a), asM128i(b))); }
inline Bytes16 minOf(Bytes16 a, Bytes16 b) { return asBytes(_mm_min_epu8(asM128i(a), asM128i(b))); }
inline Bytes16 subSaturated(Bytes16 a, Bytes16 b) {
    return asBytes(_mm_subs_epu8(asM128i(a), asM128i(b)));
}
/// 0xff where a = b, else 0.
inline Bytes16 equalMask(Bytes16 a, Bytes16 b) {
    return asBytes(_mm_cmpeq_epi8(asM128i(a), asM128i(b)));
}
/// Bit i: the top bit of byte i (a mask's lanes).
inline unsigned maskBits(Bytes16 m) { return static_cast<unsigned>(_mm_movemask_epi8(asM128i(m))); }
/// Whether every byte of a mask is 0.
inline bool noneOf(Bytes16 m) { return maskBits(m) == 0; }

/// Lane i + 1 takes lane i, lane 0 takes `first` (the lanes moved one up, `first` shifted in).
inline Bytes16 lanesUp(Bytes16 v, std::uint8_t first) {
    return asBytes(_mm_or_si128(_mm_slli_si128(asM128i(v), 1), _mm_cvtsi32_si128(first)));
}
/// Lane i takes lane i + 1, lane 15 takes `last` (the lanes moved one down, `last` shifted in).
inline Bytes16 lanesDown(Bytes16 v, std::uint8_t last) {
    return asBytes(
        _mm_or_si128(_mm_srli_si128(asM128i(v), 1), _mm_slli_si128(_mm_cvtsi32_si128(last), 15)));
}

/// Each group of 4 lanes' smallest and largest byte, in the group's first lane (the others
/// hold partial results).
inline Bytes16 groupMin4(Bytes16 v) {
    __m128i m = asM128i(v);
    m = _mm_min_epu8(m, _mm_srli_epi32(m, 8));
    return asBytes(_mm_min_epu8(m, _mm_srli_epi32(m, 16)));
}
inline Bytes16 groupMax4(Bytes16 v) {
    __m128i m = asM128i(v);
    m = _mm_max_epu8(m, _mm_srli_epi32(m, 8));
    return asBytes(_mm_max_epu8(m, _mm_srli_epi32(m, 16)));
}

/// Bytes 0-7: the 8 low bytes of a, bytes 8-15: those of b; and the same of their high bytes.
inline Bytes16 lowHalves(Bytes16 a, Bytes16 b) {
    return asBytes(_mm_unpacklo_epi64(asM128i(a), asM128i(b)));
}
inline Bytes16 highHalves(Bytes16 a, Bytes16 b) {
    return asBytes(_mm_unpackhi_epi64(asM128i(a), asM128i(b)));
}

/// The largest byte of each of 8 vectors, as bytes 0-7 (and again 8-15): a tree of byte
/// maxima, two vectors' halves side by side at each level.
inline Bytes16 largestBytes8(const Bytes16 (&v)[8]) {
    __m128i half[4];  // bytes 0-7: v[2i]'s 8 maxima of pairs, 8-15: v[2i + 1]'s
    for (std::size_t i = 0; i < 4; ++i)
        half[i] =
            asM128i(maxOf(lowHalves(v[2 * i], v[2 * i + 1]), highHalves(v[2 * i], v[2 * i + 1])));
    __m128i quarter[2];  // dword j: v[4i + j]'s 4 maxima of quarters
    for (std::size_t i = 0; i < 2; ++i) {
        const __m128 a = _mm_castsi128_ps(half[2 * i]);
        const __m128 b = _mm_castsi128_ps(half[2 * i + 1]);
        quarter[i] = _mm_max_epu8(_mm_castps_si128(_mm_shuffle_ps(a, b, _MM_SHUFFLE(2, 0, 2, 0))),
                                  _mm_castps_si128(_mm_shuffle_ps(a, b, _MM_SHUFFLE(3, 1, 3, 1))));
        quarter[i] = _mm_max_epu8(quarter[i], _mm_srli_epi32(quarter[i], 16));
        quarter[i] = _mm_and_si128(_mm_max_epu8(quarter[i], _mm_srli_epi32(quarter[i], 8)),
                                   _mm_set1_epi32(0xff));
    }
    const __m128i words = _mm_packs_epi32(quarter[0], quarter[1]);  // 8 values below 256
    return asBytes(_mm_packus_epi16(words, words));
}

/// Whether, for each i < 8, a's byte i plus its byte 8 + i, less 255, is at most `limit[i]`
/// (16-bit sums: no byte overflows).
inline bool pairSumsWithin(Bytes16 a, const std::int16_t (&limit)[8]) {
    const __m128i zero = _mm_setzero_si128();
    const __m128i sum = _mm_sub_epi16(
        _mm_add_epi16(_mm_unpacklo_epi8(asM128i(a), zero), _mm_unpackhi_epi8(asM128i(a), zero)),
        _mm_set1_epi16(255));
    const __m128i bound = _mm_loadu_si128(reinterpret_cast<const __m128i*>(limit));
    return _mm_movemask_epi8(_mm_cmpgt_epi16(sum, bound)) == 0;
}

/// Byte `b` of each of 16 words (words[0..15]), as 16 bytes.
inline Bytes16 byteOfWords16(const std::uint32_t* words, int b) {
    __m128i q[4];
    for (std::size_t i = 0; i < 4; ++i)
        q[i] = _mm_and_si128(
            _mm_srl_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(words + 4 * i)),
                          _mm_cvtsi32_si128(8 * b)),
            _mm_set1_epi32(0xff));
    // Packed without saturating: each is below 256.
    return asBytes(_mm_packus_epi16(_mm_packs_epi32(q[0], q[1]), _mm_packs_epi32(q[2], q[3])));
}

/// Whether the 16 words words[0..15] are all words[0].
inline bool allSame16(const std::uint32_t* words) {
    const __m128i first = _mm_set1_epi32(static_cast<int>(words[0]));
    __m128i same = _mm_set1_epi32(-1);
    for (int q = 0; q < 16; q += 4)
        same = _mm_and_si128(
            same,
            _mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(words + q)), first));
    return _mm_movemask_epi8(same) == 0xffff;
}

/// Four 4×4 blocks of bytes (each row-major, a row in 4 bytes) side by side as 4
/// rows of 16 bytes at rows[0..3]: row r is block 0's row r, then block 1's, 2's and 3's.
inline void blocksToRows(Bytes16 b0, Bytes16 b1, Bytes16 b2, Bytes16 b3, Bytes16* rows) {
    const __m128i rows01Left = _mm_unpacklo_epi32(asM128i(b0), asM128i(b1));
    const __m128i rows01Right = _mm_unpacklo_epi32(asM128i(b2), asM128i(b3));
    const __m128i rows23Left = _mm_unpackhi_epi32(asM128i(b0), asM128i(b1));
    const __m128i rows23Right = _mm_unpackhi_epi32(asM128i(b2), asM128i(b3));
    rows[0] = asBytes(_mm_unpacklo_epi64(rows01Left, rows01Right));
    rows[1] = asBytes(_mm_unpackhi_epi64(rows01Left, rows01Right));
    rows[2] = asBytes(_mm_unpacklo_epi64(rows23Left, rows23Right));
    rows[3] = asBytes(_mm_unpackhi_epi64(rows23Left, rows23Right));
}

/// A Float4's lanes truncated toward 0 (in range: no lane overflows).
inline Int4 truncateToInt(Float4 v) { return reinterpret_cast<Int4>(_mm_cvttps_epi32(v)); }

/// Sixteen 32-bit lanes (a, then b, c, d) as bytes, each saturated to [0, 255].
inline Bytes16 packBytes(Int4 a, Int4 b, Int4 c, Int4 d) {
    const __m128i lo = _mm_packs_epi32(reinterpret_cast<__m128i>(a), reinterpret_cast<__m128i>(b));
    const __m128i hi = _mm_packs_epi32(reinterpret_cast<__m128i>(c), reinterpret_cast<__m128i>(d));
    return asBytes(_mm_packus_epi16(lo, hi));
}

/// The four pixels' RGB of lanes r, g and b, interleaved at `to` (12 floats, any alignment).
inline void storeRgb4(float* to, Float4 r, Float4 g, Float4 b) {
    const __m128 rgLo = _mm_unpacklo_ps(r, g);                                   // r0 g0 r1 g1
    const __m128 rgHi = _mm_unpackhi_ps(r, g);                                   // r2 g2 r3 g3
    const __m128 gbLo = _mm_unpacklo_ps(g, b);                                   // g0 b0 g1 b1
    const __m128 gbHi = _mm_unpackhi_ps(g, b);                                   // g2 b2 g3 b3
    const __m128 b0r1 = _mm_shuffle_ps(b, r, _MM_SHUFFLE(1, 1, 0, 0));           // b0 b0 r1 r1
    const __m128 b2r3 = _mm_shuffle_ps(gbHi, rgHi, _MM_SHUFFLE(2, 2, 1, 1));     // b2 b2 r3 r3
    _mm_storeu_ps(to, _mm_shuffle_ps(rgLo, b0r1, _MM_SHUFFLE(2, 0, 1, 0)));      // r0 g0 b0 r1
    _mm_storeu_ps(to + 4, _mm_shuffle_ps(gbLo, rgHi, _MM_SHUFFLE(1, 0, 3, 2)));  // g1 b1 r2 g2
    _mm_storeu_ps(to + 8, _mm_shuffle_ps(b2r3, gbHi, _MM_SHUFFLE(3, 2, 2, 0)));  // b2 r3 g3 b3
}

}  // namespace illum
