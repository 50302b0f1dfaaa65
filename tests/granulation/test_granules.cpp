// Granules from bonded pairs (union-find, periodic aware), counted and sized
// exactly on built clusters; bonds drying by eq 6.6; an event log of a
// built break naming the pair and the place.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "granulation/bonds.hpp"
#include "granulation/granules.hpp"
#include "granulation/wetting.hpp"
#include "support/scenes.hpp"

namespace drumdem {
namespace {

using Pairs = std::vector<std::pair<int32_t, int32_t>>;
constexpr double r = 1e-4, rho = 2500.0;

Particles row(int n, double spacing, Vec3 start = {}) {
  Particles p;
  for (int k = 0; k < n; ++k) p.add(start + Vec3{k * spacing, 0.0, 0.0}, {}, {}, r, rho, 0);
  return p;
}

TEST(Granules, ChainIsOneGranule) {
  const Particles p = row(5, 2 * r);
  const Model m;
  const auto g = find_granules(p, Pairs{{0, 1}, {1, 2}, {2, 3}, {3, 4}}, m);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].size(), 5u);
  EXPECT_EQ(g[0].members, (std::vector<int32_t>{0, 1, 2, 3, 4}));
  EXPECT_DOUBLE_EQ(g[0].mass, 5 * test::sphere_mass(r, rho));
  EXPECT_NEAR(g[0].diameter, std::cbrt(5.0) * 2 * r, 1e-18);
  EXPECT_NEAR(g[0].centroid.x, 4 * r, 1e-18);
}

TEST(Granules, RingCountsEachMemberOnce) {
  Particles p;
  const int n = 6;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    p.add({2 * r * std::cos(a), 2 * r * std::sin(a), 0.0}, {}, {}, r, rho, 0);
  }
  Pairs ring;
  for (int k = 0; k < n; ++k) ring.emplace_back(k, (k + 1) % n);
  const auto g = find_granules(p, ring, Model{});
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].size(), 6u);
  EXPECT_NEAR(g[0].centroid.x, 0.0, 1e-18);
  EXPECT_NEAR(g[0].centroid.y, 0.0, 1e-18);
}

TEST(Granules, TouchingGranulesWithoutABondStayTwo) {
  // 0-1-2 and 3-4 touch (2 and 3 are in contact) but 2-3 has no bond; 5 is alone.
  const Particles p = row(6, 2 * r);
  const auto g = find_granules(p, Pairs{{0, 1}, {1, 2}, {3, 4}}, Model{});
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].size(), 3u);
  EXPECT_EQ(g[1].size(), 2u);
  EXPECT_EQ(g[1].members, (std::vector<int32_t>{3, 4}));
  const std::string csv = granules_csv_row(0.5, g, p);
  // time, granules 2, largest 3, mean 2.5, granulated mass 5/6; then n_2 = 1, n_3 = 1.
  EXPECT_EQ(csv.rfind("5.000000000e-01,2,3,2.500000,8.333333333e-01,", 0), 0u) << csv;
  EXPECT_NE(csv.find(",1,3.333333333e-01,1,5.000000000e-01,"), std::string::npos) << csv;
}

TEST(Granules, AcrossThePeriodicBoundaryIsOneGranuleInTheBox) {
  Model m;
  m.domain.periodic = {false, false, true};
  m.domain.lower = {0, 0, 0};
  m.domain.upper = {1, 1, 1e-3};
  Particles p;
  p.add({0.0, 0.0, 0.5 * r}, {}, {}, r, rho, 0);         // just above z = 0
  p.add({0.0, 0.0, 1e-3 - 1.5 * r}, {}, {}, r, rho, 0);  // just below z = L: 2r away through the boundary
  p.add({0.0, 0.0, 1e-3 - 3.5 * r}, {}, {}, r, rho, 0);  // and one more below
  p.add({0.0, 0.0, 0.5e-3}, {}, {}, r, rho, 0);          // far from them, alone
  const auto g = find_granules(p, Pairs{{0, 1}, {1, 2}}, m);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].size(), 3u);
  EXPECT_NEAR(g[0].diameter, std::cbrt(3.0) * 2 * r, 1e-18);
  // Unwrapped: z = L + 0.5 r, L - 1.5 r, L - 3.5 r: mean L - 1.5 r, in the box.
  EXPECT_NEAR(g[0].centroid.z, 1e-3 - 1.5 * r, 1e-15);
}

