// JKR adhesive normal law (normal = "jkr"; Johnson, Kendall & Roberts 1971,
// thesis A.2.2, thesis decision 5) against its closed forms
// (docs/reference-formulas.md "JKR"), written here from the dimensional
// relations A.17-A.18 and solved by bisection, independently of the kernel:
// the force-overlap curve of a slow approach and retract through the step
// pipeline, the pull-off force 3 pi gamma R*, the separation overlap, and the
// critical sticking velocity of Thornton & Ning (1998).
#include <gtest/gtest.h>

#include <cstdio>

#include "contact/pair_force.hpp"
#include "support/jkr_closed_form.hpp"
#include "support/scenes.hpp"

namespace drumdem::test {
namespace {

constexpr double kRadius = 1e-3;  // m
constexpr double kGamma = 0.5;    // J/m^2, surface energy of one surface

// A soft polymer-like sphere: adhesion is strong against its stiffness.
inline Material soft() { return {"soft", 1e8, 0.3, 1500}; }

Model jkr_wall_model(const Material& m, double gamma, LawId tangential = law_id<NoTangential>) {
  Model model;
  model.materials = {m, {"plane", 0, 0, 0, true}};
  const LawChoice laws{law_id<Jkr>, tangential, law_id<NoDashpot>};
  for (int b : {0, 1}) {
    PairParams p = make_pair_params(m, model.materials[b], laws, 0.3, 0.0, 0.0);
    p.surface_energy = p.max_surface_energy = gamma;
    model.set_pair(0, b, p);
  }
  model.walls.push_back({{0, 0, 0}, {0, 1, 0}, {0, 0, 0}, 1});
  model.skin = 0.1 * kRadius;
  return model;
}

TEST(Jkr, ClosedFormsAgree) {
  const JkrClosedForm cf{soft().youngs_modulus / (1 - 0.09), kRadius, kGamma};
  EXPECT_LT(relative_error(cf.separation_overlap(), cf.separation_overlap_formula()), 1e-6);
  const double a0 = std::cbrt(9 * pi * kGamma * kRadius * kRadius / cf.e_star);
  EXPECT_LT(relative_error(cf.separation_radius(), a0 / std::pow(6.0, 2.0 / 3.0)), 1e-6);
  EXPECT_LT(relative_error(cf.force_at(a0 / std::cbrt(4.0)), -cf.pull_off()), 1e-9);
  EXPECT_LT(relative_error(cf.force(0.0), -8.0 / 9.0 * cf.pull_off()), 1e-6);  // snap-on at delta = 0
}

// Slow approach and retract of a sphere held on a prescribed path against a
// rigid JKR plane, through the step pipeline (positions set each step; the
// force read is the one at that position).
TEST(Jkr, ApproachRetractCurvePullOffAndSeparation) {
  ThreadLimit one_thread(1);
  const Material s = soft();
  Model m = jkr_wall_model(s, kGamma);
  const JkrClosedForm cf{s.youngs_modulus / (1 - s.poisson_ratio * s.poisson_ratio), kRadius, kGamma};
  const double fc = cf.pull_off(), df = cf.separation_overlap();
  const double deepest = -3 * df;
  m.time_step = 1e-7;
  State st;
  st.particles.add({0, kRadius - df, 0}, {}, {}, kRadius, s.density, 0);
  prepare(m, st);
  const int n = 4000;
  double worst = 0, min_force = 0, open_at = 1, closed_at = 1;
  bool was_open = false;
  // overlap: from -|df| (apart) in to 3 |df| and back out to -1.5 |df|.
  for (int k = 0; k <= 2 * n; ++k) {
    const double u = k <= n ? double(k) / n : 1.0 - 1.5 * double(k - n) / n;
    const double overlap = df + u * (deepest - df);
    st.particles.y[0] = kRadius - overlap;
    st.particles.vy[0] = 0;
    advance(m, st, 1);
    const double force = st.particles.fy[0];  // on the sphere, +y: repulsion
    const bool open = st.wall_active[0] != 0;
    if (open && !was_open) open_at = overlap;
    if (!open && was_open) closed_at = overlap;
    was_open = open;
    const bool approaching = k <= n;
    // Closed form: apart on approach until touching; on retract held to df.
    const double expected = (approaching ? overlap > 0 : overlap > df) ? cf.force(overlap) : 0.0;
    const double err = std::fabs(force - expected) / std::max(std::fabs(expected), 1e-3 * fc);
    worst = std::max(worst, err);
    EXPECT_LT(err, 0.01) << "step " << k << " overlap " << overlap << " force " << force << " expected " << expected;
    min_force = std::min(min_force, force);
  }
  std::printf(
      "curve: worst relative error %.2e; pull-off %.6e N (3 pi gamma R* %.6e); forms at %.3e m, "
      "separates at %.6e m (closed form %.6e)\n",
      worst, -min_force, fc, open_at, closed_at, df);
  EXPECT_LT(relative_error(-min_force, fc), 0.01);
  EXPECT_GT(open_at, 0.0);  // forms on touching, not before
  EXPECT_LT(open_at, 1e-3 * std::fabs(df) * 4);
  // The first sample let go lies within one sample spacing beyond df.
  const double spacing = 1.5 * (deepest - df) / n;
  EXPECT_LT(closed_at, df);
  EXPECT_GT(closed_at, df - spacing);
  EXPECT_LT(spacing, 0.01 * std::fabs(df));
}

// Normal impacts at speeds around the critical sticking velocity (Thornton &
// Ning 1998): below it the sphere stays held, above it rebounds with e =
// sqrt(1 - V_s^2 / V_i^2). The threshold found by bisection lies within 5%
// of the formula.
struct Rebound {
  bool stuck;
  double restitution;
};
Rebound impact(const Model& base, const Material& s, double v) {
  Model m = base;
  const double mass = sphere_mass(kRadius, s.density);
  m.time_step = hertz_impact(m.pair(0, 1).effective_modulus, kRadius, mass, std::max(v, 1e-3)).duration / 2000;
  State st;
  st.particles.add({0, kRadius + 5 * v * m.time_step, 0}, {0, -v, 0}, {}, kRadius, s.density, 0);
  prepare(m, st);
  bool touched = false, rebounding = false;
  for (int k = 0; k < 1000000; ++k) {
    advance(m, st, 1);
    const bool open = st.wall_active[0] != 0;
    touched = touched || open;
    if (touched && !open) return {false, st.particles.vy[0] / v};
    // Undamped: a sphere the tension turns back before it separates stays
    // held, oscillating in the adhesive well.
    rebounding = rebounding || (open && st.particles.vy[0] > 0);
    if (rebounding && st.particles.vy[0] < 0) return {true, 0.0};
  }
  ADD_FAILURE() << "no outcome at " << v << " m/s";
  return {true, 0.0};
}

TEST(Jkr, StickingVelocityThreshold) {
  ThreadLimit one_thread(1);
  const Material s = soft();
  const Model m = jkr_wall_model(s, kGamma);
  const JkrClosedForm cf{m.pair(0, 1).effective_modulus, kRadius, kGamma};
  const double vs = cf.sticking_velocity(sphere_mass(kRadius, s.density));
  EXPECT_TRUE(impact(m, s, 0.7 * vs).stuck);
  const Rebound fast = impact(m, s, 2.0 * vs);
  ASSERT_FALSE(fast.stuck);
  double lo = 0.7 * vs, hi = 2.0 * vs;
  for (int k = 0; k < 8; ++k) {
    const double mid = 0.5 * (lo + hi);
    (impact(m, s, mid).stuck ? lo : hi) = mid;
  }
  const double threshold = 0.5 * (lo + hi);
  const double e_theory = std::sqrt(1 - 0.25);
  std::printf(
      "sticking velocity: measured %.5e m/s, Thornton & Ning %.5e m/s (err %.2e); e at 2 V_s %.4f (theory "
      "%.4f)\n",
      threshold, vs, relative_error(threshold, vs), fast.restitution, e_theory);
  EXPECT_LT(relative_error(threshold, vs), 0.05);
  EXPECT_LT(relative_error(fast.restitution, e_theory), 0.05);
}

// Two particles: the contact outlives the overlap (held beyond touching,
// listed whatever the skin) and separates at the closed-form overlap.
TEST(Jkr, PairHeldBeyondTouchingWhateverTheSkin) {
  ThreadLimit one_thread(1);
  const Material s = soft();
  Model m = jkr_wall_model(s, kGamma);
  m.walls.clear();
  m.skin = 1e-9;  // far below the separation distance: the list must reach by the law's reach
  const JkrClosedForm cf{m.pair(0, 0).effective_modulus, kRadius / 2, kGamma};
  EXPECT_GT(beyond_contact_reach(m, kRadius), std::fabs(cf.separation_overlap()));
  m.time_step = 1e-7;
  State st;
  st.particles.add({0, 0, 0}, {}, {}, kRadius, s.density, 0);
  st.particles.add({0, 2 * kRadius - 1e-3 * kRadius, 0}, {}, {}, kRadius, s.density, 0);
  prepare(m, st);
  const double df = cf.separation_overlap();
  double last_held = 1;
  for (int k = 0; k < 20000; ++k) {
    const double overlap = 1e-3 * kRadius - k * 2e-4 * std::fabs(df);
    st.particles.y[1] = 2 * kRadius - overlap;
    st.particles.vy[1] = st.particles.vy[0] = 0;
    st.particles.y[0] = 0;
    advance(m, st, 1);
    if (st.pairs.slots() == 0 || !st.pairs.open(0)) break;
    last_held = overlap;
  }
  std::printf("pair separates after %.6e m (closed form %.6e)\n", last_held, df);
  EXPECT_LT(last_held, 0.0);
  EXPECT_LT(relative_error(last_held, df), 0.01);
}

// A contact's own surface energy, rewritten while it is open (as a
// granulation bond does), sets its force and where it separates.
TEST(Jkr, ContactKeepsItsOwnSurfaceEnergy) {
  const Material s = soft();
  PairParams p = make_pair_params(s, s, laws_of<Jkr, NoTangential>, 0, 0, 0);
  p.surface_energy = 0.0;
  p.max_surface_energy = 2 * kGamma;
  ASSERT_TRUE(has_surface_energy(p));
  ContactHistory h;
  ContactGeometry g;
  g.overlap = 1e-7;
  g.effective_radius = kRadius / 2;
  g.effective_mass = 1e-6;
  ASSERT_TRUE(contact_force(p, g, 1e-8, h).open);
  EXPECT_EQ(h.surface_energy, 0.0);  // formed dry: the pair's value
  h.surface_energy = 2 * kGamma;     // a bond wets it
  const JkrClosedForm cf{p.effective_modulus, kRadius / 2, 2 * kGamma};
  g.overlap = 0.5 * cf.separation_overlap();
  const ContactForce held = contact_force(p, g, 1e-8, h);
  EXPECT_TRUE(held.open);
  EXPECT_LT(relative_error(held.normal, cf.force(g.overlap)), 1e-9);
  EXPECT_GE(Jkr::reach(p, kRadius / 2), -cf.separation_overlap() * (1 - 1e-12));
  g.overlap = 1.01 * cf.separation_overlap();
  EXPECT_FALSE(contact_force(p, g, 1e-8, h).open);
  EXPECT_EQ(h.surface_energy, 0.0);  // history reset with the contact
}

// A state from a dry run (Thornton 1997 keeps F* where JKR keeps gamma)
// started under JKR: its open contacts take the pair's surface energy.
TEST(Jkr, StateFromADryRunTakesThePairsSurfaceEnergy) {
  ThreadLimit one_thread(1);
  const Material s = soft();
  Model dry;
  dry.materials = {s, {"plane", 0, 0, 0, true}};
  for (int b : {0, 1})
    dry.set_pair(0, b, make_pair_params(s, dry.materials[b], laws_of<Thornton1997, MindlinDeresiewicz>, 0.3, 0.0, 1e7));
  dry.walls.push_back({{0, 0, 0}, {0, 1, 0}, {0, 0, 0}, 1});
  dry.skin = 0.1 * kRadius;
  dry.time_step = 1e-7;
  State st;
  st.particles.add({0, kRadius - 1e-6, 0}, {}, {}, kRadius, s.density, 0);
  st.particles.add({0, 3 * kRadius - 2e-6, 0}, {}, {}, kRadius, s.density, 0);
  prepare(dry, st);
  advance(dry, st, 1);
  ASSERT_GT(st.pairs.history_of(0).max_force, 0.0);
  ASSERT_GT(st.wall_history[0].max_force, 0.0);
  const Model wet = jkr_wall_model(s, kGamma, law_id<ThorntonAdhesive>);
  adopt(wet, st);
  EXPECT_EQ(st.pairs.history_of(0).surface_energy, kGamma);
  EXPECT_EQ(st.wall_history[0].surface_energy, kGamma);
}

TEST(Jkr, ZeroSurfaceEnergyIsHertz) {
  const Material s = soft();
  const PairParams p = make_pair_params(s, s, laws_of<Jkr, NoTangential>, 0, 0, 0);
  ContactHistory h;
  ContactGeometry g;
  g.overlap = 1e-6;
  g.effective_radius = kRadius / 2;
  g.effective_mass = 1e-6;
  const NormalStep ns = Jkr::step(p, g, h);
  EXPECT_NEAR(ns.force, hertz_force(p.effective_modulus, kRadius / 2, 1e-6), 1e-12 * ns.force);
  g.overlap = -1e-12;
  EXPECT_FALSE(Jkr::holds(p, g, h));
}

}  // namespace
}  // namespace drumdem::test
