// sim/contact_forces: the contact forces reported for a state are, bit for
// bit, the forces the next step applies (per particle, per contact count,
// on the drum), also when the pair list is stale; reporting changes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "contact/pair_driver.hpp"
#include "sim/contact_forces.hpp"
#include "sim/step.hpp"
#include "support/beds.hpp"
#include "support/scenes.hpp"

namespace drumdem {
namespace {

using test::Bed;

// The report for state s against what one more step applies.
void expect_next_step_forces(const Model& m, const State& s) {
  const ContactForces c = contact_forces(m, s);
  State next = s;
  advance(m, next, 1);
  const Particles& q = next.particles;
  ASSERT_EQ(c.force.size(), q.size());
  for (size_t i = 0; i < q.size(); ++i) {
    // The step leaves its contact sums in the force and torque accumulators.
    EXPECT_EQ(c.force[i].x, q.fx[i]) << "particle " << i;
    EXPECT_EQ(c.force[i].y, q.fy[i]) << "particle " << i;
    EXPECT_EQ(c.force[i].z, q.fz[i]) << "particle " << i;
    EXPECT_EQ(c.torque[i].x, q.tx[i]) << "particle " << i;
    EXPECT_EQ(c.torque[i].y, q.ty[i]) << "particle " << i;
    EXPECT_EQ(c.torque[i].z, q.tz[i]) << "particle " << i;
  }
  const auto touching = static_cast<int64_t>(next.pairs.open_contacts());
  EXPECT_EQ(static_cast<int64_t>(c.pairs.size()), touching);
  Vec3 load;
  double axial = 0.0;
  for (const DrumLoad& l : next.drum_load) {
    load += Vec3{l.fx, l.fy, l.fz};
    axial += l.axial_torque;
  }
  EXPECT_EQ(c.drum_force.x, load.x);
  EXPECT_EQ(c.drum_force.y, load.y);
  EXPECT_EQ(c.drum_axial_torque, axial);
}

TEST(ContactForces, AreTheNextStepsForcesInAPeriodicGas) {
  test::ThreadLimit one(1);
  Bed b = test::periodic_gas();
  advance(b.model, b.state, 1500);
  const ContactForces c = contact_forces(b.model, b.state);
  ASSERT_GT(c.pairs.size(), 10u);
  int floor = 0, crossing = 0;
  for (const WallContact& w : c.walls) floor += w.wall == 0;
  for (const PairContact& p : c.pairs) crossing += p.crosses_box;
  ASSERT_GT(floor, 1);
  ASSERT_GT(crossing, 0);
  expect_next_step_forces(b.model, b.state);
}

TEST(ContactForces, AreTheNextStepsForcesInATurningDrum) {
  test::ThreadLimit one(1);
  Bed b = test::drum_bed();
  advance(b.model, b.state, 3000);
  const ContactForces c = contact_forces(b.model, b.state);
  int drum = 0;
  for (const WallContact& w : c.walls) drum += w.wall == drum_wall_index(b.model);
  ASSERT_GT(drum, 5);
  ASSERT_NE(c.drum_axial_torque, 0.0);
  expect_next_step_forces(b.model, b.state);
}

// JKR adhesion with Thornton's adhesive friction: contacts held beyond
// touching (overlap <= 0) are reported too, with the forces the next step
// applies (the adhesive law runs in lanes in the step, one at a time here).
TEST(ContactForces, AreTheNextStepsForcesWithAdhesion) {
  test::ThreadLimit one(1);
  Bed b = test::drum_bed();
  for (auto [x, y] : {std::pair{0, 0}, std::pair{0, 1}}) {
    PairParams p =
        make_pair_params(b.model.materials[x], b.model.materials[y], laws_of<Jkr, ThorntonAdhesive>, 0.3, 0.1, 0.0);
    p.surface_energy = p.max_surface_energy = 0.5;
    b.model.set_pair(x, y, p);
  }
  adopt(b.model, b.state);
  ContactForces c;
  int held_pairs = 0, held_walls = 0;
  for (int chunk = 0; chunk < 40 && held_pairs == 0; ++chunk) {  // until a pair is held in tension
    advance(b.model, b.state, 250);
    c = contact_forces(b.model, b.state);
    held_pairs = held_walls = 0;
    for (const PairContact& p : c.pairs) held_pairs += p.overlap <= 0.0;
    for (const WallContact& w : c.walls) held_walls += w.overlap <= 0.0;
  }
  std::printf("%zu pair contacts, %d held beyond touching; %zu wall contacts, %d held\n", c.pairs.size(), held_pairs,
              c.walls.size(), held_walls);
  ASSERT_GT(held_pairs, 0);
  expect_next_step_forces(b.model, b.state);
}

// Two lane kernels in one bed (every other particle of a second material,
// its pairs with the first on the no-slip spring, the others on
// Mindlin-Deresiewicz): the step sums a batch's contacts lane by lane and
// evaluates a batch before a contact of the other kernel, so every
// particle's sums keep slot order, within and between force blocks, and
// the report (one contact at a time) agrees bit for bit.
TEST(ContactForces, AreTheNextStepsForcesWithLawsInAndOutOfTheLanes) {
  test::ThreadLimit one(1);
  Bed b = test::periodic_gas();
  Model& m = b.model;
  const Material soft = m.materials[0], other{"soft-glass-b", 1.2e7, 0.3, 2500};
  m.materials = {soft, other};
  const double damping = damping_ratio_from_restitution(0.8);
  m.set_pair(0, 0, make_pair_params(soft, soft, laws_of<Hertz, MindlinDeresiewicz>, 0.5, damping, 0.0));
  m.set_pair(1, 1, make_pair_params(other, other, laws_of<Hertz, MindlinDeresiewicz>, 0.5, damping, 0.0));
  m.set_pair(0, 1, make_pair_params(soft, other, laws_of<Hertz, MindlinNoSlip>, 0.4, damping, 0.0));
  for (size_t i = 1; i < b.state.particles.size(); i += 2) b.state.particles.material[i] = 1;
  adopt(m, b.state);
  advance(m, b.state, 1500);
  const PairList& L = b.state.pairs;
  ASSERT_GT(L.force_block, 1);
  ASSERT_GT(L.reverse_start.back(), 0);  // some pairs between blocks
  int mixed = 0;
  for (const PairContact& c : contact_forces(m, b.state).pairs)
    mixed += b.state.particles.material[c.i] != b.state.particles.material[c.j];
  ASSERT_GT(mixed, 5);
  expect_next_step_forces(m, b.state);
}

// The pair loop finds the slots that touch a few dozen at a time ahead of
// their laws (contact/pair_driver.hpp): an owner whose slots span several
// such runs, among owners with few, gets every contact, in slot order.
TEST(ContactForces, AreTheNextStepsForcesOfAParticleWithManySlots) {
  test::ThreadLimit one(1);
  Bed b = test::boulder_in_grains();
  advance(b.model, b.state, 5);
  const PairList& L = b.state.pairs;
  int64_t most = 0;
  for (size_t i = 0; i + 1 < L.start.size(); ++i) most = std::max(most, L.start[i + 1] - L.start[i]);
  ASSERT_GT(most, 2 * PairLoop::kAhead);
  ASSERT_GT(contact_forces(b.model, b.state).pairs.size(), 250u);
  expect_next_step_forces(b.model, b.state);
}

// The pair loop's paths (slots found ahead of their laws, with their
// partners' values fetched ahead or not, or as it comes to them) give the
// same bits, whichever the automatic choice would take: a periodic gas, a
// 2D drum bed with Thornton's laws, the boulder.
void expect_pair_paths_agree(Bed b, int64_t steps, Model::PairPath ahead) {
  test::ThreadLimit two(2);
  Bed direct = b;
  b.model.pair_path = ahead;
  direct.model.pair_path = Model::PairPath::direct;
  advance(b.model, b.state, steps);
  advance(direct.model, direct.state, steps);
  const Particles &p = b.state.particles, &q = direct.state.particles;
  ASSERT_EQ(p.size(), q.size());
  const auto same = [](Vec3 a, Vec3 c) { return a.x == c.x && a.y == c.y && a.z == c.z; };
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_TRUE(same(p.position(i), q.position(i))) << "particle " << i;
    EXPECT_TRUE(same(p.velocity(i), q.velocity(i))) << "particle " << i;
    EXPECT_TRUE(same(p.spin(i), q.spin(i))) << "particle " << i;
    EXPECT_TRUE(same(p.force(i), q.force(i)) && same(p.torque(i), q.torque(i))) << "particle " << i;
  }
  EXPECT_EQ(b.state.pairs.open_contacts(), direct.state.pairs.open_contacts());
  EXPECT_GT(b.state.pairs.open_contacts(), 20u);
}
TEST(PairPath, LookingAheadOrNotGivesTheSameBits) {
  for (Model::PairPath ahead : {Model::PairPath::look_ahead, Model::PairPath::look_ahead_fetching}) {
    expect_pair_paths_agree(test::periodic_gas(), 1500, ahead);
    expect_pair_paths_agree(test::drum_bed(), 3000, ahead);
    expect_pair_paths_agree(test::boulder_in_grains(), 5, ahead);
  }
}

// The automatic choice: ahead where a quarter or more of the slots are
// apart.
TEST(PairPath, LooksAheadWhereAQuarterOfTheSlotsAreApart) {
  PairList L;
  L.contact = {1, 2, 3, 0};  // a quarter apart
  L.partner.assign(4, 0);
  EXPECT_TRUE(look_ahead_pays(L));
  L.contact = {1, 2, 3, 4, 0};  // a fifth
  L.partner.assign(5, 0);
  EXPECT_FALSE(look_ahead_pays(L));
}

// The partners fetched ahead where an owner's farthest partner lies, on
// average, more than kPartnerReachInCache particles on: owners 0, 1 and 3
// (2 has no slots) reach 5, 1 and r - 3 on.
TEST(PairPath, FetchesThePartnersWhereTheyReachFar) {
  PairList L;
  const auto owners_reach = [&](int32_t r) {
    L.start = {0, 2, 3, 3, 5, 5};
    L.partner = {1, 5, 2, 4, r};
    return mean_partner_reach(L);
  };
  EXPECT_EQ(owners_reach(9), (5 + 1 + 6) / 3);
  const auto far = static_cast<int32_t>(3 * kPartnerReachInCache - 3);
  EXPECT_EQ(owners_reach(far), kPartnerReachInCache);  // (5 + 1 + 3 kPartnerReachInCache - 6) / 3: not beyond
  EXPECT_FALSE(partners_out_of_cache(L));
  EXPECT_EQ(owners_reach(far + 9), kPartnerReachInCache + 3);
  EXPECT_TRUE(partners_out_of_cache(L));
  L = PairList{};
  EXPECT_EQ(mean_partner_reach(L), 0);  // no particles
}

TEST(ContactForces, AreTheNextStepsForcesInADrumWithEndCaps) {
  test::ThreadLimit one(1);
  Bed b = test::drum_bed(3.0, 7, true);
  advance(b.model, b.state, 3000);
  const ContactForces c = contact_forces(b.model, b.state);
  int caps = 0;
  for (const WallContact& w : c.walls) caps += w.wall > drum_wall_index(b.model);
  ASSERT_GT(caps, 5);
  expect_next_step_forces(b.model, b.state);
}

// A prism drum with leaning lifters: facets, lifters and their loads.
TEST(ContactForces, AreTheNextStepsForcesInAPrismWithLifters) {
  test::ThreadLimit one(1);
  Lifters lifters;
  lifters.count = 3;
  lifters.height = 0.004;
  lifters.width = 0.002;
  lifters.angle = -0.3;
  Bed b = test::shaped_drum_bed(7, lifters);
  advance(b.model, b.state, 6000);
  const ContactForces c = contact_forces(b.model, b.state);
  int wall = 0, lifter = 0;
  for (const WallContact& w : c.walls) {
    wall += w.wall == drum_wall_index(b.model);
    lifter += w.wall == drum_wall_index(b.model) + 3;
  }
  ASSERT_GT(wall, 5);
  ASSERT_GT(lifter, 0);
  expect_next_step_forces(b.model, b.state);
}

// Rolling resistance on every pair (particles, floor, drum wall and caps):
// the step evaluates Mindlin-Deresiewicz contacts in lanes and the report
// one contact at a time, and their rolling torques agree bit for bit.
void resist_rolling(Model& m, LawId law) {
  for (PairParams& p : m.pair_params) {
    p.laws.rolling = law;
    p.rolling_friction = 0.1;
    p.rolling_viscosity = 0.5;
    p.rolling_stiffness = 2.25;
    p.rolling_damping = 0.3;
  }
}

TEST(ContactForces, AreTheNextStepsForcesWithRollingResistance) {
  test::ThreadLimit one(1);
  for (LawId law : {law_id<ConstantTorqueRolling>, law_id<ViscousRolling>, law_id<EpsdRolling>}) {
    Bed b = test::drum_bed(3.0, 7, true);
    resist_rolling(b.model, law);
    advance(b.model, b.state, 3000);
    expect_next_step_forces(b.model, b.state);
    Bed g = test::periodic_gas();
    resist_rolling(g.model, law);
    advance(g.model, g.state, 1500);
    expect_next_step_forces(g.model, g.state);
  }
}

TEST(ContactForces, AreTheNextStepsForcesWhenTheListIsStale) {
  test::ThreadLimit one(1);
  Bed b = test::periodic_gas();
  advance(b.model, b.state, 100);
  int found = 0;
  for (int k = 0; k < 5000 && found < 3; ++k) {
    advance(b.model, b.state, 1);
    if (!b.state.pair_list_stale) continue;
    ++found;
    expect_next_step_forces(b.model, b.state);
  }
  ASSERT_EQ(found, 3);
}

TEST(ContactForces, OnePairOneWallAndOneParticleAgreeWithTheFullReport) {
  Bed b = test::drum_bed();
  advance(b.model, b.state, 2000);
  const ContactEvaluator at(b.model, b.state);
  const ContactForces c = at.all();
  for (const PairContact& p : c.pairs) {
    const PairContact q = at.pair(p.j, p.i);  // reversed: seen from j
    EXPECT_EQ(q.normal_force, p.normal_force);
    EXPECT_EQ(q.tangential.x, -p.tangential.x);
    EXPECT_EQ(q.normal.y, -p.normal.y);
    EXPECT_EQ(q.overlap, p.overlap);
  }
  for (const WallContact& w : c.walls) {
    const WallContact q = at.wall(w.particle, w.wall);
    EXPECT_EQ(q.normal_force, w.normal_force);
    EXPECT_EQ(q.tangential.y, w.tangential.y);
  }
  for (int32_t i = 0; i < static_cast<int32_t>(b.state.particles.size()); ++i) {
    Vec3 f, m;
    at.particle(i, f, m);
    EXPECT_EQ(f.x, c.force[i].x);
    EXPECT_EQ(f.y, c.force[i].y);
    EXPECT_EQ(m.z, c.torque[i].z);
  }
}

TEST(ContactForces, ReportingChangesNothing) {
  Bed b = test::drum_bed();
  advance(b.model, b.state, 1000);
  State copy = b.state;
  (void)contact_forces(b.model, b.state);
  advance(b.model, b.state, 50);
  advance(b.model, copy, 50);
  for (size_t i = 0; i < copy.particles.size(); ++i) {
    EXPECT_EQ(copy.particles.x[i], b.state.particles.x[i]);
    EXPECT_EQ(copy.particles.wz[i], b.state.particles.wz[i]);
  }
}

}  // namespace
}  // namespace drumdem
