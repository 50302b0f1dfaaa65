// Shaped drum walls (src/boundary/drum_shape.hpp): a prism's facets and
// lifters as analytic surfaces through the pair kernel, turning with the
// drum; Newton's third law on the drum (force and torque about the axis);
// the scenario's checks of bad shapes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "boundary/drum.hpp"
#include "boundary/drum_shape.hpp"
#include "contact/law_registry.hpp"
#include "sim/contact_forces.hpp"
#include "sim/step.hpp"
#include "support/beds.hpp"
#include "support/scenario_texts.hpp"
#include "support/scenes.hpp"

namespace drumdem {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double r0 = 1e-3;  // particle radius, m

// Glass particles and wall, Hertz + Mindlin-Deresiewicz, no dashpot; a 2D
// drum of radius 0.075 m at (0.1, 0.2).
Model shaped_model(int facets, Lifters lifters) {
  Model m = test::uniform_model({test::glass()}, laws_of<Hertz, MindlinDeresiewicz>, 0.35, 0.0, 0.0);
  m.dimension = 2;
  m.time_step = 1e-7;
  Drum d;
  d.centre_x = 0.1;
  d.centre_y = 0.2;
  d.radius = 0.075;
  d.facets = facets;
  d.lifters = lifters;
  m.drum = d;
  return m;
}

struct Result {
  Vec3 f, torque;
  DrumLoad load;
  ContactHistory h[max_drum_slots] = {};
};

// One evaluation of particle (x relative to the axis) against the drum at angle `angle`.
Result touch(const Model& m, Vec3 x, double angle, double speed = 0.0) {
  Particles p;
  p.add({m.drum->centre_x + x.x, m.drum->centre_y + x.y, 0.0}, {}, {}, r0, 2650, 0);
  Result r;
  uint8_t active[max_drum_slots] = {};
  drum_contacts(m, *m.drum, speed, angle, p, 0, m.time_step, r.h, active, r.f, r.torque, r.load);
  return r;
}

double hertz(double overlap) {
  const double e = test::effective_modulus(test::glass(), test::glass());
  return test::hertz_force(e, r0, overlap);
}

// A facet of a hexagon turned by the drum angle: the Hertz force along its
// normal wherever along the facet the particle sits; its moment about the
// axis goes to the drum (N t, t the offset from the facet's middle).
TEST(DrumShape, FacetPushesAlongItsNormalAndTurnsWithTheDrum) {
  const Model m = shaped_model(6, {});
  const double angle = 0.3, delta = 2e-6, t = 0.01;
  for (int k = 0; k < 6; ++k) {
    const double a = angle + k * pi / 3;
    const Vec3 n{std::cos(a), std::sin(a), 0.0}, e{-n.y, n.x, 0.0};
    const Vec3 x = (0.075 - r0 + delta) * n + t * e;
    const Result r = touch(m, x, angle);
    const double f = hertz(delta);
    EXPECT_NEAR(r.f.x, -f * n.x, 1e-9 * f) << "facet " << k;
    EXPECT_NEAR(r.f.y, -f * n.y, 1e-9 * f) << "facet " << k;
    EXPECT_EQ(r.load.fx, -r.f.x);
    EXPECT_EQ(r.load.fy, -r.f.y);
    // The particle pushes the drum along +n at R n + t e: torque t f (e x n)_z = -t f.
    EXPECT_NEAR(r.load.axial_torque, -t * f, 1e-9 * t * f) << "facet " << k;
    EXPECT_GT(r.h[facet_slot(k, 6)].normal_force, 0.0);
  }
  // The same place with the drum turned half a facet on: no facet there any more.
  const Vec3 n{std::cos(angle), std::sin(angle), 0.0};
  EXPECT_EQ(norm(touch(m, (0.075 - r0 + delta) * n, angle + pi / 6).f), 0.0);
}

// At a corner a particle touches both facets, each in its own history slot
// (an odd prism's last facet and facet 0 too).
TEST(DrumShape, CornerTouchesBothFacetsInTheirOwnSlots) {
  for (int n : {4, 5}) {
    const Model m = shaped_model(n, {});
    const int k = n - 1;  // the corner between facet n-1 and facet 0
    const double half = pi / n, corner = (k + 0.5) * 2 * half, delta = 3e-6;
    // Centre on the corner's bisector, overlapping each facet by delta.
    const double rho = (0.075 - r0 + delta) / std::cos(half);
    const Result r = touch(m, {rho * std::cos(corner), rho * std::sin(corner), 0.0}, 0.0);
    const double f = hertz(delta);
    EXPECT_NEAR(norm(r.f), 2 * f * std::cos(half), 1e-9 * f) << n;
    EXPECT_NEAR(std::atan2(-r.f.y, -r.f.x), corner - 2 * pi, 1e-9) << n;
    EXPECT_GT(r.h[facet_slot(k, n)].normal_force, 0.0) << n;
    EXPECT_GT(r.h[facet_slot(0, n)].normal_force, 0.0) << n;
    EXPECT_NE(facet_slot(k, n), facet_slot(0, n));
    EXPECT_NEAR(r.load.axial_torque, 0.0, 1e-9 * 0.075 * f);  // symmetric about the corner's radius
  }
}

// A radial lifter (foot at angle 0 when the drum is at angle 0): its side
// pushes across the bar, its tip radially; it turns with the drum.
TEST(DrumShape, LifterFaceAndTipTurningWithTheDrum) {
  Lifters L;
  L.count = 4;
  L.height = 0.02;
  L.width = 0.005;
  const Model m = shaped_model(0, L);
  const double R = 0.075, delta = 2e-6, f = hertz(delta);
  for (double angle : {0.0, 1.0, -2.5}) {
    const Vec3 ex{std::cos(angle), std::sin(angle), 0.0}, ey{-ex.y, ex.x, 0.0};
    // Against the anticlockwise side, half way up: pushed anticlockwise.
    const Result side = touch(m, (R - 0.01) * ex + (0.5 * L.width + r0 - delta) * ey, angle);
    EXPECT_NEAR(dot(side.f, ey), f, 1e-9 * f);
    EXPECT_NEAR(dot(side.f, ex), 0.0, 1e-9 * f);
    // The particle pushes the drum clockwise about the axis, arm R - 0.01.
    EXPECT_NEAR(side.load.axial_torque, -(R - 0.01) * f, 1e-9 * R * f);
    EXPECT_GT(side.h[drum_lifter].normal_force, 0.0);
    // Beyond the tip: pushed towards the axis, no moment.
    const Result tip = touch(m, (R - L.height - r0 + delta) * ex, angle);
    EXPECT_NEAR(dot(tip.f, ex), -f, 1e-9 * f);
    EXPECT_NEAR(tip.load.axial_torque, 0.0, 1e-9 * R * f);
  }
  // A particle on the wall between lifters meets the wall only.
  const double c = std::sqrt(0.5);  // at -45 degrees, half way between two lifters
  const Result wall = touch(m, {c * (R - r0 + delta), -c * (R - r0 + delta), 0.0}, 0.0);
  EXPECT_NEAR(norm(wall.f), f, 1e-9 * f);
  EXPECT_EQ(wall.h[drum_lifter].normal_force, 0.0);
}

// A leaning lifter: the side's normal leans with it.
TEST(DrumShape, LeaningLifterSideLeansWithIt) {
  Lifters L;
  L.count = 1;
  L.height = 0.02;
  L.width = 0.004;
  L.angle = 30.0 * pi / 180.0;
  const Model m = shaped_model(0, L);
  const double R = 0.075, delta = 2e-6, f = hertz(delta);
  const Vec3 u{-std::cos(L.angle), std::sin(L.angle), 0.0}, v{-u.y, u.x, 0.0};  // along (tip anticlockwise), across
  const Result r = touch(m, Vec3{R, 0.0, 0.0} + 0.01 * u + (0.5 * L.width + r0 - delta) * v, 0.0);
  EXPECT_NEAR(dot(r.f, v), f, 1e-9 * f);
  EXPECT_NEAR(dot(r.f, u), 0.0, 1e-9 * f);
}

// Newton's third law on the drum through the whole step: with a prism and
// lifters turning, the bed's angular momentum about the axis (orbit and
// spin) changes by what gravity and the drum's contacts apply, the drum's
// torque being the bed's on it with the sign turned (the normal forces on
// facets and lifters have moments; leaving them out fails this by far).
// Pair contacts cancel to overlap / radius (the torque arms are radii).
TEST(DrumShape, DrumTorqueIsTheBedsAngularMomentumChange) {
  test::ThreadLimit one(1);
  for (int facets : {0, 7}) {
    Lifters L;
    L.count = 3;
    L.height = 0.004;
    L.width = 0.002;
    L.angle = 20.0 * pi / 180.0;
    L.offset = 0.4;
    test::Bed b = test::shaped_drum_bed(facets, L);
    Model& m = b.model;
    State& s = b.state;
    advance(m, s, 2000);  // under way: the bed on the lifters and the wall
    const Drum& d = *m.drum;
    const Particles& p = s.particles;
    auto momentum = [&] {
      double l = 0.0;
      for (size_t i = 0; i < p.size(); ++i) {
        const double dx = p.x[i] - d.centre_x, dy = p.y[i] - d.centre_y;
        l += p.mass[i] * (dx * p.vy[i] - dy * p.vx[i]) + p.spin(i).z / p.inv_inertia[i];
      }
      return l;
    };
    double impulse = 0.0, scale = 0.0;
    int lifter_contacts = 0;
    const double l0 = momentum();
    for (int k = 0; k < 4000; ++k) {
      double gravity = 0.0;
      for (size_t i = 0; i < p.size(); ++i)
        gravity += p.mass[i] * ((p.x[i] - d.centre_x) * m.gravity.y - (p.y[i] - d.centre_y) * m.gravity.x);
      if (k % 500 == 0)
        for (const WallContact& w : contact_forces(m, s).walls) lifter_contacts += w.wall == drum_wall_index(m) + 3;
      advance(m, s, 1);
      double drum = 0.0;
      for (const DrumLoad& l : s.drum_load) drum += l.axial_torque;
      impulse += m.time_step * (gravity - drum);
      scale += m.time_step * std::fabs(drum);
    }
    EXPECT_GT(lifter_contacts, 8) << "the lifters should carry some of the bed";
    EXPECT_NEAR(momentum() - l0, impulse, 2e-3 * scale) << facets << " facets";
  }
}

// Bad shapes: one-line FILE:LINE: key errors.
const std::string lifters_text = "\n[drum.lifters]\ncount = 4\nheight = 0.002\nwidth = 0.001\n\n[fill]";
std::string with_lifters(const std::string& from, const std::string& to) {
  return test::edited(test::edited(test::capped_drum, "\n[fill]", lifters_text), from, to);
}

TEST(DrumShape, ScenarioWithAPrismAndLiftersLoadsAndRuns) {
  std::string text =
      test::edited(test::capped_drum, "cap_material = \"rubber\"\n", "cap_material = \"rubber\"\nfacets = 8\n");
  text = test::edited(text, "\n[fill]", lifters_text);
  Scenario sc = parse_scenario(text, "shaped.toml");
  ASSERT_TRUE(sc.model().drum);
  EXPECT_EQ(sc.model().drum->facets, 8);
  EXPECT_EQ(sc.model().drum->lifters.count, 4);
  EXPECT_DOUBLE_EQ(sc.model().drum->lifters.height, 0.002);
  prepare(sc.model(), sc.state);
  size_t near = 0;  // particles keeping drum histories (sim/drum_slots.hpp): six each with a shape
  for (int32_t k : sc.state.drum_slot) near += k >= 0;
  EXPECT_GT(near, 0u);
  EXPECT_EQ(sc.state.drum_history.size(), 6 * near);
  advance(sc.model(), sc.state, 100);
}

TEST(DrumShape, BadShapesAreKeyErrors) {
  const std::string lifters = test::edited(test::capped_drum, "\n[fill]", lifters_text);
  const int height_line = test::line_of(lifters, "height = 0.002");
  test::expect_scenario_error(
      with_lifters("height = 0.002", "height = 0.01"), "bad.toml",
      {"bad.toml:" + std::to_string(height_line) + ":", "drum.lifters.height", "below the radius"});
  test::expect_scenario_error(with_lifters("height = 0.002", "height = 0.012"), "bad.toml",
                              {"drum.lifters.height", "below the radius"});
  test::expect_scenario_error(with_lifters("width = 0.001", "width = 0.02"), "bad.toml",
                              {"drum.lifters.width", "do not fit"});
  test::expect_scenario_error(with_lifters("count = 4", "count = 0"), "bad.toml", {"drum.lifters.count"});
  test::expect_scenario_error(with_lifters("count = 4", "count = 30"), "bad.toml",
                              {"drum.lifters.count", "touch two at once"});
  test::expect_scenario_error(with_lifters("width = 0.001", "width = 0.001\nangle = 75.0"), "bad.toml",
                              {"drum.lifters.angle", "[-60, 60]"});
  test::expect_scenario_error(with_lifters("width = 0.001", "width = 0.001\ntilt = 5.0"), "bad.toml",
                              {"drum.lifters.tilt"});
  const std::string prism = "cap_material = \"rubber\"\n";
  test::expect_scenario_error(test::edited(test::capped_drum, prism, prism + "facets = 2\n"), "bad.toml",
                              {"drum.facets", "from 3"});
  test::expect_scenario_error(test::edited(test::capped_drum, prism, prism + "facets = 40\n"), "bad.toml",
                              {"drum.facets", "two diameters"});
}

}  // namespace
}  // namespace drumdem
