// SPDX-License-Identifier: Apache-2.0
#pragma once

// Four float lanes (one SSE register, the x86-64 baseline: no -march flag needed) for the
// renderer's batched shading, and the few operations the shading templates use, overloaded
// for plain double so that one template serves both the scalar breakdown and the renderer.

#include <emmintrin.h>

#include <cmath>
#include <type_traits>

namespace illum {

/// Four floats processed together (GCC vector extension; the same type as SSE's __m128).
using Float4 = float __attribute__((vector_size(16)));
/// Lane masks of Float4 comparisons: −1 (true) or 0 per lane.
using Mask4 = int __attribute__((vector_size(16)));

inline constexpr int kLanes4 = 4;

template <typename Real>
inline Real broadcast(double value) {
    if constexpr (std::is_same_v<Real, double>) {
        return value;
    } else {
        return Real{} + static_cast<float>(value);
    }
}

inline double sqrtOf(double x) { return std::sqrt(x); }
inline Float4 sqrtOf(Float4 x) { return _mm_sqrt_ps(x); }

// select(m, a, b): a where m holds, else b. The vector form is GCC's lane-wise ?:.
inline double select(bool m, double a, double b) { return m ? a : b; }
inline Float4 select(Mask4 m, Float4 a, Float4 b) { return m ? a : b; }

inline double maxOf(double a, double b) { return a > b ? a : b; }
inline Float4 maxOf(Float4 a, Float4 b) { return a > b ? a : b; }
inline double minOf(double a, double b) { return a < b ? a : b; }
inline Float4 minOf(Float4 a, Float4 b) { return a < b ? a : b; }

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
        for (int i = 0; i < kLanes4; ++i) r[i] = std::pow(x[i], static_cast<float>(n));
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
template <typename Triple>
inline void setLane(V3<Float4>& v, int k, const Triple& t) {
    v.x[k] = static_cast<float>(t[0]);
    v.y[k] = static_cast<float>(t[1]);
    v.z[k] = static_cast<float>(t[2]);
}

template <typename Real, typename M>
inline V3<Real> select3(M m, const V3<Real>& a, const V3<Real>& b) {
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

}  // namespace illum
