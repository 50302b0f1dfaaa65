// Contacts evaluated together, kLanes at a time, get the same bits as each
// evaluated alone (core/lanes.hpp, contact/pair_force.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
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

// 64 contacts of two material pairs, glass-glass (normal law glass_normal,
// p_y 1.2e8 Pa where it yields) and glass-steel (Hertz), with `tangential`,
// slipping at up to 5 m/s, their overlaps walking by up to 5 % a step.
template <class Tangential, class GlassNormal>
test::LaneDrive two_pair_drive() {
  const Material glass{"glass", 70e9, 0.25, 2500}, steel{"steel", 210e9, 0.3, 7800};
  test::LaneDrive d;
  d.params = {make_pair_params(glass, glass, laws_of<GlassNormal, Tangential>, 0.35, 0.1, 1.2e8),
              make_pair_params(glass, steel, laws_of<Hertz, Tangential>, 0.8, 0.3, 0.0)};
  d.contacts = 64;
  d.fast_slip_speed = 5.0;
  d.first_overlap = [](int c) { return 1e-7 * (1.0 + c % 5); };
  d.walk = [](const PairParams&, double overlap, double u) { return std::max(1e-9, overlap * (1.0 + 0.05 * u)); };
  return d;
}

// Many contacts driven through loading, unloading, reloading, sliding and
// reversal by random normal and tangential motion, with two materials:
// groups of them evaluated in lanes match one-at-a-time, every step, bit for bit.
TEST(Lanes, MindlinDeresiewiczGroupsSameBitsAsOneAtATime) {
  const test::LaneDrive d = two_pair_drive<MindlinDeresiewicz, Thornton1997>();
  int slid = 0, reversed = 0;
  test::drive_lanes_against_one_at_a_time(d, 11, [&](int, const ContactHistory& h) {
    slid += h.sliding;
    reversed += h.path == 1;
  });
  // The drive visited sliding and unloading, not only sticking.
  EXPECT_GT(slid, 1000);
  EXPECT_GT(reversed, 1000);
}

// The no-slip spring (Hertz with it: LAMMPS's and EDEM's Hertz-Mindlin) in
// the same lanes, two materials, stuck and sliding contacts: the same bits in
// lanes, one lane at a time and through the one-contact form.
TEST(Lanes, NoSlipGroupsSameBitsAsOneAtATime) {
  const test::LaneDrive d = two_pair_drive<MindlinNoSlip, Hertz>();
  ASSERT_EQ(lane_kernel_of(d.params[0]), LaneKernel::no_slip);
  int slid = 0, stuck = 0;
  test::drive_lanes_against_one_at_a_time(d, 13, [&](int, const ContactHistory& h) {
    (h.sliding ? slid : stuck) += 1;
    ASSERT_EQ(h.path, 0);  // the no-slip kernel leaves Mindlin-Deresiewicz's bookkeeping alone
    ASSERT_EQ(h.direction[0], 0.0);
  });
  // The drive visited sliding and sticking contacts.
  EXPECT_GT(slid, 1000);
  EXPECT_GT(stuck, 1000);
}

