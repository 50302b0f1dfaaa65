#include "granulation/granules.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numeric>

#include "granulation/wetting.hpp"

namespace drumdem {
namespace {

struct UnionFind {
  std::vector<int32_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int32_t root(int32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(int32_t a, int32_t b) {
    a = root(a);
    b = root(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the smallest index is the root
  }
};

double wrap(double x, double lo, double len) { return len > 0.0 ? x - len * std::floor((x - lo) / len) : x; }

}  // namespace

std::vector<Granule> find_granules(const Particles& p, const std::vector<std::pair<int32_t, int32_t>>& bonded,
                                   const Model& m) {
  const size_t n = p.size();
  UnionFind uf(n);
  for (const auto& [a, b] : bonded) uf.join(a, b);
  std::vector<int32_t> count(n, 0);
  for (size_t i = 0; i < n; ++i) ++count[uf.root(static_cast<int32_t>(i))];
  std::vector<int32_t> index(n, -1);  // granule of each root
  std::vector<Granule> out;
  for (size_t i = 0; i < n; ++i) {
    const int32_t r = uf.root(static_cast<int32_t>(i));
    if (count[r] < 2) continue;
    if (index[r] < 0) {
      index[r] = static_cast<int32_t>(out.size());
      out.emplace_back();
    }
    out[index[r]].members.push_back(static_cast<int32_t>(i));
  }
  // Unwrapped positions: from each granule's first member along its bonds.
  const PeriodicImage image = periodic_image(m);
  std::vector<std::vector<int32_t>> adjacent(n);
  for (const auto& [a, b] : bonded) {
    adjacent[a].push_back(b);
    adjacent[b].push_back(a);
  }
  std::vector<Vec3> unwrapped(n);
  std::vector<uint8_t> seen(n, 0);
  std::vector<int32_t> queue;
  for (Granule& g : out) {
    const int32_t first = g.members.front();
    unwrapped[first] = p.position(first);
    seen[first] = 1;
    queue.assign(1, first);
    for (size_t q = 0; q < queue.size(); ++q) {
      const int32_t a = queue[q];
      for (int32_t b : adjacent[a]) {
        if (seen[b]) continue;
        seen[b] = 1;
        const Vec3 d{image.fold(0, p.x[b] - p.x[a]), image.fold(1, p.y[b] - p.y[a]), image.fold(2, p.z[b] - p.z[a])};
        unwrapped[b] = unwrapped[a] + d;
        queue.push_back(b);
      }
    }
    double volume = 0.0;
    Vec3 moment;
    for (int32_t i : g.members) {
      g.mass += p.mass[i];
      moment += p.mass[i] * unwrapped[i];
      volume += std::pow(2.0 * p.radius[i], 3);
    }
    g.diameter = std::cbrt(volume);
    const Vec3 c = (1.0 / g.mass) * moment;
    const Vec3 lo = m.domain.lower;
    g.centroid = {wrap(c.x, lo.x, image.length[0]), wrap(c.y, lo.y, image.length[1]), wrap(c.z, lo.z, image.length[2])};
  }
  return out;
}

std::vector<Granule> find_granules(const Model& m, const State& s) {
  std::vector<std::pair<int32_t, int32_t>> pairs;
  pairs.reserve(s.bonds.size());
  for (const Bond& b : s.bonds) pairs.emplace_back(b.i, b.j);
  return find_granules(s.particles, pairs, m);
}

std::string granules_csv_header() {
  std::string h = "time_s,granules,largest,mean_size,granulated_mass_fraction";
  for (size_t k = 0; k + 1 < granule_class_lower.size(); ++k) {
    const int lo = granule_class_lower[k], hi = granule_class_lower[k + 1] - 1;
    const std::string name = k + 2 == granule_class_lower.size() ? fmt::format("{}_up", lo)
                             : lo == hi                          ? fmt::format("{}", lo)
                                                                 : fmt::format("{}_{}", lo, hi);
    h += fmt::format(",n_{},mass_fraction_{}", name, name);
  }
  return h + "\n";
}

std::string granules_csv_row(double time, const std::vector<Granule>& granules, const Particles& p) {
  double total = 0.0;
  for (size_t i = 0; i < p.size(); ++i)
    if (p.inv_mass.size() != p.size() || !p.fixed(i)) total += p.mass[i];  // the bed's, without wall beads
  size_t largest = 0, members = 0;
  double granulated = 0.0;
  constexpr size_t classes = granule_class_lower.size() - 1;
  std::array<int64_t, classes> number{};
  std::array<double, classes> mass{};
  for (const Granule& g : granules) {
    largest = std::max(largest, g.size());
    members += g.size();
    granulated += g.mass;
    size_t k = 0;
    while (k + 1 < classes && static_cast<int>(g.size()) >= granule_class_lower[k + 1]) ++k;
    ++number[k];
    mass[k] += g.mass;
  }
  const double mean = granules.empty() ? 0.0 : double(members) / double(granules.size());
  std::string row = fmt::format("{:.9e},{},{},{:.6f},{:.9e}", time, granules.size(), largest, mean,
                                total > 0.0 ? granulated / total : 0.0);
  for (size_t k = 0; k < classes; ++k) row += fmt::format(",{},{:.9e}", number[k], total > 0.0 ? mass[k] / total : 0.0);
  return row + "\n";
}

}  // namespace drumdem
