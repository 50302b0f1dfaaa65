// Rough drum walls (src/boundary/wall_layer.hpp): beads fixed to the wall
// turn with the drum exactly; their loads on the drum obey Newton's third
// law; a disc in a pocket between two beads of a tilted wall stays below the
// pocket's angle and rolls out above it; bad layers are one-line errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <numbers>

#include "boundary/wall_layer.hpp"
#include "io/checkpoint.hpp"
#include "io/run_reader.hpp"
#include "scenario/scenario.hpp"
#include "sim/contact_forces.hpp"
#include "sim/drum_slots.hpp"
#include "sim/step.hpp"
#include "support/scenario_texts.hpp"

namespace drumdem {
namespace {

constexpr double pi = std::numbers::pi;
const std::string fill =
    "[fill]\nregion = \"drum\"\nfractions = [[0.003, 1.0]]\ncount = 60\nmaterial = \"glass\"\nseed = 3\n";

Scenario rough_bed(const std::string& particles) {
  return parse_scenario(test::edited(test::rough_drum_2d, "PARTICLES", particles), "rough.toml");
}

// Settled on the turning layer: 60 discs after 12000 steps (0.3 s: the drum 0.5 rad on).
struct Turned {
  Scenario sc = rough_bed(fill);
  Model model = sc.stages.front().model;
  State state;
  Turned() {
    state = sc.state;
    prepare(model, state);
    advance(model, state, 12000);
  }
};
const Turned& turned() {
  static const Turned t;
  return t;
}

TEST(WallLayer, BeadsTurnWithTheDrumExactly) {
  const Turned& t = turned();
  const Drum& d = *t.model.drum;
  const WallLayer& L = d.wall_layer;
  ASSERT_EQ(L.size(), 146u);  // floor(2 pi 0.098 / 0.0042)
  ASSERT_GT(t.state.drum_angle, 0.4);
  const Particles& p = t.state.particles;
  const double rc = d.radius - L.radius, omega = 2.0;
  size_t beads = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (!p.fixed(i)) continue;
    ++beads;
    const int k = p.id[i] - L.first_id;
    const double theta = 2.0 * pi * k / double(L.size()) + t.state.drum_angle;  // site k at angle 2 pi k / n
    EXPECT_NEAR(p.x[i], d.centre_x + rc * std::cos(theta), 4e-16) << "bead " << k;
    EXPECT_NEAR(p.y[i], d.centre_y + rc * std::sin(theta), 4e-16) << "bead " << k;
    EXPECT_NEAR(p.vx[i], -omega * rc * std::sin(theta), 1e-15);
    EXPECT_NEAR(p.vy[i], omega * rc * std::cos(theta), 1e-15);
    EXPECT_EQ(p.wz[i], omega);
    EXPECT_EQ(p.radius[i], 0.002);
  }
  EXPECT_EQ(beads, L.size());
  // The bed rides on the beads, not on the smooth wall between them.
  const ContactForces c = contact_forces(t.model, t.state);
  int on_beads = 0;
  for (const PairContact& k : c.pairs) on_beads += p.fixed(k.i) != p.fixed(k.j);
  EXPECT_GT(on_beads, 8);
  EXPECT_TRUE(c.walls.empty());
}

TEST(WallLayer, DrumLoadIsMinusWhatTheBedGetsFromTheBeads) {
  const Turned& t = turned();
  const Model& m = t.model;
  const Drum& d = *m.drum;
  const Particles& p = t.state.particles;
  const ContactForces c = contact_forces(m, t.state);
  ASSERT_TRUE(c.walls.empty());
  // Each bead contact's force on the bed particle and its torque about the axis
  // (its moment about the particle's centre, arm r_b n toward the bead, included).
  Vec3 force;
  double torque = 0.0;
  for (const PairContact& k : c.pairs) {
    if (p.fixed(k.i) == p.fixed(k.j)) continue;
    const bool bed_first = !p.fixed(k.i);
    const int32_t b = bed_first ? k.i : k.j;
    const Vec3 on_i = -k.normal_force * k.normal + k.tangential;
    const Vec3 f = bed_first ? on_i : -1.0 * on_i;
    const Vec3 ft = bed_first ? k.tangential : -1.0 * k.tangential;
    const Vec3 to_bead = bed_first ? k.normal : -1.0 * k.normal;
    const Vec3 arm{p.x[b] - d.centre_x, p.y[b] - d.centre_y, 0.0};
    force += f;
    torque += cross(arm, f).z + cross(p.radius[b] * to_bead, ft).z;
  }
  const double scale = norm(c.drum_force);
  ASSERT_GT(scale, 1e-3);  // about the bed's weight (60 discs of 3 mm glass: 8.7e-3 N)
  EXPECT_NEAR(c.drum_force.x, -force.x, 1e-12 * scale);
  EXPECT_NEAR(c.drum_force.y, -force.y, 1e-12 * scale);
  EXPECT_NEAR(c.drum_axial_torque, -torque, 1e-12 * scale * d.radius);
  EXPECT_GT(std::fabs(c.drum_axial_torque), 1e-3 * scale * d.radius);  // the bed is lifted: a torque

  // The step applies them: the bed's momentum change is dt (its weight - the
  // drum's load), and the step's per-bead loads sum to the monitors' figure.
  State s = t.state;
  Vec3 p0, weight;
  for (size_t i = 0; i < p.size(); ++i)
    if (!p.fixed(i)) p0 += p.mass[i] * p.velocity(i), weight += p.mass[i] * m.gravity;
  advance(m, s, 1);
  Vec3 p1, load;
  double axial = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (s.particles.fixed(i)) {
      const DrumLoad* l = drum_load_of(s, i);  // every wall bead has a drum slot
      ASSERT_NE(l, nullptr) << "wall bead " << i;
      load += Vec3{l->fx, l->fy, l->fz};
      axial += l->axial_torque;
    } else {
      p1 += s.particles.mass[i] * s.particles.velocity(i);
    }
  }
  EXPECT_NEAR(load.x, c.drum_force.x, 1e-12 * scale);
  EXPECT_NEAR(load.y, c.drum_force.y, 1e-12 * scale);
  EXPECT_NEAR(axial, c.drum_axial_torque, 1e-12 * scale * d.radius);
  const Vec3 rate = (1.0 / m.time_step) * (p1 - p0) - weight;
  EXPECT_NEAR(rate.x, -c.drum_force.x, 1e-9 * scale);
  EXPECT_NEAR(rate.y, -c.drum_force.y, 1e-9 * scale);
}