// Rolling resistance in the same lanes: contacts of all four rolling laws
// (none, constant torque, viscous, EPSD) mixed in each batch, spun back and
// forth so that EPSD springs load, reverse and reach their cap: every lane's
// torque and history equal, bit for bit, the lane evaluated alone and the
// one-contact form that walls, drum and the reports use (contact_force_of).
TEST(Lanes, RollingResistanceGroupsSameBitsAsOneAtATime) {
  const Material glass{"glass", 70e9, 0.25, 2500};
  PairParams params[4];
  const LawId laws[4] = {law_id<NoRolling>, law_id<ConstantTorqueRolling>, law_id<ViscousRolling>, law_id<EpsdRolling>};
  for (int l = 0; l < 4; ++l) {
    params[l] = make_pair_params(glass, glass, laws_of<Hertz, MindlinDeresiewicz>, 0.35, 0.1, 0.0);
    params[l].laws.rolling = laws[l];
    params[l].rolling_friction = 0.1;
    params[l].rolling_viscosity = 0.5;
    params[l].rolling_stiffness = 2.25;
    params[l].rolling_damping = l == 3 ? 0.3 : 0.0;
  }
  constexpr int kContacts = 64;
  static_assert(kContacts % kLanes == 0);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> sym(-1.0, 1.0);
  ContactHistory paired[kContacts], alone[kContacts], single[kContacts];
  double overlap[kContacts];
  for (int c = 0; c < kContacts; ++c) overlap[c] = 1e-7 * (1.0 + c % 3);
  const double dt = 1e-7, radius = 1e-3, mass = 1e-5, inertia = 0.4 * mass * radius * radius;
  int capped = 0, elastic = 0, rolling_lanes = 0;
  for (int step = 0; step < 2000; ++step) {
    MdBatch batches[kContacts / kLanes], copies[kContacts / kLanes];
    PairOutput out_paired[kContacts], out_alone[kContacts];
    Vec3 single_torque[kContacts];
    for (int c = 0; c < kContacts; ++c) {
      overlap[c] = std::max(1e-9, overlap[c] * (1.0 + 0.05 * sym(rng)));
      const double tilt = 0.01 * sym(rng);
      ContactGeometry g;
      g.normal = {tilt, std::sqrt(1.0 - tilt * tilt), 0.0};
      g.overlap = overlap[c];
      g.relative_velocity = {0.01 * sym(rng), 0.0, 0.01 * sym(rng)};
      g.effective_radius = radius;
      g.effective_mass = mass;
      // Spins from creeping to fast, reversing now and then.
      const double spin = (c % 5 == 0 ? 50.0 : 0.5) * (std::sin(1e-2 * step + c) + 0.3 * sym(rng));
      g.relative_spin = {spin, 0.1 * spin * sym(rng), 0.2 * spin};
      g.rolling_inertia = 0.5 * (inertia + mass * radius * radius);
      // The rolling law of contact c changes from one step to the next in
      // lanes that do not keep a spring, so every mix of laws meets in a batch.
      const int law = (c % 4 == 3) ? 3 : static_cast<int>((c + step) % 3);
      const PairParams& p = params[law];
      const NormalStep a = Hertz::step(p, g, alone[c]);
      const NormalStep b = Hertz::step(p, g, paired[c]);
      const NormalStep d = Hertz::step(p, g, single[c]);
      batches[c / kLanes].add(p, paired[c], out_paired[c], g.normal, g.relative_velocity, g.effective_mass, b);
      copies[c / kLanes].add(p, alone[c], out_alone[c], g.normal, g.relative_velocity, g.effective_mass, a);
      if (p.laws.rolling != 0) {
        batches[c / kLanes].add_rolling(p, g, paired[c]);
        copies[c / kLanes].add_rolling(p, g, alone[c]);
        single_torque[c] = rolling_torque(p, g, d, dt, single[c]);
        ++rolling_lanes;
      }
    }
    for (int g = 0; g < kContacts / kLanes; ++g) {
      md_contact_batch(batches[g], dt);
      rolling_contact_batch(batches[g], dt);
      for (int l = 0; l < kLanes; ++l) {
        const int c = g * kLanes + l;
        md_contact_lane(copies[g], l, dt);
        rolling_contact_lane(copies[g], l, dt);
        ASSERT_EQ(std::memcmp(&out_paired[c], &out_alone[c], sizeof(PairOutput)), 0)
            << "contact " << c << " step " << step;
        ASSERT_TRUE(test::same_bits(paired[c], alone[c])) << "contact " << c << " step " << step;
        ASSERT_EQ(std::memcmp(paired[c].rolling, single[c].rolling, sizeof paired[c].rolling), 0) << "contact " << c;
        const Vec3 m = out_paired[c].rolling;
        if ((c % 4 == 3) || (c + step) % 3 != 0) {
          ASSERT_EQ(std::memcmp(&m, &single_torque[c], sizeof m), 0) << "contact " << c << " step " << step;
        } else {
          ASSERT_EQ(m.x, 0.0);  // no rolling law: the lane leaves its output alone
        }
      }
    }
    for (int c = 3; c < kContacts; c += 4) {  // EPSD: at the cap mu_r R* N, or below it
      const double cap = 0.1 * radius * alone[c].normal_force;
      const double spring =
          std::sqrt(alone[c].rolling[0] * alone[c].rolling[0] + alone[c].rolling[1] * alone[c].rolling[1] +
                    alone[c].rolling[2] * alone[c].rolling[2]);
      ASSERT_LE(spring, cap * (1.0 + 1e-12));
      (spring > cap * (1.0 - 1e-12) ? capped : elastic) += 1;
    }
  }
  // The drive visited plastic and elastic rolling of the EPSD springs.
  EXPECT_GT(capped, 200);
  EXPECT_GT(elastic, 1000);
  EXPECT_GT(rolling_lanes, 2000 * kContacts / 2);
}

}  // namespace
}  // namespace drumdem
