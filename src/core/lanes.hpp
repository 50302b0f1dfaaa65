// Lane arithmetic for the contact kernel. The Mindlin-Deresiewicz kernel is
// written once, as a template on its number type D: D = double evaluates one
// contact, D = Lanes kLanes at once: eight in AVX-512 registers, four in AVX2
// ones or two in SSE2 ones, as the build's target allows (DRUMDEM_ARCH). Every operation is the
// same IEEE operation in both (the build does not contract a*b+c into FMAs),
// so a contact gets the same bits whichever way it is evaluated
// (tests/contact/test_lanes.cpp).
#pragma once
#include <immintrin.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "core/fast_math.hpp"

namespace drumdem {

#if defined(__AVX512F__)
inline constexpr int kLanes = 8;
#elif defined(__AVX2__)
inline constexpr int kLanes = 4;
#else
inline constexpr int kLanes = 2;
#endif
using Lanes = double __attribute__((vector_size(8 * kLanes)));
using LaneMask = int64_t __attribute__((vector_size(8 * kLanes)));  // a comparison of Lanes: all bits set where true
using LaneBits = uint64_t __attribute__((vector_size(8 * kLanes)));

// select(c, a, b): a where c holds, else b. Both are evaluated for Lanes.
inline double select(bool c, double a, double b) { return c ? a : b; }
inline Lanes select(LaneMask c, Lanes a, Lanes b) { return c ? a : b; }
inline bool all_of(bool c) { return c; }
inline bool any_of(bool c) { return c; }
#if defined(__AVX512F__)
inline bool all_of(LaneMask c) {
  const __m512i m = __builtin_bit_cast(__m512i, c);
  return _mm512_test_epi64_mask(m, m) == 0xFF;
}
inline bool any_of(LaneMask c) {
  const __m512i m = __builtin_bit_cast(__m512i, c);
  return _mm512_test_epi64_mask(m, m) != 0;
}
// The builtins directly: GCC 12's _mm512_sqrt_pd and _mm512_mul_epu32 pass an
// undefined vector that -Wuninitialized reports.
inline Lanes lane_sqrt(Lanes x) {
  return __builtin_ia32_sqrtpd512_mask(x, x, static_cast<__mmask8>(-1), _MM_FROUND_CUR_DIRECTION);
}
inline LaneBits low_words_times(LaneBits a, int64_t b) {  // a's lanes below 2^32 here: a plain 64-bit product
  return a * static_cast<uint64_t>(b);
}
#elif defined(__AVX2__)
inline bool all_of(LaneMask c) { return _mm256_movemask_pd(__builtin_bit_cast(__m256d, c)) == 0xF; }
inline bool any_of(LaneMask c) { return _mm256_movemask_pd(__builtin_bit_cast(__m256d, c)) != 0; }
inline Lanes lane_sqrt(Lanes x) { return _mm256_sqrt_pd(x); }
inline LaneBits low_words_times(LaneBits a, int64_t b) {  // low 32 bits of each lane times b's, 64-bit products
  return __builtin_bit_cast(LaneBits, _mm256_mul_epu32(__builtin_bit_cast(__m256i, a), _mm256_set1_epi64x(b)));
}
#else
inline bool all_of(LaneMask c) { return _mm_movemask_pd(__builtin_bit_cast(__m128d, c)) == 0x3; }
inline bool any_of(LaneMask c) { return _mm_movemask_pd(__builtin_bit_cast(__m128d, c)) != 0; }
inline Lanes lane_sqrt(Lanes x) { return _mm_sqrt_pd(x); }
inline LaneBits low_words_times(LaneBits a, int64_t b) {
  return __builtin_bit_cast(LaneBits, _mm_mul_epu32(__builtin_bit_cast(__m128i, a), _mm_set1_epi64x(b)));
}
#endif

// kLanes consecutive values of an array (any alignment), and back; for
// D = double, one value. Floats are widened exactly.
using FloatLanes = float __attribute__((vector_size(4 * kLanes)));
template <class D>
[[gnu::always_inline]] inline D load_lanes(const double* a) {
  D v;
  std::memcpy(&v, a, sizeof v);
  return v;
}
template <class D>
[[gnu::always_inline]] inline D load_lanes(const float* a) {
  if constexpr (std::is_same_v<D, double>) {
    return static_cast<double>(*a);
  } else {
    FloatLanes v;
    std::memcpy(&v, a, sizeof v);
    return __builtin_convertvector(v, Lanes);
  }
}
template <class D>
[[gnu::always_inline]] inline void store_lanes(double* a, D v) {
  std::memcpy(a, &v, sizeof v);
}
// Not c, for a comparison of either number type.
inline bool lane_not(bool c) { return !c; }
inline LaneMask lane_not(LaneMask c) { return ~c; }
// Whether x is finite (not infinite, not NaN), as a comparison both number
// types have: x - x is 0 for a finite x and NaN otherwise.
template <class D>
[[gnu::always_inline]] inline auto lane_finite(D x) {
  return x - x == 0.0;
}

template <class D>
inline D lanes_of(double v) {
  return D{} + v;  // v in every lane
}

inline double lane_sqrt(double x) { return std::sqrt(x); }
inline double lane_abs(double x) { return std::fabs(x); }
inline Lanes lane_abs(Lanes x) { return select(x < 0.0, -x, x); }

// fast_math.hpp's cube_root, lane by lane (the same bits).
inline Lanes cube_root(Lanes x) {
  // high / 3 = (high * 0xAAAAAAAB) >> 33 for a 32-bit high word, as the
  // compiler does it for the scalar version.
  const LaneBits high = __builtin_bit_cast(LaneBits, x) >> 32;
  const LaneBits third = low_words_times(high, 0xAAAAAAABll) >> 33;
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
  const Lanes exact = 1.0 / lane_sqrt(select(x < 1.0, 1.0 - x, Lanes{} + 1.0));
  return select(x < 1e-6, series, exact);
}

// A 3-vector of D.
template <class D>
struct V3 {
  D x, y, z;
};
template <class D>
inline V3<D> operator+(V3<D> a, V3<D> b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class D>
inline V3<D> operator-(V3<D> a, V3<D> b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class D>
inline V3<D> operator*(D s, V3<D> a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class D>
inline D dot(V3<D> a, V3<D> b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class D, class M>
inline V3<D> select(M c, V3<D> a, V3<D> b) {
  return {select(c, a.x, b.x), select(c, a.y, b.y), select(c, a.z, b.z)};
}

}  // namespace drumdem
