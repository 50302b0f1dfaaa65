#include "boundary/wall_layer.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <numbers>
#include <random>

#include "boundary/drum.hpp"
#include "core/error.hpp"

namespace drumdem {
namespace {

bool periodic_ends(const Drum& d, int dimension) { return dimension == 3 && d.ends == DrumEnds::periodic; }

// Squared distance of sites a and b (the axial gap folded on a periodic drum).
double site_distance2(const Drum& d, int dimension, const WallLayer& L, size_t a, size_t b) {
  const double dx = L.x[a] - L.x[b], dy = L.y[a] - L.y[b];
  double dz = L.z[a] - L.z[b];
  if (periodic_ends(d, dimension)) dz -= d.length * std::nearbyint(dz / d.length);
  return dx * dx + dy * dy + dz * dz;
}

void add_site(WallLayer& L, double centre_radius, double theta, double z) {
  L.x.push_back(centre_radius * std::cos(theta));
  L.y.push_back(centre_radius * std::sin(theta));
  L.z.push_back(z);
}

inline double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

WallLayer regular_wall_layer(const Drum& d, int dimension, double radius, double spacing) {
  WallLayer L;
  L.radius = radius;
  const double rc = d.radius - radius;  // the centres' circle
  const int64_t around = std::max<int64_t>(1, static_cast<int64_t>(std::floor(2.0 * std::numbers::pi * rc / spacing)));
  std::vector<double> zs{0.0};
  if (dimension == 3) {
    zs.clear();
    if (periodic_ends(d, dimension)) {
      const int64_t rings = std::max<int64_t>(1, static_cast<int64_t>(std::floor(d.length / spacing)));
      for (int64_t k = 0; k < rings; ++k) zs.push_back(d.z_min + (double(k) + 0.5) * d.length / double(rings));
    } else if (d.length >= 2.0 * radius) {  // between the caps, centred
      const int64_t rings = static_cast<int64_t>(std::floor((d.length - 2.0 * radius) / spacing)) + 1;
      for (int64_t k = 0; k < rings; ++k)
        zs.push_back(d.z_min + 0.5 * d.length + (double(k) - 0.5 * double(rings - 1)) * spacing);
    }
  }
  for (double z : zs)
    for (int64_t k = 0; k < around; ++k) add_site(L, rc, 2.0 * std::numbers::pi * double(k) / double(around), z);
  return L;
}

WallLayer random_wall_layer(const Drum& d, int dimension, double radius, int64_t count, uint64_t seed) {
  WallLayer L;
  L.radius = radius;
  const double rc = d.radius - radius, diameter2 = 4.0 * radius * radius;
  const bool capped = dimension == 3 && !periodic_ends(d, dimension);
  if (capped && d.length < 2.0 * radius)
    throw Error(fmt::format("the drum is shorter than a bead ({} m)", 2.0 * radius));
  std::mt19937_64 rng(seed);
  for (int64_t k = 0; k < count; ++k) {
    bool placed = false;
    for (int tries = 0; tries < 1000 && !placed; ++tries) {
      const double theta = 2.0 * std::numbers::pi * unit(rng);
      const double u = unit(rng);
      const double z = dimension == 2 ? 0.0
                       : capped       ? d.z_min + radius + u * (d.length - 2.0 * radius)
                                      : d.z_min + u * d.length;
      add_site(L, rc, theta, z);
      placed = true;
      for (size_t j = 0; j + 1 < L.size() && placed; ++j)
        placed = site_distance2(d, dimension, L, j, L.size() - 1) >= diameter2;
      if (!placed) {
        L.x.pop_back();
        L.y.pop_back();
        L.z.pop_back();
      }
    }
    if (!placed)
      throw Error(
          fmt::format("bead {} of {} finds no place clear of the others in 1000 draws: the wall is too "
                      "crowded for this count",
                      k + 1, count));
  }
  return L;
}

std::string wall_layer_overlap(const Drum& d, int dimension, const WallLayer& L) {
  const double diameter2 = 4.0 * L.radius * L.radius;
  for (size_t a = 0; a < L.size(); ++a)
    for (size_t b = a + 1; b < L.size(); ++b) {
      const double d2 = site_distance2(d, dimension, L, a, b);
      if (d2 < diameter2)
        return fmt::format("beads {} and {} are {:.6g} m apart, under their diameter {:.6g} m", a, b, std::sqrt(d2),
                           2.0 * L.radius);
    }
  return "";
}

void place_wall_layer(const Model& model, double drum_angle, double time, Particles& p) {
  if (!model.drum || model.drum->wall_layer.size() == 0) return;
  const Drum& d = *model.drum;
  const double c = std::cos(drum_angle), s = std::sin(drum_angle), omega = drum_speed_at(model, d, time);
  for (size_t i = 0; i < p.size(); ++i)
    if (p.fixed(i)) place_wall_bead(d, p, i, c, s, omega);
}

}  // namespace drumdem
