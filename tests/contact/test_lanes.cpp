// Contacts evaluated together, kLanes at a time, get the same bits as each
// evaluated alone (core/lanes.hpp, contact/pair_force.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "contact/pair_force.hpp"
#include "model/model.hpp"
#include "support/lane_drive.hpp"

namespace drumdem {
namespace {

TEST(Lanes, CubeRootSameBitsAsScalar) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(1e-300, 1.0);
  for (int k = 0; k < 100000; ++k) {
    Lanes x{};
    for (int l = 0; l < kLanes; ++l) x[l] = l % 2 ? std::ldexp(unit(rng), -static_cast<int>(rng() % 600)) : unit(rng);
    const Lanes r = cube_root(x);
    for (int l = 0; l < kLanes; ++l) ASSERT_EQ(r[l], cube_root(x[l])) << x[l];
  }
}

// Many contacts driven through loading, unloading, reloading, sliding and
// reversal by random normal and tangential motion, with two materials:
// groups of them evaluated in lanes match one-at-a-time, every step, bit for bit.
TEST(Lanes, MindlinDeresiewiczGroupsSameBitsAsOneAtATime) {
  const Material glass{"glass", 70e9, 0.25, 2500}, steel{"steel", 210e9, 0.3, 7800};
  test::LaneDrive d;
  d.params = {make_pair_params(glass, glass, laws_of<Thornton1997, MindlinDeresiewicz>, 0.35, 0.1, 1.2e8),
              make_pair_params(glass, steel, laws_of<Hertz, MindlinDeresiewicz>, 0.8, 0.3, 0.0)};
  d.contacts = 64;
  d.fast_slip_speed = 5.0;
  d.first_overlap = [](int c) { return 1e-7 * (1.0 + c % 5); };
  d.walk = [](const PairParams&, double overlap, double u) { return std::max(1e-9, overlap * (1.0 + 0.05 * u)); };
  int slid = 0, reversed = 0;
  test::drive_lanes_against_one_at_a_time(d, 11, [&](int, const ContactHistory& h) {
    slid += h.sliding;
    reversed += h.path == 1;
  });
  // The drive visited sliding and unloading, not only sticking.
  EXPECT_GT(slid, 1000);
  EXPECT_GT(reversed, 1000);
}

}  // namespace
}  // namespace drumdem