// A 5 mm disc in the pocket between beads k and k+1 near the bottom, gravity
// tilted by `tilt` towards bead k+1; the drum at rest. Returns how far the
// disc has moved after 0.3 s. The pocket holds it while gravity stays inside
// the cone of its two contact normals: tilt below alpha, sin alpha = (c/2)/(R + r)
// with c the beads' centre distance (a disc pivots over the downhill bead
// above it, friction or not).
double pocket_move(double tilt, double& alpha) {
  const double R = 0.1, r = 0.002, s = 0.0042, rs = 0.005, cx = 0.01, cy = -0.02;
  const double rc = R - r;
  const int n = static_cast<int>(std::floor(2.0 * pi * rc / s));
  const int k = static_cast<int>(std::floor(0.75 * n - 0.5));
  const double theta = 2.0 * pi * (k + 0.5) / n;  // the pocket's middle
  const double chord = 2.0 * rc * std::sin(pi / n);
  alpha = std::asin(0.5 * chord / (rs + r));
  const double h = std::sqrt((rs + r) * (rs + r) - 0.25 * chord * chord);
  const double at = rc * std::cos(pi / n) - h;  // the disc's centre, from the axis along the pocket's radial
  const Vec3 u{std::cos(theta), std::sin(theta), 0.0}, t{-std::sin(theta), std::cos(theta), 0.0};
  const Vec3 g = 9.81 * (std::cos(tilt) * u + std::sin(tilt) * t);
  std::string text = test::edited(test::rough_drum_2d, "gravity = [0.0, -9.81, 0.0]",
                                  fmt::format("gravity = [{:.17g}, {:.17g}, 0.0]", g.x, g.y));
  text = test::edited(text, "drum_speed = 2.0", "drum_speed = 0.0");
  text =
      test::edited(text, "PARTICLES",
                   fmt::format("[[particle]]\nposition = [{:.17g}, {:.17g}, 0.0]\nradius = {}\nmaterial = \"glass\"\n",
                               cx + at * u.x, cy + at * u.y, rs));
  const Scenario sc = parse_scenario(text, "pocket.toml");
  const Model& m = sc.stages.front().model;
  State st = sc.state;
  prepare(m, st);
  size_t disc = 0;
  while (st.particles.fixed(disc)) ++disc;
  const Vec3 x0 = st.particles.position(disc);
  advance(m, st, static_cast<int64_t>(0.3 / m.time_step));
  return norm(st.particles.position(disc) - x0);
}

