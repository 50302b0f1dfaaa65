// The kernel's inline cube root and length-restoring factor against libm.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/fast_math.hpp"

namespace drumdem {
namespace {

TEST(FastMath, CubeRootWithin1e14OfLibm) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(0.5, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    // The theta argument lies in (0, 1]; cover far beyond it as well.
    const double x = std::ldexp(mantissa(rng), static_cast<int>(rng() % 400) - 300);
    worst = std::max(worst, std::fabs(cube_root(x) - std::cbrt(x)) / std::cbrt(x));
  }
  EXPECT_LT(worst, 1e-14);
  EXPECT_NEAR(cube_root(1.0), 1.0, 1e-15);
  EXPECT_NEAR(cube_root(0.125), 0.5, 1e-15);
  EXPECT_NEAR(cube_root(1e-300), 1e-100, 1e-114);
}

TEST(FastMath, LengthRestoreMatchesSqrtOnBothBranches) {
  for (double x : {0.0, 1e-12, 1e-9, 5e-7, 9.99e-7, 1e-6, 1e-4, 0.1, 0.5, 0.99}) {
    const double exact = 1.0 / std::sqrt(1.0 - x);
    EXPECT_NEAR(length_restore(x), exact, 2e-16 * exact) << x;
  }
}

}  // namespace
}  // namespace drumdem
