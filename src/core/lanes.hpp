// Two-lane arithmetic for the contact kernel. The Mindlin-Deresiewicz kernel
// is written once, as a template on its number type D: D = double evaluates
// one contact, D = Lanes two at once in SSE2 registers. Every operation is
// the same IEEE operation in both, branches are selects, so a contact gets
// the same bits whichever way it is evaluated (tests/contact/test_lanes.cpp).
#pragma once
#include <emmintrin.h>

#include <cmath>
#include <cstdint>

#include "core/fast_math.hpp"

namespace drumdem {

using Lanes = double __attribute__((vector_size(16)));     // two doubles
using LaneMask = int64_t __attribute__((vector_size(16)));  // a comparison of Lanes: all bits set where true
using LaneBits = uint64_t __attribute__((vector_size(16)));

// select(c, a, b): a where c holds, else b. Both are evaluated for Lanes.
inline double select(bool c, double a, double b) { return c ? a : b; }
inline Lanes select(LaneMask c, Lanes a, Lanes b) { return c ? a : b; }
inline bool all_of(bool c) { return c; }
inline bool all_of(LaneMask c) { return c[0] != 0 && c[1] != 0; }
inline bool any_of(bool c) { return c; }
inline bool any_of(LaneMask c) { return c[0] != 0 || c[1] != 0; }

inline double lane_sqrt(double x) { return std::sqrt(x); }
inline Lanes lane_sqrt(Lanes x) { return _mm_sqrt_pd(x); }
inline double lane_abs(double x) { return std::fabs(x); }
inline Lanes lane_abs(Lanes x) { return select(x < 0.0, -x, x); }

// fast_math.hpp's cube_root, lane by lane (the same bits).
inline Lanes cube_root(Lanes x) {
  // high / 3 = (high * 0xAAAAAAAB) >> 33 for a 32-bit high word, as the
  // compiler does it for the scalar version.
  const LaneBits high = __builtin_bit_cast(LaneBits, x) >> 32;
  const LaneBits third = __builtin_bit_cast(
      LaneBits, _mm_mul_epu32(__builtin_bit_cast(__m128i, high), _mm_set1_epi64x(0xAAAAAAABll))) >> 33;
  Lanes y = __builtin_bit_cast(Lanes, (third + 0x2A9F7893ull) << 32);
  Lanes y3 = y * y * y;
  y *= (y3 + 2.0 * x) / (2.0 * y3 + x);
  y3 = y * y * y;
  return y * ((y3 + 2.0 * x) / (2.0 * y3 + x));
}

// fast_math.hpp's length_restore, lane by lane.
inline Lanes length_restore(Lanes x) {
  const Lanes series = 1.0 + x * (0.5 + 0.375 * x);
  if (all_of(x < 1e-6)) return series;
  const Lanes exact = 1.0 / lane_sqrt(select(x < 1.0, 1.0 - x, Lanes{1.0, 1.0}));
  return select(x < 1e-6, series, exact);
}

// A 3-vector of D.
template <class D>
struct V3 {
  D x, y, z;
};
template <class D> inline V3<D> operator+(V3<D> a, V3<D> b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class D> inline V3<D> operator-(V3<D> a, V3<D> b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class D> inline V3<D> operator*(D s, V3<D> a) { return {s * a.x, s * a.y, s * a.z}; }
template <class D> inline D dot(V3<D> a, V3<D> b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class D, class M> inline V3<D> select(M c, V3<D> a, V3<D> b) {
  return {select(c, a.x, b.x), select(c, a.y, b.y), select(c, a.z, b.z)};
}

}  // namespace drumdem
