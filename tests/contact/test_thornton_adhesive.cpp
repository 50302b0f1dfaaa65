// Thornton's (1991) adhesive tangential law (tangential = "thornton_adhesive",
// thesis A.20-A.24) on a JKR contact at constant overlap, sheared at a
// steady rate: Savkoor-Briggs peeling on the no-slip spring 8 G* a until
// T_C = 4 sqrt(G*/E* (N N_c + N_c^2)), then Mindlin-Deresiewicz with N
// replaced by N + 2 N_c up to sliding at mu (N + 2 N_c); or, where T_C
// exceeds that, straight to sliding. And its lanes give the same bits as
// one contact at a time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "contact/pair_force.hpp"
#include "support/lane_drive.hpp"
#include "support/scenes.hpp"

namespace drumdem::test {
namespace {

constexpr double kGamma = 0.5;   // J/m^2
constexpr double kRstar = 5e-4;  // m

inline Material soft() { return {"soft", 1e8, 0.3, 1500}; }

PairParams adhesive_params(double mu, double gamma = kGamma) {
  const Material s = soft();
  PairParams p = make_pair_params(s, s, laws_of<Jkr, ThorntonAdhesive, NoDashpot>, mu, 0.0, 0.0);
  p.surface_energy = p.max_surface_energy = gamma;
  return p;
}

struct Shear {
  double normal, pull_off, stiffness;      // N, N_c (N), 8 G* a (N/m)
  double peel_force, peel_displacement;    // |T| and tangential displacement where peeling ended
  double slide_force, slide_displacement;  // the same where sliding began
  int peel_sliding;                        // the stage mark at the end of peeling (2 stuck, 3 sliding)
};

// Constant overlap, tangential displacement increasing by `step` per step.
Shear shear(const PairParams& p, double overlap, double step) {
  ContactGeometry g;
  g.normal = {0, 1, 0};
  g.overlap = overlap;
  g.effective_radius = kRstar;
  g.effective_mass = 1e-6;
  const double dt = 1e-6;
  g.relative_velocity = {step / dt, 0, 0};
  ContactHistory h;
  Shear out{};
  out.peel_force = out.slide_force = -1;
  double travel = 0;
  for (int k = 0; k < 2000000 && out.slide_force < 0; ++k) {
    const ContactForce c = contact_force(p, g, dt, h);
    EXPECT_TRUE(c.open);
    travel += step;
    const double t = norm(c.tangential);
    EXPECT_GE(c.tangential.x, 0.0);  // along the slip of body 1 relative to body 2: on body 2, never against it
    if (k == 0) {
      out.normal = c.normal;
      out.pull_off = 3 * pi * h.surface_energy * kRstar;
      out.stiffness = 8 * p.effective_shear_modulus * c.contact_radius;
    }
    if (out.peel_force < 0 && h.sliding >= 2) {
      out.peel_force = t;
      out.peel_displacement = travel;
      out.peel_sliding = h.sliding;
    }
    if (out.peel_force < 0) {
      EXPECT_LT(std::fabs(t - out.stiffness * travel), 1e-9 * t) << "peeling is no-slip";
    }
    if (h.sliding == 3) {
      out.slide_force = t;
      out.slide_displacement = travel;
    }
  }
  return out;
}

TEST(ThorntonAdhesive, PeelsAtTcThenSlidesAtMuNPlus2Nc) {
  const PairParams p = adhesive_params(0.8);
  const double step = 1e-12;              // m per step
  for (double overlap : {1e-12, 2e-7}) {  // touching (N about -(8/9) N_c), and pressed
    SCOPED_TRACE(overlap);
    const Shear s = shear(p, overlap, step);
    const double gr = p.effective_shear_modulus / p.effective_modulus;
    const double tc = 4 * std::sqrt(gr * (s.normal * s.pull_off + s.pull_off * s.pull_off));  // A.23
    const double ne = s.normal + 2 * s.pull_off, mu = p.friction;
    ASSERT_LT(tc, mu * ne);  // peeling ends below the sliding force: a Mindlin-Deresiewicz stage follows
    // Virgin loading from T_C: T = mu N_e [1 - (1 - x/x*)^(3/2)], x* = 3 mu N_e / (16 G* a).
    const double xs = 3 * mu * ne / (2 * s.stiffness);
    const double x_tc = xs * (1 - std::pow(1 - tc / (mu * ne), 2.0 / 3.0));
    const double slide_after_peel = xs - x_tc;
    std::printf(
        "delta %.1e: N %.5e N_c %.5e; peel at T %.6e (T_C %.6e) after %.5e m (T_C / k %.5e); slides at T "
        "%.6e (mu(N+2N_c) %.6e) %.5e m later (closed form %.5e)\n",
        overlap, s.normal, s.pull_off, s.peel_force, tc, s.peel_displacement, tc / s.stiffness, s.slide_force, mu * ne,
        s.slide_displacement - s.peel_displacement, slide_after_peel);
    EXPECT_EQ(s.peel_sliding, 2);
    EXPECT_LT(relative_error(s.peel_force, tc), 0.01);
    EXPECT_LT(relative_error(s.peel_displacement, tc / s.stiffness), 0.01);
    EXPECT_LT(relative_error(s.slide_force, mu * ne), 0.01);
    EXPECT_LT(relative_error(s.slide_displacement - s.peel_displacement, slide_after_peel), 0.01);
  }
}

TEST(ThorntonAdhesive, PeelingAboveTheSlidingForceFallsToIt) {
  const PairParams p = adhesive_params(0.05);
  const Shear s = shear(p, 2e-7, 1e-12);
  const double gr = p.effective_shear_modulus / p.effective_modulus;
  const double tc = 4 * std::sqrt(gr * (s.normal * s.pull_off + s.pull_off * s.pull_off));
  const double sliding = p.friction * (s.normal + 2 * s.pull_off);
  ASSERT_GT(tc, sliding);
  EXPECT_EQ(s.peel_sliding, 3);
  EXPECT_LT(relative_error(s.peel_force, sliding), 1e-9);
  EXPECT_LT(relative_error(s.peel_displacement, tc / s.stiffness), 0.01);  // the spring ran on to T_C first
}

// Adhesive contacts (two surface energies), driven in and out of tension and
// sheared from stuck to sliding, with dry Mindlin-Deresiewicz ones in the
// same batches: lanes and one at a time agree bit for bit every step.
TEST(ThorntonAdhesive, LanesSameBitsAsOneAtATime) {
  const Material s = soft(), hard{"hard", 3e8, 0.25, 2500};
  LaneDrive d;
  d.params = {adhesive_params(0.4), adhesive_params(0.8, 0.05),
              make_pair_params(s, hard, laws_of<Hertz, MindlinDeresiewicz>, 0.3, 0.2, 0.0)};
  d.contacts = 48;
  d.effective_radius = kRstar;
  d.effective_mass = 1e-6;
  d.fast_slip_speed = 2.0;
  d.first_overlap = [](int c) { return 1e-7 * (1.0 + c % 3); };
  // Adhesive contacts wander into tension (down to -5e-8 m, inside delta_f), dry ones stay touching.
  d.walk = [](const PairParams& p, double overlap, double u) {
    return std::clamp(overlap + 4e-9 * u, p.laws.normal == law_id<Jkr> ? -5e-8 : 1e-9, 4e-7);
  };
  int peeling = 0, peeled = 0, slid = 0;
  drive_lanes_against_one_at_a_time(d, 5, [&](int c, const ContactHistory& h) {
    if (c % 3 == 2) return;
    peeling += h.sliding < 2;
    peeled += h.sliding >= 2;
    slid += h.sliding == 3;
  });
  std::printf("contact-steps peeling %d, peeled %d, sliding %d\n", peeling, peeled, slid);
  EXPECT_GT(peeling, 100);
  EXPECT_GT(peeled, 1000);
  EXPECT_GT(slid, 1000);
}

}  // namespace
}  // namespace drumdem::test
