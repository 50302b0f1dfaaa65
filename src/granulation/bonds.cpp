#include "granulation/bonds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "contact/law_registry.hpp"
#include "granulation/wetting.hpp"

namespace drumdem {
namespace {

bool before(const Bond& a, const Bond& b) { return a.i < b.i || (a.i == b.i && a.j < b.j); }

// Contact point and total normal force of the open contact in slot sl of pair (i, j).
void contact_of(const PeriodicImage& image, const Particles& p, const PairList& L, int64_t sl, int32_t i, int32_t j,
                Vec3& point, double& normal_force) {
  const Vec3 d{image.fold(0, p.x[j] - p.x[i]), image.fold(1, p.y[j] - p.y[i]), image.fold(2, p.z[j] - p.z[i])};
  const double dist = norm(d);
  point = p.position(i) + (p.radius[i] / (p.radius[i] + p.radius[j])) * d;
  // output.force is the force on i; the normal n points from i to j, so a
  // repulsive force on i is along -n.
  normal_force = dist > 0.0 ? -dot(L.output_of(i, sl).force, d) / dist : 0.0;  // blocks of one: kept
}

// The bond's energy becomes its contact's own surface energy (JKR): the
// contact then pulls with N_c = 3 pi gamma_d R* and separates at the JKR
// overlap of gamma_d from the next step on. A contact never falls below its
// pair's dry surface energy (a barely wet bond does not weaken a cohesive
// pair). The model builder has raised the pair's max_surface_energy to
// max_bond_energy, so the neighbour list keeps the pair listed until then.
void pull_through_contact(const Model& m, const Particles& p, PairList& L, int64_t sl, const Bond& b) {
  const PairParams& pp = m.pair(p.material[b.i], p.material[b.j]);
  if (!has_surface_energy(pp)) return;  // a model built without the scenario's check: bookkeeping only
  const double energy = std::max(b.energy, pp.surface_energy);
  L.history_of(sl).surface_energy = std::min(energy, pp.max_surface_energy);
}

double drum_angle_of(const Model& m, Vec3 x) {
  if (!m.drum) return std::numeric_limits<double>::quiet_NaN();
  return std::atan2(x.y - m.drum->centre_y, x.x - m.drum->centre_x) * 180.0 / std::numbers::pi;
}

}  // namespace

double bond_energy(const Bond& b) {
  if (b.age >= b.dry_time) return b.pair_energy * b.dry_out_factor;
  return b.pair_energy * (1.0 + (b.dry_out_factor - 1.0) * (1.0 - std::exp(-b.age / b.time_scale)));
}

Bond make_bond(int32_t i, int32_t j, double gamma_i, const Spray* spray_i, double gamma_j, const Spray* spray_j,
               double time) {
  Bond b;
  b.i = std::min(i, j);
  b.j = std::max(i, j);
  b.pair_energy = 0.5 * (gamma_i + gamma_j);
  double factor = 0.0, scale = 0.0;
  int wet = 0;
  b.dry_time = 0.0;
  for (const auto& [g, sp] : {std::pair{gamma_i, spray_i}, std::pair{gamma_j, spray_j}}) {
    if (!sp || !(g > 0.0)) continue;
    factor += sp->dry_out_factor;
    scale += sp->bond_drying_time;
    b.dry_time += 0.5 * g / sp->max_energy * sp->max_dry_time;  // eq 6.5, the mean over the two
    ++wet;
  }
  if (wet > 0) {
    b.dry_out_factor = factor / wet;
    b.time_scale = scale / wet;
  }
  b.formed = time;
  b.energy = bond_energy(b);
  return b;
}

int64_t find_bond(const std::vector<Bond>& bonds, int32_t i, int32_t j) {
  Bond key;
  key.i = i;
  key.j = j;
  const auto it = std::lower_bound(bonds.begin(), bonds.end(), key, before);
  return it != bonds.end() && it->i == i && it->j == j ? it - bonds.begin() : -1;
}

void update_bonds(const Model& m, State& s, double dt, std::vector<BondEvent>* events) {
  if (m.sprays.empty() && s.bonds.empty()) return;
  const Particles& p = s.particles;
  PairList& L = s.pairs;
  const PeriodicImage image = periodic_image(m);
  auto event = [&](bool formed, const Bond& b, Vec3 point, double force) {
    if (!events) return;
    events->push_back({s.time, formed, p.id[b.i], p.id[b.j], point, drum_angle_of(m, point), force,
                       formed ? b.pair_energy : b.energy, b.age});
  };
  // Existing bonds: broken with their contact, else drying (eq 6.6).
  size_t kept = 0;
  for (size_t k = 0; k < s.bonds.size(); ++k) {
    Bond b = s.bonds[k];
    const int64_t sl = L.find(b.i, b.j);
    if (sl < 0 || !L.open(sl)) {
      const Vec3 d{image.fold(0, p.x[b.j] - p.x[b.i]), image.fold(1, p.y[b.j] - p.y[b.i]),
                   image.fold(2, p.z[b.j] - p.z[b.i])};
      event(false, b, p.position(b.i) + (p.radius[b.i] / (p.radius[b.i] + p.radius[b.j])) * d, b.normal_force);
      continue;
    }
    b.age += dt;
    b.energy = bond_energy(b);
    pull_through_contact(m, p, L, sl, b);
    Vec3 point;
    contact_of(image, p, L, sl, b.i, b.j, point, b.normal_force);
    s.bonds[kept++] = b;
  }
  s.bonds.resize(kept);
  if (m.sprays.empty() || s.wetting.empty()) return;
  // New bonds: open contacts with a wet particle and no bond (thesis decision 13).
  thread_local std::vector<Bond> fresh;
  fresh.clear();
  const std::vector<double>& wet = p.wet_surface_energy;
  const auto spray_of = [&](int32_t i) { return s.wetting.spray[i] >= 0 ? &m.sprays[s.wetting.spray[i]] : nullptr; };
  const auto consider = [&](int32_t i, int32_t j) {
    if (p.fixed(i) || p.fixed(j) || find_bond(s.bonds, i, j) >= 0) return;  // a wall bead holds no binder
    fresh.push_back(make_bond(i, j, wet[i], spray_of(i), wet[j], spray_of(j), s.time));
  };
  for (int32_t i = 0; i < static_cast<int32_t>(p.size()); ++i) {
    if (!(wet[i] > 0.0)) continue;
    for (int64_t sl = L.start[i]; sl < L.start[i + 1]; ++sl)
      if (L.open(sl)) consider(i, L.partner[sl]);
    for (int64_t q = L.reverse_start[i]; q < L.reverse_start[i + 1]; ++q) {
      const int64_t sl = L.reverse_slot[q];
      if (!L.open(sl)) continue;
      const auto owner =
          static_cast<int32_t>(std::upper_bound(L.start.begin(), L.start.end(), sl) - L.start.begin() - 1);
      if (!(wet[owner] > 0.0)) consider(owner, i);  // a wet owner finds it among its own slots
    }
  }
  if (fresh.empty()) return;
  std::sort(fresh.begin(), fresh.end(), before);
  for (Bond& b : fresh) {
    const int64_t sl = L.find(b.i, b.j);
    Vec3 point;
    contact_of(image, p, L, sl, b.i, b.j, point, b.normal_force);
    pull_through_contact(m, p, L, sl, b);
    event(true, b, point, b.normal_force);
  }
  const size_t old = s.bonds.size();
  s.bonds.insert(s.bonds.end(), fresh.begin(), fresh.end());
  std::inplace_merge(s.bonds.begin(), s.bonds.begin() + static_cast<int64_t>(old), s.bonds.end(), before);
}

}  // namespace drumdem