TEST(Bonds, EnergyDriesByEq66) {
  Spray sp;
  sp.max_energy = 1.0;
  sp.dry_out_factor = 5.0;
  sp.max_dry_time = 0.157;
  sp.bond_drying_time = 0.05;
  // One wet particle (0.4 J/m^2) and a dry one: gamma_pair 0.2, t_db = 0.2 / 1 x 0.157 (eq 6.5).
  Bond b = make_bond(3, 1, 0.4, &sp, 0.0, nullptr, 0.0);
  EXPECT_EQ(b.i, 1);
  EXPECT_EQ(b.j, 3);
  EXPECT_DOUBLE_EQ(b.pair_energy, 0.2);
  EXPECT_DOUBLE_EQ(b.dry_time, 0.2 * 0.157);
  EXPECT_EQ(b.dry_out_factor, 5.0);
  EXPECT_EQ(b.time_scale, 0.05);
  const double dt = 1e-4;
  for (int k = 1; k <= 400; ++k) {
    b.age += dt;
    b.energy = bond_energy(b);
    const double t = k * dt;
    const double expected = t < 0.2 * 0.157 ? 0.2 * (1.0 + 4.0 * (1.0 - std::exp(-t / 0.05))) : 0.2 * 5.0;
    if (std::fabs(t - 0.2 * 0.157) < 1e-9) continue;
    EXPECT_NEAR(b.energy, expected, 1e-12 * expected) << k;
  }
  EXPECT_DOUBLE_EQ(b.energy, 1.0);
}

// Two spheres pressed together in a small model; the contact is open, a bond
// is made on it; then they are pulled apart and the bond's break is logged.
TEST(Bonds, BuiltBreakIsLoggedWithPairAndPlace) {
  Model m = test::uniform_model({test::glass()}, {law_id<Hertz>, law_id<MindlinDeresiewicz>}, 0.3, 0.0, 0.0);
  m.time_step = 1e-9;
  m.skin = 2e-5;
  m.drum = Drum{};
  m.drum->radius = 0.05;
  m.drum->centre_x = 0.001;
  m.drum->centre_y = 0.0;
  State s;
  s.particles.add({0.0, 0.0, 0.0}, {}, {}, r, rho, 0);
  s.particles.add({0.0, 2 * r - 1e-7, 0.0}, {}, {}, r, rho, 0);
  s.particles.add({0.01, 0.0, 0.0}, {}, {}, r, rho, 0);
  s.particles.id = {10, 11, 12};
  prepare(m, s);
  advance(m, s, 1);
  ASSERT_TRUE(s.pairs.open(s.pairs.find(0, 1)));
  s.bonds.push_back(make_bond(0, 1, 0.5, nullptr, 0.5, nullptr, s.time));
  std::vector<BondEvent> events;
  update_bonds(m, s, m.time_step, &events);
  ASSERT_EQ(s.bonds.size(), 1u);
  EXPECT_TRUE(events.empty());
  const double held = s.bonds[0].normal_force;
  EXPECT_GT(held, 0.0);      // pressed: repulsive
  s.particles.vy[1] = 10.0;  // pulled apart: the contact opens at the next steps
  for (int k = 0; k < 50 && events.empty(); ++k) {
    advance(m, s, 1);
    update_bonds(m, s, m.time_step, &events);
  }
  ASSERT_EQ(events.size(), 1u);
  const BondEvent& e = events[0];
  EXPECT_FALSE(e.formed);
  EXPECT_EQ(e.i, 10);
  EXPECT_EQ(e.j, 11);
  EXPECT_NEAR(e.position.x, 0.0, 1e-12);
  EXPECT_NEAR(e.position.y, r, 2e-7);  // the contact point, midway for equal spheres
  // Angular position about the drum axis at (1 mm, 0): atan2(r, -1 mm).
  EXPECT_NEAR(e.angle, std::atan2(e.position.y, e.position.x - 0.001) * 180.0 / std::numbers::pi, 1e-9);
  EXPECT_GT(e.angle, 174.0);
  EXPECT_TRUE(s.bonds.empty());
}

}  // namespace
}  // namespace drumdem
