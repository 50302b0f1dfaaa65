// Thornton (1997) elastic-perfectly-plastic normal law: the kernel's loading,
// yield point and unloading against the closed forms, and the coefficient of
// restitution of sphere-on-wall impacts against Thornton's e(V_i/V_y)
// (docs/reference-formulas.md "Thornton (1997)").
#include <gtest/gtest.h>

#include <cstdio>

#include "contact/law_registry.hpp"
#include "support/scenes.hpp"

namespace drumdem::test {
namespace {

constexpr double kRadius = 1e-3;  // m

TEST(ThorntonRestitution, ClosedFormMatchesTabulatedValues) {
  // The oracle itself against the values tabulated in docs/reference-formulas.md.
  const double ratio[] = {1.5, 2, 5, 10, 30, 100};
  const double value[] = {0.97124, 0.93063, 0.77334, 0.65856, 0.50439, 0.37430};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(thornton_restitution(ratio[k]), value[k], 2e-5) << ratio[k];
  EXPECT_NEAR(thornton_restitution(1e8) / std::pow(1e-8, 0.25), 1.185, 1e-3);
}

TEST(ThorntonKernel, LoadingYieldAndUnloading) {
  PairParams p;
  p.laws.normal = law_id<Thornton1997>;
  p.effective_modulus = 38.46e9;
  p.yield_pressure = 2e8;
  derive_yield_constants(p);
  const double r = 0.7e-3;
  const ThorntonClosedForm cf{p.effective_modulus, r, 1.0, p.yield_pressure};
  const double dy = cf.yield_overlap(), fy = cf.yield_force();
  ContactHistory h;

  // Elastic (Hertz) up to the yield point.
  for (int k = 1; k <= 100; ++k) {
    const double d = dy * k / 100.0;
    const NormalResult nr = thornton_normal(p, r, d, h);
    EXPECT_NEAR(nr.force, hertz_force(p.effective_modulus, r, d), 1e-12 * fy);
    EXPECT_NEAR(nr.contact_radius, std::sqrt(r * d), 1e-15);
  }
  // Yield point: F_y, a_y = pi p_y R*/(2E*), and Hertz's peak pressure 3F/(2 pi a^2) equals p_y.
  {
    ContactHistory hy;
    const NormalResult nr = thornton_normal(p, r, dy, hy);
    EXPECT_NEAR(nr.force / fy, 1.0, 1e-12);
    EXPECT_NEAR(nr.contact_radius / (pi * p.yield_pressure * r / (2 * p.effective_modulus)), 1.0, 1e-12);
    EXPECT_NEAR(1.5 * nr.force / (pi * nr.contact_radius * nr.contact_radius) / p.yield_pressure, 1.0, 1e-12);
    // Tangent stiffness continuous at the yield point: 2E*a_y = pi p_y R*.
    ContactHistory h2 = hy;
    const double slope = (thornton_normal(p, r, dy * (1 + 1e-7), h2).force - nr.force) / (dy * 1e-7);
    EXPECT_NEAR(slope / (pi * p.yield_pressure * r), 1.0, 1e-6);
  }
  // Below yield, unloading retraces Hertz.
  {
    ContactHistory he;
    thornton_normal(p, r, 0.8 * dy, he);
    EXPECT_NEAR(thornton_normal(p, r, 0.3 * dy, he).force, hertz_force(p.effective_modulus, r, 0.3 * dy), 1e-12 * fy);
  }
  // Plastic loading to delta* = 20 delta_y: F = F_y + pi p_y R* (delta - delta_y).
  const double dmax = 20 * dy;
  for (int k = 101; k <= 2000; ++k) {
    const double d = dy * k / 100.0;
    const NormalResult nr = thornton_normal(p, r, d, h);
    EXPECT_NEAR(nr.force, fy + pi * p.yield_pressure * r * (d - dy), 1e-12 * nr.force);
  }
  const double fmax = fy + pi * p.yield_pressure * r * (dmax - dy);
  EXPECT_NEAR(h.max_overlap, dmax, 1e-18);
  EXPECT_NEAR(h.max_force / fmax, 1.0, 1e-12);

  // Unloading: Hertz about R_p from delta_p.
  const double rp = cf.flattened_radius(fmax), dp = cf.plastic_overlap(dmax, fmax);
  EXPECT_GT(rp, r);
  EXPECT_GT(dp, dy);
  EXPECT_LT(dp, dmax);
  double worst = 0.0;
  for (int k = 1999; k >= 0; --k) {
    const double d = dmax * k / 2000.0;
    const NormalResult nr = thornton_normal(p, r, d, h);
    const double expect = d > dp ? 4.0 / 3.0 * p.effective_modulus * std::sqrt(rp) * std::pow(d - dp, 1.5) : 0.0;
    worst = std::max(worst, std::fabs(nr.force - expect) / fmax);
    if (d > dp) EXPECT_NEAR(nr.contact_radius, std::sqrt(rp * (d - dp)), 1e-9 * std::sqrt(rp * dmax));
    else EXPECT_EQ(nr.force, 0.0);
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_EQ(h.max_overlap, dmax);  // the history keeps delta*, F* while unloading
  // Reloading below delta* retraces the unloading curve ...
  const double d_mid = 0.5 * (dp + dmax);
  EXPECT_NEAR(thornton_normal(p, r, d_mid, h).force, cf.unloading_force(dmax, fmax, d_mid), 1e-12 * fmax);
  EXPECT_NEAR(thornton_normal(p, r, dmax, h).force / fmax, 1.0, 1e-12);
  // ... and beyond delta* continues on the plastic line.
  EXPECT_NEAR(thornton_normal(p, r, 1.1 * dmax, h).force, cf.loading_force(1.1 * dmax), 1e-12 * fmax);
}

// The kernel reads delta_y and F_y through the pair's derived constants: a
// pair set on a model derives them from its own E* and p_y, again when set
// anew (a changed p_y), and an elastic pair (p_y = 0) has none.
TEST(ThorntonKernel, ThePairsYieldConstantsFollowItsModulusAndPressure) {
  Model m;
  m.materials = {glass()};
  const double r = 0.5e-3;
  for (const double p_y : {1.2077e6, 2e8}) {
    PairParams p = make_pair_params(glass(), glass(), laws_of<Thornton1997, MindlinDeresiewicz>, 0.35, 0.1, 1e3);
    p.yield_pressure = p_y;  // changed after make_pair_params: set_pair derives again
    m.set_pair(0, 0, p);
    const PairParams& q = m.pair(0, 0);
    const ThorntonClosedForm cf{q.effective_modulus, r, 1.0, p_y};
    EXPECT_EQ(q.yield_overlap_ratio * r, cf.yield_overlap()) << p_y;  // the same bits as s * s * R*
    EXPECT_NEAR(q.yield_force_ratio * r * r / cf.yield_force(), 1.0, 1e-15) << p_y;
    EXPECT_NEAR(q.plastic_compliance * 2.0 * pi * p_y, 1.0, 1e-15) << p_y;
    ContactHistory h;
    EXPECT_NEAR(thornton_normal(q, r, 2.0 * cf.yield_overlap(), h).force / cf.loading_force(2.0 * cf.yield_overlap()),
                1.0, 1e-14)
        << p_y;
  }
  PairParams elastic = make_pair_params(glass(), glass(), laws_of<Hertz, MindlinDeresiewicz>, 0.35, 0.1, 1e8);
  EXPECT_EQ(elastic.yield_pressure, 0.0);  // Hertz does not declare p_y
  EXPECT_EQ(elastic.yield_overlap_ratio, 0.0);
  EXPECT_EQ(elastic.yield_force_ratio, 0.0);
  EXPECT_EQ(elastic.plastic_compliance, 0.0);
}

struct Bounce {
  double restitution;
  ImpactRecord record;
  double max_overlap_expected, max_force_expected;
  double unloading_error;  // worst |F - F_unload(delta)| / F* over the unloading samples
  double plastic_overlap_expected;
};

// Sphere (material 0) dropped on a wall (material 1) at speed v.
Bounce bounce(Material sphere, Material wall, double p_y, double v) {
  Model m = uniform_model({sphere, wall}, laws_of<Thornton1997, MindlinDeresiewicz>, 0.3, 0.0, p_y);
  const double mass = sphere_mass(kRadius, sphere.density);
  const ThorntonClosedForm cf{effective_modulus(sphere, wall), kRadius, mass, p_y};
  // Time step resolving both the loading and the (shorter) elastic unloading.
  const double dmax = cf.max_overlap(v), fmax = cf.loading_force(dmax);
  const double e = thornton_restitution(v / cf.yield_velocity());
  const double t_load = dmax / v;
  const double t_unload = 1.5 * (dmax - cf.plastic_overlap(dmax, fmax)) / (e * v);
  m.time_step = std::min(t_load / 2000.0, t_unload / 400.0);
  m.skin = 0.1 * kRadius;
  m.walls.push_back({{0, 0, 0}, {0, 1, 0}, {0, 0, 0}, 1});
  State s;
  s.particles.add({0, kRadius + 10 * v * m.time_step, 0}, {0, -v, 0}, {0, 0, 0}, kRadius, sphere.density, 0);
  prepare(m, s);
  Bounce b;
  b.record = run_impact(
      m, s, [&](const State& st) { return wall_overlap(m, st, 0, 0); },
      [](const State& st) { return st.particles.fy[0]; }, 2000000);
  b.restitution = s.particles.vy[0] / v;
  b.max_overlap_expected = dmax;
  b.max_force_expected = fmax;
  b.plastic_overlap_expected = cf.plastic_overlap(dmax, fmax);
  // Unloading samples: after the peak overlap.
  size_t peak = 0;
  for (size_t k = 0; k < b.record.samples.size(); ++k)
    if (b.record.samples[k].overlap > b.record.samples[peak].overlap) peak = k;
  b.unloading_error = 0.0;
  for (size_t k = peak; k < b.record.samples.size(); ++k) {
    const ImpactSample& q = b.record.samples[k];
    b.unloading_error =
        std::max(b.unloading_error, std::fabs(q.normal_force - cf.unloading_force(dmax, fmax, q.overlap)) / fmax);
  }
  EXPECT_TRUE(b.record.finished);
  return b;
}

TEST(ThorntonImpact, RestitutionFollowsThornton1997) {
  ThreadLimit one_thread(1);
  const Material g = glass();
  const double e_star = effective_modulus(g, g), mass = sphere_mass(kRadius, g.density);
  const double v = 1.0;  // m/s; the yield pressure sets V_y = v / ratio
  double worst = 0.0;
  for (double ratio : {1.5, 2.0, 5.0, 10.0, 30.0, 100.0, 1e3, 1e4, 1e6}) {
    SCOPED_TRACE(ratio);
    const double p_y = yield_pressure_for(v / ratio, e_star, kRadius, mass);
    const ThorntonClosedForm cf{e_star, kRadius, mass, p_y};
    ASSERT_NEAR(cf.yield_velocity() * ratio / v, 1.0, 1e-12);
    const Bounce b = bounce(g, g, p_y, v);
    const double e_th = thornton_restitution(ratio);
    const double err = relative_error(b.restitution, e_th);
    worst = std::max(worst, err);
    std::printf("V/Vy=%8g  e=%.5f  theory %.5f  err %.2e  delta* err %.1e  F* err %.1e  unload err %.1e\n",
                ratio, b.restitution, e_th, err, relative_error(b.record.max_overlap(), b.max_overlap_expected),
                relative_error(b.record.max_force(), b.max_force_expected), b.unloading_error);
    EXPECT_LT(err, 0.02);
    EXPECT_LT(relative_error(b.record.max_overlap(), b.max_overlap_expected), 0.01);
    EXPECT_LT(relative_error(b.record.max_force(), b.max_force_expected), 0.01);
    EXPECT_LT(b.unloading_error, 0.01);
  }
  std::printf("worst restitution error %.2e\n", worst);
}

TEST(ThorntonImpact, ElasticBelowYieldVelocity) {
  ThreadLimit one_thread(1);
  const Material g = glass();
  const double e_star = effective_modulus(g, g), mass = sphere_mass(kRadius, g.density);
  for (double ratio : {0.3, 0.9}) {
    const double v = 0.5;
    const double p_y = yield_pressure_for(v / ratio, e_star, kRadius, mass);
    const Bounce b = bounce(g, g, p_y, v);
    std::printf("V/Vy=%.1f  e-1 = %.2e\n", ratio, b.restitution - 1.0);
    EXPECT_NEAR(b.restitution, 1.0, 1e-6) << ratio;
  }
}

TEST(ThorntonImpact, ThesisGlass) {
  ThreadLimit one_thread(1);
  // Thesis Table 3.2 glass (thesis decision 6): p_y = 1.2077 MPa, sphere on a glass wall.
  const Material g = glass();
  const double p_y = 1.2077e6;
  const double e_star = effective_modulus(g, g), mass = sphere_mass(kRadius, g.density);
  const ThorntonClosedForm cf{e_star, kRadius, mass, p_y};
  // Sphere on a wall: V_y = 1.5605 (p_y^5 / (E*^4 rho))^(1/2).
  EXPECT_NEAR(cf.yield_velocity() / (1.5605 * std::sqrt(std::pow(p_y, 5) / (std::pow(e_star, 4) * g.density))), 1.0,
              1e-4);
  for (double v : {0.05, 0.5}) {
    const Bounce b = bounce(g, g, p_y, v);
    const double ratio = v / cf.yield_velocity(), e_th = thornton_restitution(ratio);
    std::printf("glass v=%.2f  V/Vy=%.3e  e=%.5f  theory %.5f  err %.2e  unload err %.1e\n", v, ratio,
                b.restitution, e_th, relative_error(b.restitution, e_th), b.unloading_error);
    EXPECT_LT(relative_error(b.restitution, e_th), 0.02) << v;
    EXPECT_LT(b.unloading_error, 0.01);
  }
}

}  // namespace
}  // namespace drumdem::test
