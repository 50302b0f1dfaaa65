// Rolling resistance (contact/rolling_law.hpp; Ai et al. 2011) against closed
// forms, a sphere of 1 mm on a plane wall through the whole step:
//  - model A (constant_torque) on the level: it decelerates at
//    (5/7) mu_r g (m a = -F_t, I a / R = F_t R - mu_r R N, I = 2/5 m R^2);
//  - on an incline of angle theta it rolls once tan(theta) > mu_r (the
//    torque mu_r R N no longer holds the gravity couple m g sin(theta) R),
//    then at (5/7) g (sin theta - mu_r cos theta); below it stays put
//    (EPSD holds it on its spring; model A chatters about rest);
//  - EPSD: a small rolling oscillation about rest returns its kinetic energy
//    (undamped) at the period 2 pi sqrt(I_r / k_r), I_r = 7/5 m R^2 about the
//    contact point; with rolling damping it decays;
#include <gtest/gtest.h>

#include <cmath>

#include "contact/law_registry.hpp"
#include "model/time_step.hpp"
#include "sim/step.hpp"
#include "support/scenes.hpp"

namespace drumdem {
namespace {

using test::pi;
constexpr double R = 1e-3, g0 = 9.81;

const Material soft_glass{"soft-glass", 70e6, 0.3, 2650};

// A sphere resting on the floor y = 0 (its equilibrium overlap), gravity
// tilted by `incline` (the floor an incline of that angle, downhill +x),
// rolling without slip at `speed` (m/s, +x). Normal dashpot and EPSD rolling
// damping 0.3 of critical (`damping` = false: neither).
struct Roller {
  Model m;
  State s;
  double x0 = 0.0;
  double speed() const { return s.particles.vx[0]; }
  double spin() const { return s.particles.wz[0]; }
};

template <class Rolling>
Roller roller(double mu_r, double incline_deg, double speed, bool damping = true, double stiffness = 2.25) {
  Roller r;
  Model& m = r.m;
  m.dimension = 3;
  m.materials = {soft_glass};
  PairParams p =
      make_pair_params(soft_glass, soft_glass, laws_of<Hertz, MindlinDeresiewicz, CriticalRatioDashpot, Rolling>, 0.5,
                       damping ? 0.3 : 0.0, 0.0);
  p.rolling_friction = mu_r;
  p.rolling_stiffness = stiffness;
  p.rolling_damping = damping ? 0.3 : 0.0;
  m.set_pair(0, 0, p);
  const double th = incline_deg * pi / 180.0;
  m.gravity = {g0 * std::sin(th), -g0 * std::cos(th), 0.0};
  m.walls.push_back({{0, 0, 0}, {0, 1, 0}, {0, 0, 0}, 0});
  m.time_step = 0.1 * rayleigh_time_step(soft_glass, R);
  m.skin = 0.2 * R;
  const double mass = test::sphere_mass(R, soft_glass.density);
  const double e_star = test::effective_modulus(soft_glass, soft_glass);
  const double overlap = std::pow(3.0 * mass * g0 * std::cos(th) / (4.0 * e_star * std::sqrt(R)), 2.0 / 3.0);
  r.s.particles.add({0.0, R - overlap, 0.0}, {speed, 0.0, 0.0}, {0.0, 0.0, -speed / R}, R, soft_glass.density, 0);
  prepare(m, r.s);
  return r;
}

// Runs until stage time t (s).
void run_to(Roller& r, double t) {
  const auto steps = static_cast<int64_t>(std::llround((t - r.s.time) / r.m.time_step));
  if (steps > 0) advance(r.m, r.s, steps);
}

TEST(Rolling, ConstantTorqueDeceleratesAtFiveSeventhsMuRG) {
  test::ThreadLimit one(1);
  for (double mu_r : {0.02, 0.1}) {
    Roller r = roller<ConstantTorqueRolling>(mu_r, 0.0, 0.05);
    run_to(r, 0.01);
    const double t1 = r.s.time, v1 = r.speed();
    run_to(r, 0.04);
    const double a = (r.speed() - v1) / (r.s.time - t1);
    EXPECT_NEAR(a, -5.0 / 7.0 * mu_r * g0, 0.01 * 5.0 / 7.0 * mu_r * g0) << "mu_r " << mu_r;
    EXPECT_NEAR(r.speed(), -r.spin() * R, 1e-3 * r.speed()) << "still rolling without slip";
  }
  // Without rolling resistance it keeps its speed.
  Roller free = roller<NoRolling>(0.1, 0.0, 0.05);
  run_to(free, 0.04);
  EXPECT_NEAR(free.speed(), 0.05, 1e-4);
}

TEST(Rolling, InclineHoldsBelowTheAngleAndRollsAbove) {
  test::ThreadLimit one(1);
  const double mu_r = 0.1;  // the angle: atan(0.1) = 5.71 degrees
  // Below: EPSD holds the sphere on its spring; model A's torque flips with
  // the spin about rest, so it moves no further either.
  {
    // Rolling freely it would be 3 mm (3 R) down by now; it creeps by its
    // springs' deflection only (about 0.5 um).
    Roller r = roller<EpsdRolling>(mu_r, 5.0, 0.0);
    run_to(r, 0.1);
    EXPECT_LT(std::fabs(r.s.particles.x[0]), 3e-3 * R);
    EXPECT_LT(std::fabs(r.speed()), 1e-5);
  }
  {
    Roller r = roller<ConstantTorqueRolling>(mu_r, 5.0, 0.0);
    run_to(r, 0.1);
    EXPECT_LT(std::fabs(r.s.particles.x[0]), 1e-2 * R);
    EXPECT_LT(std::fabs(r.speed()), 1e-3);
  }
  // Above: both roll down at (5/7) g (sin theta - mu_r cos theta).
  for (int model = 0; model < 2; ++model) {
    Roller r = model == 0 ? roller<EpsdRolling>(mu_r, 7.0, 0.0) : roller<ConstantTorqueRolling>(mu_r, 7.0, 0.0);
    run_to(r, 0.02);
    const double t1 = r.s.time, v1 = r.speed();
    run_to(r, 0.06);
    const double th = 7.0 * pi / 180.0, expected = 5.0 / 7.0 * g0 * (std::sin(th) - mu_r * std::cos(th));
    EXPECT_NEAR((r.speed() - v1) / (r.s.time - t1), expected, 0.02 * expected) << (model == 0 ? "epsd" : "A");
  }
  // Free rolling: (5/7) g sin theta at any angle.
  Roller r = roller<NoRolling>(mu_r, 3.0, 0.0);
  run_to(r, 0.02);
  const double t1 = r.s.time, v1 = r.speed();
  run_to(r, 0.06);
  const double expected = 5.0 / 7.0 * g0 * std::sin(3.0 * pi / 180.0);
  EXPECT_NEAR((r.speed() - v1) / (r.s.time - t1), expected, 0.01 * expected);
}

// A rolling spring far softer than the tangential one (c_r = 0.05), so the
// sphere rocks about its contact point.
TEST(Rolling, EpsdSpringReturnsTheRollingEnergy) {
  test::ThreadLimit one(1);
  const double mu_r = 0.5, v0 = 2e-4;
  Roller r = roller<EpsdRolling>(mu_r, 0.0, v0, false, 0.05);
  const double mass = r.s.particles.mass[0], inertia = 0.4 * mass * R * R;
  const auto energy = [&] {
    const Particles& p = r.s.particles;
    return 0.5 * mass * (p.vx[0] * p.vx[0] + p.vy[0] * p.vy[0]) + 0.5 * inertia * p.wz[0] * p.wz[0];
  };
  const double e0 = energy();
  // Expected period from k_r = c_r k_n mu_r^2 R^2, k_n = 2 E* a at rest.
  const double e_star = test::effective_modulus(soft_glass, soft_glass);
  const double overlap = std::pow(3.0 * mass * g0 / (4.0 * e_star * std::sqrt(R)), 2.0 / 3.0);
  const double k_r = 0.05 * 2.0 * e_star * std::sqrt(R * overlap) * mu_r * mu_r * R * R;
  const double period = 2.0 * pi * std::sqrt(1.4 * mass * R * R / k_r);
  // Track the speed's sign changes (turning points of the rocking) and the
  // energy's least value (all in the spring) over three periods.
  double least = e0, last = r.speed();
  std::vector<double> crossings;
  const int64_t steps = static_cast<int64_t>(3.0 * period / r.m.time_step);
  for (int64_t k = 0; k < steps; ++k) {
    advance(r.m, r.s, 1);
    least = std::min(least, energy());
    if ((last > 0.0) != (r.speed() > 0.0)) crossings.push_back(r.s.time);
    last = r.speed();
  }
  ASSERT_GE(crossings.size(), 5u);
  // Zero speed twice a period: the sphere turns back.
  const double measured = 2.0 * (crossings[4] - crossings[0]) / 4.0;
  EXPECT_NEAR(measured, period, 0.03 * period);
  EXPECT_LT(least, 0.05 * e0) << "the energy goes into the spring";
  EXPECT_NEAR(energy(), e0, 0.05 * e0);  // and comes back
  // It comes back at a full swing: the speed at a crossing of rest position.
  double best = 0.0;
  for (int64_t k = 0; k < steps / 3; ++k) {
    advance(r.m, r.s, 1);
    best = std::max(best, std::fabs(r.speed()));
  }
  EXPECT_NEAR(best, v0, 0.01 * v0);
  // With rolling damping the swing dies away.
  Roller d = roller<EpsdRolling>(mu_r, 0.0, v0, false, 0.05);
  PairParams p = d.m.pair(0, 0);
  p.rolling_damping = 0.3;
  d.m.set_pair(0, 0, p);
  advance(d.m, d.s, 3 * steps);
  EXPECT_LT(std::fabs(d.speed()), 0.05 * v0);
}

}  // namespace
}  // namespace drumdem
