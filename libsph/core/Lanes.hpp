#pragma once
// Sixteen floats in one vector register: what the pair sweeps compute with, one query particle
// a lane (neighbors/ClusterPairs.hpp). The same arithmetic the scalar code writes with float
// or double (kernels, pair terms, viscosity) then runs on sixteen particles at once: those are
// templates on their number type, and use maxOf, minOf, sqrtOf and select below for what the
// standard library names for scalars only.
//
// Built on the GCC/Clang vector extension, so the compiler keeps the lanes in registers and
// picks the instructions (AVX-512: one register; AVX2: two; SSE: four).

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace sph {

inline constexpr int laneCount = 16;

/// A lane-wise comparison's result: all bits set where it holds.
struct LaneMask {
    using Bits = std::int32_t __attribute__((vector_size(64)));
    Bits bits;
};

struct FloatLanes {
    using Vector = float __attribute__((vector_size(64)));
    Vector v;

    FloatLanes() : v(Vector{} + 0.0f) {}
    FloatLanes(float s) : v(Vector{} + s) {} // NOLINT: a scalar is the same in every lane
    explicit FloatLanes(Vector x) : v(x) {}

    float operator[](int l) const { return v[l]; }
    void set(int l, float s) { v[l] = s; }

    FloatLanes& operator+=(FloatLanes o) {
        v += o.v;
        return *this;
    }
    friend FloatLanes operator+(FloatLanes a, FloatLanes b) { return FloatLanes(a.v + b.v); }
    friend FloatLanes operator-(FloatLanes a, FloatLanes b) { return FloatLanes(a.v - b.v); }
    friend FloatLanes operator*(FloatLanes a, FloatLanes b) { return FloatLanes(a.v * b.v); }
    friend FloatLanes operator/(FloatLanes a, FloatLanes b) { return FloatLanes(a.v / b.v); }
    friend FloatLanes operator-(FloatLanes a) { return FloatLanes(-a.v); }
    friend LaneMask operator<=(FloatLanes a, FloatLanes b) { return {a.v <= b.v}; }
    friend LaneMask operator<(FloatLanes a, FloatLanes b) { return {a.v < b.v}; }
};

/// Where m holds, a; elsewhere b.
inline FloatLanes select(LaneMask m, FloatLanes a, FloatLanes b) {
    using Bits = LaneMask::Bits;
    const Bits r = (m.bits & std::bit_cast<Bits>(a.v)) | (~m.bits & std::bit_cast<Bits>(b.v));
    return FloatLanes(std::bit_cast<FloatLanes::Vector>(r));
}
inline FloatLanes maxOf(FloatLanes a, FloatLanes b) {
    return select(a < b, b, a);
}
inline FloatLanes minOf(FloatLanes a, FloatLanes b) {
    return select(b < a, b, a);
}
inline FloatLanes sqrtOf(FloatLanes a) {
    FloatLanes r; // one vector square root (the build has -fno-math-errno)
    for (int l = 0; l < laneCount; ++l) r.v[l] = std::sqrt(a.v[l]);
    return r;
}

// The same names for scalars, so that one template serves both.
template <class T> inline T select(bool m, T a, T b) {
    return m ? a : b;
}
inline float maxOf(float a, float b) {
    return std::max(a, b);
}
inline double maxOf(double a, double b) {
    return std::max(a, b);
}
inline float minOf(float a, float b) {
    return std::min(a, b);
}
inline double minOf(double a, double b) {
    return std::min(a, b);
}
inline float sqrtOf(float a) {
    return std::sqrt(a);
}
inline double sqrtOf(double a) {
    return std::sqrt(a);
}

} // namespace sph
