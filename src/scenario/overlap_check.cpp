// The initial-overlap check without a pair list: particles sorted by cell
// (cells 2 r_max wide), each compared with the particles of its 27 cells
// until the first overlap. Memory is 32 B a particle whatever the overlaps
// (a pair list of coincident particles grows as N^2).
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/periodic.hpp"
#include "scenario/sections.hpp"

namespace drumdem::scenario_sections {

std::pair<int64_t, int64_t> first_overlap(const Model& m, const Particles& p) {
  const size_t n = p.size();
  if (n < 2) return {-1, -1};
  const double r_max = *std::max_element(p.radius.begin(), p.radius.end());
  const Vec3 len = m.domain.length();
  const std::array<double, 3> length{len.x, len.y, len.z}, lower{m.domain.lower.x, m.domain.lower.y, m.domain.lower.z};
  const PeriodicImage image(m.domain.periodic, length);
  std::array<double, 3> cell{};
  std::array<int64_t, 3> count{};  // cells along a periodic axis (0: open axis)
  for (int a = 0; a < 3; ++a) {
    cell[a] = 2.0 * r_max;
    if (m.domain.periodic[a]) {
      count[a] = std::max<int64_t>(1, static_cast<int64_t>(std::floor(length[a] / cell[a])));
      cell[a] = length[a] / double(count[a]);
    }
  }
  const auto coordinate = [&](int a, double x) {
    if (count[a] > 0) {
      const double u = x - lower[a] - length[a] * std::floor((x - lower[a]) / length[a]);
      return std::clamp<int64_t>(static_cast<int64_t>(u / cell[a]), 0, count[a] - 1);
    }
    return static_cast<int64_t>(std::floor(std::clamp(x / cell[a], -1e15, 1e15)));
  };
  using Key = std::array<int64_t, 3>;
  std::vector<std::pair<Key, int64_t>> keyed(n);
  for (size_t i = 0; i < n; ++i)
    keyed[i] = {Key{coordinate(0, p.x[i]), coordinate(1, p.y[i]), coordinate(2, p.z[i])}, static_cast<int64_t>(i)};
  std::sort(keyed.begin(), keyed.end());
  const auto cell_of = [&](size_t i) { return Key{coordinate(0, p.x[i]), coordinate(1, p.y[i]), coordinate(2, p.z[i])}; };

  for (size_t i = 0; i < n; ++i) {
    const Key c = cell_of(i);
    std::vector<Key> near;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          Key k{c[0] + dx, c[1] + dy, c[2] + dz};
          for (int a = 0; a < 3; ++a)
            if (count[a] > 0) k[a] = ((k[a] % count[a]) + count[a]) % count[a];
          if (std::find(near.begin(), near.end(), k) == near.end()) near.push_back(k);
        }
    for (const Key& k : near) {
      auto it = std::lower_bound(keyed.begin(), keyed.end(), std::pair<Key, int64_t>{k, -1});
      for (; it != keyed.end() && it->first == k; ++it) {
        const size_t j = static_cast<size_t>(it->second);
        if (j <= i || (p.fixed(i) && p.fixed(j))) continue;  // two wall beads: one rigid body
        const double dx = image.fold(0, p.x[j] - p.x[i]), dy = image.fold(1, p.y[j] - p.y[i]),
                     dz = image.fold(2, p.z[j] - p.z[i]);
        const double reach = p.radius[i] + p.radius[j];
        if (dx * dx + dy * dy + dz * dz < reach * reach) return {static_cast<int64_t>(i), static_cast<int64_t>(j)};
      }
    }
  }
  return {-1, -1};
}

}  // namespace drumdem::scenario_sections
