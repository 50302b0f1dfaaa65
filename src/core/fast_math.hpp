// Inline elementary functions for the contact kernel, where a libm call per
// contact and step is a measurable share of the step (docs/performance.md).
#pragma once
#include <bit>
#include <cstdint>

namespace drumdem {

// Cube root of a positive, finite, normal x to 1e-14 relative (test_fast_math):
// an exponent-thirds first guess (about 3 % off), then two Halley steps
// (cubic convergence: 3e-5, then below 1e-14). The MD slip factor theta needs
// no more, and two steps are a short dependency chain.
// The guess divides only the high word (sign, exponent, 20 mantissa bits),
// which is as good and is one 32x32-bit multiply in two lanes (lanes.hpp).
inline double cube_root(double x) {
  const uint32_t high = static_cast<uint32_t>(std::bit_cast<uint64_t>(x) >> 32);
  double y = std::bit_cast<double>(static_cast<uint64_t>(high / 3 + 0x2A9F7893u) << 32);
  double y3 = y * y * y;
  y *= (y3 + 2.0 * x) / (2.0 * y3 + x);
  y3 = y * y * y;
  return y * ((y3 + 2.0 * x) / (2.0 * y3 + x));
}

// sqrt(1 / (1 - x)) for 0 <= x < 1, the factor that restores the length of a
// vector whose component of relative square x was removed. Contact planes
// turn by a tiny angle per step, so x is almost always below 1e-6, where the
// series to x^2 is exact to rounding (next term 0.3125 x^3).
inline double length_restore(double x) {
  if (x < 1e-6) return 1.0 + x * (0.5 + 0.375 * x);
  return 1.0 / __builtin_sqrt(1.0 - x);
}

}  // namespace drumdem
