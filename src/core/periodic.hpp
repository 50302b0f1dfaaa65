// Minimum-image separation on the periodic axes of the box.
#pragma once
#include <array>
#include <cmath>

namespace drumdem {

struct PeriodicImage {
  std::array<double, 3> length{0, 0, 0};      // box length on periodic axes, 0 on open ones, m
  std::array<double, 3> inv_length{0, 0, 0};  // 1/length, 0 on open axes

  PeriodicImage() = default;
  PeriodicImage(std::array<bool, 3> periodic, std::array<double, 3> box_length) {
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) { length[a] = box_length[a]; inv_length[a] = 1.0 / box_length[a]; }
  }
  // The periodic axes: bit a set where axis a is.
  int folds() const { return (length[0] != 0.0 ? 1 : 0) | (length[1] != 0.0 ? 2 : 0) | (length[2] != 0.0 ? 4 : 0); }
  // Separation d on axis a folded to the nearest image (identity on open axes).
  double fold(int a, double d) const { return d - length[a] * std::nearbyint(d * inv_length[a]); }
};

}  // namespace drumdem