TEST(WallLayer, PocketHoldsADiscBelowItsAngleAndReleasesItAbove) {
  double alpha = 0.0;
  const double below = pocket_move(0.0, alpha);
  EXPECT_NEAR(alpha * 180.0 / pi, 17.531, 0.001);  // asin(0.098 sin(pi / 146) / 0.007)
  EXPECT_LT(below, 1e-4);                          // 2 % of the radius: the contacts' compression
  EXPECT_LT(pocket_move(alpha - 3.0 * pi / 180.0, alpha), 2.5e-4);
  EXPECT_GT(pocket_move(alpha + 3.0 * pi / 180.0, alpha), 0.0042);  // out, over the bead and on
}

TEST(WallLayer, RandomLayerIsClearAndSeeded) {
  const std::string random_layer = "diameter = 0.004\nmaterial = \"bead\"\ncount = 100\nseed = 7\n";
  const Scenario a = parse_scenario(
      test::edited(
          test::edited(test::rough_drum_2d, "diameter = 0.004\nmaterial = \"bead\"\nspacing = 0.0042\n", random_layer),
          "PARTICLES", fill),
      "random.toml");
  const WallLayer& L = a.model().drum->wall_layer;
  ASSERT_EQ(L.size(), 100u);
  EXPECT_EQ(wall_layer_overlap(*a.model().drum, 2, L), "");
  for (size_t k = 0; k < L.size(); ++k) EXPECT_NEAR(std::hypot(L.x[k], L.y[k]), 0.098, 1e-15);
  const WallLayer again = random_wall_layer(*a.model().drum, 2, 0.002, 100, 7);
  EXPECT_EQ(again.x, L.x);
  EXPECT_NE(random_wall_layer(*a.model().drum, 2, 0.002, 100, 8).x, L.x);
}

std::string file_bytes(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(WallLayer, CheckpointResumesBitForBit) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / fmt::format("wall_layer_{}", ::getpid());
  std::filesystem::create_directories(dir);
  const Turned& t = turned();
  State a = t.state;
  write_checkpoint(dir / "a.ckpt", a);
  State b;
  read_checkpoint(dir / "a.ckpt", b);
  for (int chunk = 0; chunk < 3; ++chunk) {
    advance(t.model, a, 300);
    advance(t.model, b, 300);
  }
  EXPECT_EQ(a.particles.x, b.particles.x);
  EXPECT_EQ(a.particles.vy, b.particles.vy);
  EXPECT_EQ(a.particles.wz, b.particles.wz);
  EXPECT_EQ(a.particles.inv_mass, b.particles.inv_mass);
  write_checkpoint(dir / "a2.ckpt", a);
  write_checkpoint(dir / "b2.ckpt", b);
  EXPECT_EQ(file_bytes(dir / "a2.ckpt"), file_bytes(dir / "b2.ckpt"));
  std::filesystem::remove_all(dir);
}

