// Bonds that pull (thesis 6.2.3, eq 6.6; A.2.2): a granulation bond's
// energy is its JKR contact's surface energy. Two bonded spheres pulled
// apart: pull-off 3 pi gamma_b R* and separation at the JKR negative overlap
// of gamma_b, listed beyond the skin until then; the contact's energy
// following eq 6.6 as the bond dries; a broken bond leaving the dry law; a
// bonded wet bed through a checkpoint in lockstep, bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>

#include "granulation/bonds.hpp"
#include "granulation/granulation.hpp"
#include "granulation/wetting.hpp"
#include "io/checkpoint.hpp"
#include "sim/step.hpp"
#include "support/jkr_closed_form.hpp"
#include "support/scenario_texts.hpp"
#include "support/scenes.hpp"

namespace drumdem::test {
namespace {

constexpr double kRadius = 1e-3;  // m
constexpr double kGamma = 0.5;    // J/m^2: the bond's energy
constexpr double kStep = 1e-7;    // s

// Two soft spheres (adhesion strong against stiffness) on the axis y, with
// JKR (dry: no adhesion) and Thornton's adhesive friction, no dashpot; a
// spray far away supplies the bond parameters. Particle 0 carries wet
// energy 2 gamma_b, particle 1 none: gamma_pair = gamma_b (thesis decision 13).
struct BondedPair {
  Model m;
  State st;
  JkrClosedForm cf;
  explicit BondedPair(double dry_out_factor = 1.0, double bond_time = 1.0, double max_dry_time = 1.0) {
    const Material soft{"soft", 1e8, 0.3, 1500};
    m = uniform_model({soft}, laws_of<Jkr, ThorntonAdhesive, NoDashpot>, 0.35, 0.0, 0.0);
    Spray sp;
    sp.source = {0.0, 1.0, 0.0};
    sp.height = 1e-3;
    sp.cone_angle = 0.1;
    sp.max_energy = 2 * kGamma;
    sp.dry_out_factor = dry_out_factor;
    sp.bond_drying_time = bond_time;
    sp.max_dry_time = max_dry_time;
    m.sprays = {sp};
    // What the scenario builder does for a pair a spray bonds (scenario/spray_sections.cpp).
    PairParams p = m.pair(0, 0);
    p.max_surface_energy = max_bond_energy(m.sprays);
    m.set_pair(0, 0, p);
    m.skin = 1e-9;  // far below the separation distance: the list must reach by the bond's reach
    m.time_step = kStep;
    cf = {m.pair(0, 0).effective_modulus, kRadius / 2, kGamma};
    st.particles.add({0, 0, 0}, {}, {}, kRadius, soft.density, 0);
    st.particles.add({0, 2 * kRadius, 0}, {}, {}, kRadius, soft.density, 0);
    prepare(m, st);
    prepare_wetting(m, st);
    st.particles.wet_surface_energy[0] = 2 * kGamma;
    st.wetting.spray[0] = 0;
  }
  // One step with the spheres held at `overlap` (at rest), then the bonds.
  void step_at(double overlap, std::vector<BondEvent>* events = nullptr) {
    Particles& p = st.particles;
    p.y[0] = 0;
    p.y[1] = 2 * kRadius - overlap;
    p.vy[0] = p.vy[1] = 0;
    advance(m, st, 1);
    update_bonds(m, st, kStep, events);
  }
  bool open() const { return st.pairs.slots() > 0 && st.pairs.open(0); }
  double contact_energy() const { return st.pairs.history_of(0).surface_energy; }
  double force() const { return st.particles.fy[1]; }  // on sphere 1, +y: repulsion
};

// Pulled apart slowly from touching: the bonded contact follows the JKR curve
// of gamma_b, the largest tension is 3 pi gamma_b R*, it separates at the
// JKR overlap of gamma_b (listed all the way, far beyond the skin), and the
// bond goes with it.
TEST(BondsPull, BondedPairPullsOffAndSeparatesAtTheJkrOverlap) {
  ThreadLimit one_thread(1);
  BondedPair b;
  const double df = b.cf.separation_overlap(), fc = b.cf.pull_off();
  ASSERT_GT(std::fabs(df), 100 * b.m.skin);
  std::vector<BondEvent> events;
  const double start = 0.2 * std::fabs(df);
  b.step_at(start, &events);
  ASSERT_EQ(b.st.bonds.size(), 1u);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_TRUE(events[0].formed);
  EXPECT_EQ(b.st.bonds[0].pair_energy, kGamma);
  EXPECT_EQ(b.contact_energy(), kGamma);  // written into the contact at formation
  const int n = 4000;
  double min_force = 0, last_held = 1, worst = 0;
  int beyond_skin = 0;
  for (int k = 1; k <= n; ++k) {
    const double overlap = start + (1.5 * df - start) * k / n;
    b.step_at(overlap, &events);
    if (!b.open()) break;
    last_held = overlap;
    beyond_skin += overlap < -b.m.skin;
    const double expected = b.cf.force(overlap);
    worst = std::max(worst, std::fabs(b.force() - expected) / fc);
    min_force = std::min(min_force, b.force());
  }
  std::printf(
      "bond gamma %.3g J/m^2: pull-off %.6e N (3 pi gamma R* %.6e), separates after %.6e m (JKR %.6e), "
      "curve within %.2e N_c\n",
      kGamma, -min_force, fc, last_held, df, worst);
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(relative_error(-min_force, fc), 0.01);
  EXPECT_LT(relative_error(last_held, df), 0.01);
  EXPECT_GT(beyond_skin, 1000);  // listed and open far beyond the skin
  EXPECT_TRUE(b.st.bonds.empty());
  ASSERT_EQ(events.size(), 2u);
  EXPECT_FALSE(events[1].formed);
  EXPECT_EQ(events[1].i, 0);
  EXPECT_EQ(events[1].j, 1);
  EXPECT_LT(events[1].normal_force, -0.5 * fc);  // it broke in tension, near the separation force -5/9 N_c
}

// A bond that broke leaves the pair's dry law: the particles, dry now,
// touch again with the Hertz force (JKR at gamma = 0) and let go at touching.
TEST(BondsPull, BrokenBondLeavesThePairsDryLaw) {
  ThreadLimit one_thread(1);
  BondedPair b;
  const double df = b.cf.separation_overlap();
  b.step_at(0.2 * std::fabs(df));
  ASSERT_EQ(b.st.bonds.size(), 1u);
  b.step_at(1.01 * df);
  ASSERT_FALSE(b.open());
  ASSERT_TRUE(b.st.bonds.empty());
  b.st.particles.wet_surface_energy[0] = 0.0;  // dried meanwhile: no new bond
  b.st.wetting.spray[0] = -1;
  const double overlap = 0.2 * std::fabs(df);
  b.step_at(overlap);
  ASSERT_TRUE(b.open());
  EXPECT_TRUE(b.st.bonds.empty());
  EXPECT_EQ(b.contact_energy(), 0.0);
  EXPECT_LT(relative_error(b.force(), hertz_force(b.cf.e_star, b.cf.r_star, overlap)), 1e-12);
  b.step_at(-1e-3 * std::fabs(df));
  EXPECT_FALSE(b.open());  // no adhesion: it separates at touching
}

// A bond drying by eq 6.6 carries its energy into its contact at every step:
// gamma_d = gamma_pair [1 + (d_fac - 1)(1 - exp(-t_b / tau))] until t_db,
// gamma_pair d_fac after; the force at the next step is the JKR force of
// that energy at the same overlap.
TEST(BondsPull, ContactEnergyFollowsEq66AsTheBondDries) {
  ThreadLimit one_thread(1);
  const double d_fac = 5.0, tau = 2e-5;
  const double max_dry_time = 2.00005e-4;  // t_db = (2 gamma_b / gamma_wmax) t_dmax / 2 = 1.000025e-4 s (eq 6.5)
  BondedPair b(d_fac, tau, max_dry_time);
  const double overlap = 0.2 * std::fabs(b.cf.separation_overlap());
  b.step_at(overlap);
  ASSERT_EQ(b.st.bonds.size(), 1u);
  EXPECT_EQ(b.st.bonds[0].dry_time, 1.000025e-4);
  double worst = 0, worst_force = 0;
  for (int k = 1; k <= 1500; ++k) {
    const double before = b.contact_energy();
    b.step_at(overlap);
    ASSERT_TRUE(b.open());
    if (k % 100 == 1) {  // this step's force is the JKR force of the energy written after the last
      const JkrClosedForm at{b.cf.e_star, b.cf.r_star, before};
      worst_force = std::max(worst_force, relative_error(b.force(), at.force(overlap)));
    }
    const double age = k * kStep;
    const double expected =
        age < 1.000025e-4 ? kGamma * (1 + (d_fac - 1) * (1 - std::exp(-age / tau))) : kGamma * d_fac;
    worst = std::max(worst, relative_error(b.contact_energy(), expected));
  }
  std::printf("contact energy within %.2e of eq 6.6, force within %.2e of JKR at that energy\n", worst, worst_force);
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(worst_force, 1e-6);
  EXPECT_EQ(b.contact_energy(), kGamma * d_fac);
}

// The builder gives every pair a spray bonds the reach of the strongest
// bond (max_bond_energy: 2 gamma_wmax d_fac) and leaves the walls' pairs.
TEST(BondsPull, ScenarioRaisesTheBondedPairsReach) {
  const Scenario sc = parse_scenario(wet_capped_drum(), "wet.toml");
  const Model& m = sc.model();
  const int glass = m.material_index("glass"), steel = m.material_index("steel");
  EXPECT_EQ(m.pair(glass, glass).max_surface_energy, 2 * 1.0 * 5.0);
  EXPECT_EQ(m.pair(glass, glass).surface_energy, 0.0);
  EXPECT_EQ(m.pair(glass, steel).max_surface_energy, 0.0);
  for (const StageSpec& st : sc.stages) EXPECT_EQ(st.model.pair(glass, glass).max_surface_energy, 10.0);
  EXPECT_GT(beyond_contact_reach(m, 5e-4), 0.0);
}

// A spray over particles whose contact is not JKR is refused at that
// [[contact]] (a bond could not pull).
TEST(BondsPull, SprayNeedsAJkrContact) {
  const std::string text = capped_drum + table62_spray;
  expect_scenario_error(
      text, "dry.toml",
      {fmt::format("dry.toml:{}: key 'contact[0].normal'",
                   line_of(text, "[[contact]]\nmaterials = [\"glass\", \"glass\"]")),
       "is \"hertz\"", "set normal = \"jkr\"", fmt::format("[[spray]] at line {}", line_of(text, "[[spray]]"))});
}

// A slice's beads fall through a spray on from the start, bond where they
// land and pull; saved and restored, the copy steps on in lockstep with the original,
// bit for bit (wetting, bonds and the contacts' surface energies included).
TEST(BondsPull, BondedWetBedResumesBitForBit) {
  ThreadLimit one_thread(1);
  Scenario a = parse_scenario(wet_periodic_slice(), "wet.toml");
  const Model& m = a.model();
  prepare(m, a.state);
  advance_granulation(m, a.state, 10000, nullptr);  // 0.06 s: the beads fall through the spray and land
  const auto pulling = [](const State& s) {
    int n = 0;
    for (size_t sl = 0; sl < s.pairs.slots(); ++sl) n += s.pairs.open(sl) && s.pairs.history_of(sl).surface_energy > 0;
    return n;
  };
  std::printf("after 10000 steps: %zu bonds, %d contacts pulling\n", a.state.bonds.size(), pulling(a.state));
  ASSERT_GT(a.state.bonds.size(), 0u);
  ASSERT_GT(pulling(a.state), 0);
  const std::string file = ::testing::TempDir() + "bonded_wet_bed.bin";
  write_checkpoint(file, a.state);
  State b;
  read_checkpoint(file, b);
  ASSERT_EQ(state_hash(b), state_hash(a.state));
  for (int chunk = 0; chunk < 5; ++chunk) {
    advance_granulation(m, a.state, 200, nullptr);
    advance_granulation(m, b, 200, nullptr);
    ASSERT_EQ(state_hash(b), state_hash(a.state)) << "diverged in chunk " << chunk;
    ASSERT_EQ(particle_hash(b.particles), particle_hash(a.state.particles));
  }
  EXPECT_GT(pulling(a.state), 0);
}

}  // namespace
}  // namespace drumdem::test
