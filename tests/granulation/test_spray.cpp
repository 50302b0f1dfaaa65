// Spray zones: [[spray]] parsing and its errors; wetting by eq 6.1 in the
// cone, drying by eq 6.4 out of it, the tilt of eq 6.7, the depth model
// (second eq 6.8) shadowing a particle behind another.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "granulation/granulation.hpp"
#include "granulation/wetting.hpp"
#include "io/checkpoint.hpp"
#include "sim/step.hpp"
#include "support/scenario_texts.hpp"

namespace drumdem {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

std::string with_spray(const std::string& table = test::table62_spray) { return test::wet_capped_drum(table); }

void expect_spray_error(const std::string& from, const std::string& to, std::initializer_list<std::string> fragments) {
  const std::string text = test::edited(with_spray(), from, to);
  std::vector<std::string> f(fragments);
  // The message names the line of its key within the [[spray]] table.
  const std::string key = f.front().substr(f.front().find('.') + 1);
  const size_t table = text.find("[[spray]]");
  const size_t at = text.find("\n" + key + " =", table);
  ASSERT_NE(at, std::string::npos) << key;
  f.push_back(fmt::format("spray.toml:{}: key", 1 + std::count(text.begin(), text.begin() + at + 1, '\n')));
  try {
    parse_scenario(text, "spray.toml");
    ADD_FAILURE() << "no error; expected " << f.front();
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    for (const auto& s : f) EXPECT_NE(msg.find(s), std::string::npos) << "missing '" << s << "' in: " << msg;
  }
}

TEST(SprayScenario, TableGivesTheThesisCone) {
  const Scenario sc = parse_scenario(with_spray(), "spray.toml");
  ASSERT_EQ(sc.model().sprays.size(), 1u);
  const Spray& sp = sc.model().sprays[0];
  // Eq 6.7 with thesis decision 8: the axis along (sin b, -cos b, 0).
  EXPECT_NEAR(sp.axis.x, std::sin(50.0 * deg), 1e-15);
  EXPECT_NEAR(sp.axis.y, -std::cos(50.0 * deg), 1e-15);
  EXPECT_EQ(sp.axis.z, 0.0);
  EXPECT_NEAR(sp.cone_angle, 80.0 * deg, 1e-15);
  EXPECT_NEAR(sp.slant(), 0.0075 / std::cos(40.0 * deg), 1e-15);  // thesis decision 9
  EXPECT_EQ(sp.wetting_time, 1.0);                                // thesis decision 10 defaults
  EXPECT_EQ(sp.bond_drying_time, 1.0);
  EXPECT_EQ(sp.start, 0.4);
  EXPECT_TRUE(std::isinf(sp.stop));
  EXPECT_EQ(sp.model, WettingModel::thesis);
  // Every stage's model has it.
  for (const StageSpec& st : sc.stages) EXPECT_EQ(st.model.sprays.size(), 1u);
}

TEST(SprayScenario, AxisVectorIsNormalised) {
  const Scenario sc = parse_scenario(test::edited(with_spray(), "tilt = 50.0", "axis = [0.0, -2.0, 0.0]"), "s.toml");
  EXPECT_EQ(sc.model().sprays[0].axis.y, -1.0);
}

TEST(SprayScenario, BadInputNamesLineAndKey) {
  expect_spray_error("source = [0.0, 0.002, 0.002]", "source = [0.0, 0.012, 0.002]",
                     {"spray[0].source", "outside the drum"});
  expect_spray_error("source = [0.0, 0.002, 0.002]", "source = [0.0, 0.002, 0.005]",
                     {"spray[0].source", "outside the drum's length"});
  expect_spray_error("max_energy = 1.0", "max_energy = -1.0", {"spray[0].max_energy", "must be > 0"});
  expect_spray_error("max_dry_time = 0.157", "max_dry_time = 0.157\nwetting_time = 0.0",
                     {"spray[0].wetting_time", "must be a finite number > 0"});
  expect_spray_error("max_dry_time = 0.157", "max_dry_time = 0.157\nbond_drying_time = 0.0",
                     {"spray[0].bond_drying_time", "> 0"});
  expect_spray_error("max_dry_time = 0.157", "max_dry_time = 0.0", {"spray[0].max_dry_time", "> 0"});
  expect_spray_error("dry_out_factor = 5.0", "dry_out_factor = 0.5", {"spray[0].dry_out_factor", ">= 1"});
  expect_spray_error("cone_angle = 80.0", "cone_angle = 180.0", {"spray[0].cone_angle", "(0, 180)"});
  expect_spray_error("tilt = 50.0", "tilt = 50.0\naxis = [1.0, 0.0, 0.0]", {"spray[0].axis", "give one"});
  expect_spray_error("start = 0.4", "start = 0.4\nstop = 0.3", {"spray[0].stop", "later than start"});
  expect_spray_error("start = 0.4", "start = 0.4\nmodel = \"drops\"", {"spray[0].model", "not a wetting model"});
  expect_spray_error("start = 0.4", "start = 0.4\nmodel = \"depth\"", {"spray[0].model", "penetration_depth"});
  expect_spray_error("start = 0.4", "start = 0.4\npenetration_depth = 1e-3", {"spray[0].penetration_depth", "depth"});
  expect_spray_error("start = 0.4", "start = 0.4\nnozzle = 1", {"spray[0].nozzle", "not a known key"});
}

// A spray of Table 6.2 and particles held at fixed points.
struct HeldParticles {
  Model m;
  State s;
  Spray sp;
  explicit HeldParticles(double wetting_time = 1.0) {
    sp.source = {0.0, 0.0, 0.0};
    sp.axis = {std::sin(50.0 * deg), -std::cos(50.0 * deg), 0.0};
    sp.cone_angle = 80.0 * deg;
    sp.height = 0.0075;
    sp.max_energy = 1.0;
    sp.dry_out_factor = 5.0;
    sp.max_dry_time = 0.157;
    sp.wetting_time = wetting_time;
    m.sprays = {sp};
    m.time_step = 1e-4;
  }
  void add(Vec3 x) { s.particles.add(x, {}, {}, 1.25e-4, 2440.0, 0); }
  void steps(int n) {
    for (int k = 0; k < n; ++k) {
      update_wetting(m, s, m.time_step);
      s.time += m.time_step;
    }
  }
};

TEST(Wetting, HeldInTheConeFollowsEq61) {
  HeldParticles h(0.02);  // a wetting time of 20 ms: the curve saturates within the test
  const Vec3 a = h.sp.axis;
  Vec3 e{-a.y, a.x, 0.0};  // perpendicular to the axis, in the x-y plane
  const double fractions[] = {0.1, 0.5, 0.9};
  for (double f : fractions) h.add(f * 0.0075 * a);     // on the axis
  h.add(0.006 * a + 0.006 * std::tan(39.0 * deg) * e);  // near the cone's edge
  h.add(Vec3{0.0, 0.0, 0.002} + 0.004 * a);             // off the x-y plane
  std::vector<double> dist;
  for (size_t i = 0; i < h.s.particles.size(); ++i) dist.push_back(norm(h.s.particles.position(i)));
  const double sm = 0.0075 / std::cos(40.0 * deg);
  for (int n : {1, 10, 100, 400}) {
    h.steps(n);
    const double ts = h.s.wetting.spray_time[0];
    for (size_t i = 0; i < dist.size(); ++i) {
      const double expected = 1.0 * std::exp(-dist[i] / sm) * (1.0 - std::exp(-ts / 0.02));
      EXPECT_NEAR(h.s.particles.wet_surface_energy[i], expected, 1e-6 * expected) << i;
      EXPECT_EQ(h.s.wetting.inside[i], 0);
    }
  }
  EXPECT_NEAR(h.s.wetting.spray_time[0], 511 * 1e-4, 1e-12);
  EXPECT_NEAR(h.s.wetting.residence[0], 511 * 1e-4, 1e-12);
  EXPECT_EQ(h.s.wetting.passes[0], 1);
}

TEST(Wetting, OutsideTheConeNothing) {
  HeldParticles h;
  const Vec3 a = h.sp.axis;
  const Vec3 e{-a.y, a.x, 0.0};
  h.add(0.006 * a + 0.006 * std::tan(41.0 * deg) * e);  // just beyond the half angle
  h.add(0.0076 * a);                                    // beyond the cone's height
  h.add(-0.001 * a);                                    // behind the source
  h.add({-0.006 * a.x, 0.006 * a.y, 0.0});              // where the opposite tilt (B.2.5's sign) would put the cone
  h.steps(50);
  for (size_t i = 0; i < h.s.particles.size(); ++i) {
    EXPECT_EQ(h.s.particles.wet_surface_energy[i], 0.0) << i;
    EXPECT_EQ(h.s.wetting.inside[i], -1) << i;
    EXPECT_EQ(h.s.wetting.spray_time[i], 0.0) << i;
  }
}

TEST(Wetting, TiltPutsTheConeWhereEq67Says) {
  // Eq 6.7 maps a point to x' = x cos b + y sin b, y' = -x sin b + y cos b;
  // the thesis's cone points along -y' from the source. A point 5 mm along
  // -y' in the turned frame is, back in the drum's frame, (5 sin b, -5 cos b) mm.
  HeldParticles h;
  const double b = 50.0 * deg;
  const Vec3 turned{0.0, -0.005, 0.0};
  const Vec3 drum{turned.x * std::cos(b) - turned.y * std::sin(b), turned.x * std::sin(b) + turned.y * std::cos(b),
                  0.0};
  EXPECT_NEAR(drum.x, 0.005 * std::sin(b), 1e-15);
  const ConePoint c = locate(h.sp, PeriodicImage{}, drum);
  EXPECT_TRUE(c.inside);
  EXPECT_NEAR(c.height, 0.005, 1e-15);
  EXPECT_FALSE(locate(h.sp, PeriodicImage{}, {0.0, -0.005, 0.0}).inside);  // 50 degrees off the axis
  EXPECT_FALSE(locate(h.sp, PeriodicImage{}, {-drum.x, drum.y, 0.0}).inside);
}

TEST(Wetting, MovedOutItDriesByEq64) {
  HeldParticles h(0.01);
  h.add(0.004 * h.sp.axis);
  h.steps(200);
  const double g0 = h.s.particles.wet_surface_energy[0];
  ASSERT_GT(g0, 0.0);
  h.s.particles.x[0] = h.s.particles.y[0] = 0.02;  // out of the cone
  const double tds = g0 / 1.0 * 0.157;             // eq 6.3
  const int total = static_cast<int>(std::ceil(tds / 1e-4));
  for (int k = 1; k <= total + 2; ++k) {
    h.steps(1);
    const double tso = k * 1e-4;
    const double expected = tso < tds - 1e-12 ? g0 * (1.0 + std::exp(-tso / tds)) : 0.0;
    if (std::fabs(tso - tds) < 1e-9) continue;  // the step that reaches t_ds exactly
    EXPECT_NEAR(h.s.particles.wet_surface_energy[0], expected, 1e-6 * std::max(expected, 1e-30)) << k;
  }
  EXPECT_EQ(h.s.particles.wet_surface_energy[0], 0.0);
  EXPECT_EQ(h.s.wetting.spray[0], -1);
  EXPECT_EQ(h.s.wetting.spray_time[0], 0.0);
}

TEST(Wetting, ReentryKeepsSprayTimeAndTheHigherEnergy) {
  HeldParticles h(0.01);
  h.add(0.003 * h.sp.axis);
  h.steps(20);
  const double near_energy = h.s.particles.wet_surface_energy[0];
  h.s.particles.x[0] = h.s.particles.y[0] = 0.02;
  h.steps(5);
  // Back in, farther from the source: the spray time goes on from 20 steps;
  // the farther point's energy is lower, so the particle keeps its own.
  const Vec3 far = 0.007 * h.sp.axis;
  h.s.particles.x[0] = far.x;
  h.s.particles.y[0] = far.y;
  h.steps(1);
  EXPECT_NEAR(h.s.wetting.spray_time[0], 21e-4, 1e-15);
  const double far_energy = std::exp(-0.007 / h.sp.slant()) * (1.0 - std::exp(-21e-4 / 0.01));
  ASSERT_LT(far_energy, near_energy);
  EXPECT_EQ(h.s.particles.wet_surface_energy[0], near_energy);
  EXPECT_EQ(h.s.wetting.passes[0], 2);
  h.steps(30);
  const double later = std::exp(-0.007 / h.sp.slant()) * (1.0 - std::exp(-51e-4 / 0.01));
  ASSERT_GT(later, near_energy);
  EXPECT_NEAR(h.s.particles.wet_surface_energy[0], later, 1e-6 * later);
}

TEST(Wetting, SprayOnlyBetweenStartAndStop) {
  HeldParticles h;
  h.m.sprays[0].start = 0.001;
  h.m.sprays[0].stop = 0.002;
  h.add(0.004 * h.sp.axis);
  h.steps(10);  // t < 1 ms
  EXPECT_EQ(h.s.particles.wet_surface_energy[0], 0.0);
  h.steps(10);
  EXPECT_GT(h.s.particles.wet_surface_energy[0], 0.0);
  EXPECT_NEAR(h.s.wetting.spray_time[0], 10e-4, 1e-12);
}

TEST(DepthModel, AParticleBehindAnotherIsShadowed) {
  HeldParticles h(0.01);
  h.m.sprays[0].model = WettingModel::depth;
  h.m.sprays[0].penetration_depth = 5e-4;
  const Vec3 a = h.sp.axis;
  const Vec3 e{-a.y, a.x, 0.0};
  const double r = 1.25e-4;
  h.add(0.004 * a);               // front
  h.add(0.0046 * a);              // straight behind it, 0.6 mm farther
  h.add(0.0046 * a + 0.002 * e);  // as far, but beside: nothing in front of it
  h.steps(30);
  const double t = 30e-4, rise = 1.0 - std::exp(-t / 0.01);
  std::vector<double> depth;
  spray_depths(h.m.sprays[0], PeriodicImage{}, h.s.particles, depth);
  EXPECT_EQ(depth[0], 0.0);
  EXPECT_NEAR(depth[1], 0.0006, 1e-12);  // (s_p - r) - (s_front - r)
  EXPECT_EQ(depth[2], 0.0);
  EXPECT_NEAR(h.s.particles.wet_surface_energy[0], rise, 1e-6 * rise);
  EXPECT_NEAR(h.s.particles.wet_surface_energy[1], std::exp(-0.0006 / 5e-4) * rise, 1e-6 * rise);
  EXPECT_NEAR(h.s.particles.wet_surface_energy[2], rise, 1e-6 * rise);
  (void)r;
}

// A run with a spray from its first instant: the capped drum's beads fall
// through the cone. Stopped, saved and resumed, it ends bit for bit where the
// uninterrupted run ends, wetting and bonds included.
TEST(Wetting, ResumedRunIsBitIdentical) {
  const std::string text = test::edited(with_spray(), "start = 0.4", "wetting_time = 1e-3");
  Scenario a = parse_scenario(text, "spray.toml");
  prepare(a.model(), a.state);
  State b_state = a.state;
  const Model& m = a.model();
  advance_granulation(m, a.state, 400, nullptr);
  const std::string file = ::testing::TempDir() + "granulation_resume.bin";
  write_checkpoint(file, a.state);
  State resumed;
  read_checkpoint(file, resumed);
  advance_granulation(m, a.state, 400, nullptr);
  advance_granulation(m, resumed, 400, nullptr);
  advance_granulation(m, b_state, 800, nullptr);
  int wet = 0;
  for (double g : a.state.particles.wet_surface_energy) wet += g > 0.0;
  EXPECT_GT(wet, 0) << "no particle passed through the spray";
  EXPECT_EQ(state_hash(resumed), state_hash(a.state));
  EXPECT_EQ(state_hash(b_state), state_hash(a.state));
  EXPECT_EQ(particle_hash(resumed.particles), particle_hash(b_state.particles));
  EXPECT_EQ(resumed.bonds.size(), b_state.bonds.size());
}

}  // namespace
}  // namespace drumdem