// A frame's bed: the beads left out, a bed particle's contact with one a
// drum-wall contact at the contact point (what drumdem analyze reads).
TEST(WallLayer, BedFrameTurnsBeadContactsIntoWallContacts) {
  Frame f;
  f.particles.add({0.0, -0.095, 0.0}, {0.1, 0.0, 0.0}, {}, 0.003, 2500, 0);  // bed, id 0
  f.particles.add({0.0, -0.090, 0.0}, {}, {}, 0.003, 2500, 0);               // bed, id 1
  f.particles.add({0.0, -0.1, 0.0}, {}, {}, 0.002, 2500, 1);                 // bead, id 2
  for (int k = 0; k < 3; ++k) f.particles.id[k] = k;
  f.wall_layer = {0, 0, 1};
  f.pairs = {{0, 1, 1.0, {0.1, 0.0, 0.0}, 1e-3}, {2, 0, 2.0, {0.0, 0.3, 0.0}, 2e-4}};
  FrameModel m;  // no plane walls: the drum wall is surface 0
  m.drum = FrameModel::Drum{0.0, 0.0, 0.1, 0.0, 0.0, false};
  const Frame b = bed_frame(f, m);
  ASSERT_EQ(b.particles.size(), 2u);
  EXPECT_EQ(b.particles.id, (std::vector<int32_t>{0, 1}));
  ASSERT_EQ(b.pairs.size(), 1u);
  ASSERT_EQ(b.walls.size(), 1u);
  const Frame::Wall& w = b.walls[0];
  EXPECT_EQ(w.particle, 0);
  EXPECT_EQ(w.wall, m.drum_wall());
  EXPECT_EQ(w.normal_force, 2.0);
  EXPECT_EQ(w.tangential.y, -0.3);  // on the bed particle: minus the bead's
  EXPECT_NEAR(w.point.y, -0.095 - (0.003 - 1e-4), 1e-15);
  EXPECT_TRUE(b.wall_layer.empty());
}

TEST(WallLayer, BadLayersAreOneLineErrors) {
  const std::string base = test::edited(test::rough_drum_2d, "PARTICLES", fill);
  const auto with = [&](const std::string& from, const std::string& to) { return test::edited(base, from, to); };
  const std::string zero = with("diameter = 0.004", "diameter = 0.0");
  test::expect_scenario_error(
      zero, "bad.toml",
      {"bad.toml:" + std::to_string(test::line_of(zero, "diameter = 0.0")) + ":", "drum.wall_layer.diameter", "> 0"});
  test::expect_scenario_error(with("diameter = 0.004", "diameter = 0.2"), "bad.toml",
                              {"drum.wall_layer.diameter", "below the drum's radius"});
  const std::string close = with("spacing = 0.0042", "spacing = 0.0039");
  test::expect_scenario_error(close, "bad.toml",
                              {"bad.toml:" + std::to_string(test::line_of(close, "spacing = 0.0039")) + ":",
                               "drum.wall_layer.spacing", "below the beads' diameter"});
  // Three beads round a small drum: 1.09 diameters apart along the arc, 0.9 in a straight line.
  std::string tight = with("radius = 0.1\n", "radius = 0.092\n");
  tight = test::edited(tight, "diameter = 0.004\nmaterial = \"bead\"\nspacing = 0.0042",
                       "diameter = 0.09\nmaterial = \"bead\"\nspacing = 0.09");
  test::expect_scenario_error(tight, "bad.toml", {"drum.wall_layer.spacing", "overlaps itself", "beads 0 and 1"});
  test::expect_scenario_error(with("spacing = 0.0042", "count = 1000"), "bad.toml",
                              {"drum.wall_layer.count", "overlaps itself", "no place"});
  test::expect_scenario_error(with("spacing = 0.0042", "spacing = 0.0042\ncount = 10"), "bad.toml",
                              {"drum.wall_layer.spacing", "or count must be given (one"});
  test::expect_scenario_error(
      with("material = \"glass\"\n\n[drum.wall_layer]", "material = \"glass\"\nfacets = 12\n\n[drum.wall_layer]"),
      "bad.toml", {"drum.wall_layer", "faceted drum"});
  test::expect_scenario_error(with("spacing = 0.0042", "spacing = 0.0042\nheight = 1"), "bad.toml",
                              {"drum.wall_layer.height"});
}

}  // namespace
}  // namespace drumdem
