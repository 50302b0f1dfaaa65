// The flow analyses on synthetic frames with known answers (issue 9):
// a rigid rotating bed, a planted 30 deg surface, a shear band of known
// depth, a sine tracer, planted avalanches, segregated and random labels,
// each regime's evidence, and the thesis's own regime numbers (4.1.1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "analysis/avalanches.hpp"
#include "analysis/bands.hpp"
#include "analysis/bed_surface.hpp"
#include "analysis/fields.hpp"
#include "analysis/mixing.hpp"
#include "analysis/regime.hpp"
#include "analysis/series.hpp"
#include "analysis/steady_state.hpp"
#include "analysis/tracers.hpp"
#include "analysis/wall_region.hpp"
#include "support/synthetic_frames.hpp"

namespace drumdem {
namespace {

constexpr double pi = std::numbers::pi;

// The drive torque of analyze's series: a smooth wall's normal force is
// radial (no moment), a lifter's face or a wall bead's is not: the whole
// reaction at the contact point turns the drum.
TEST(FlowAnalysis, DriveTorqueIncludesTheNormalForceOnLiftersAndBeads) {
  FrameModel m;
  m.drum = FrameModel::Drum{0.0, 0.0, 0.1, 0.0, 0.0, false};
  Frame f;
  f.drum_speed = 1.0;
  f.particles.add({0.09, 0.0, 0.0}, {}, {}, 0.005, 2500, 0);  // id 0
  f.particles.id[0] = 0;
  // Contact point above the centre: normal (0, 1), normal force 2 N, tangential 0.5 N along -x.
  Frame::Wall c{0, m.drum_wall() + 3, 2.0, {-0.5, 0.0, 0.0}, 1e-4, {0.09, 0.0049, 0.0}};
  f.walls = {c};
  const auto torque = [&]() { return frame_series(FrameView(f, m)).drive_torque; };
  // On the drum: N n - T = (0.5, 2): moment about the axis 0.09 * 2 - 0.0049 * 0.5; the drive torque is minus it.
  EXPECT_NEAR(torque(), -(0.09 * 2.0 - 0.0049 * 0.5), 1e-15);
  f.walls[0].wall = m.drum_wall();  // the smooth wall: the tangential force alone
  EXPECT_NEAR(torque(), -(-0.0049 * 0.5), 1e-15);
  f.walls[0].bead = true;  // a wall bead (bed_frame): the whole reaction again
  EXPECT_NEAR(torque(), -(0.09 * 2.0 - 0.0049 * 0.5), 1e-15);
}

TEST(FlowAnalysis, PlantedSurfaceAt30DegreesGivesRepose30) {
  const test::SyntheticBed b = test::synthetic_bed(30.0, 0.03, 1.0, test::rigid(1.0));
  const FrameView v(b.frame, b.model);
  const BedEnds e = bed_ends(v);
  ASSERT_TRUE(e.found);
  EXPECT_NEAR(e.chord_repose_deg, 30.0, 0.2);
  // The toe (anticlockwise drum: the lower left end) and its contact angle.
  EXPECT_NEAR(e.toe_x, b.toe_x, 1e-12);
  EXPECT_NEAR(e.toe_contact_angle_deg, std::atan2(b.cy - b.toe_y, b.cx - b.toe_x) * 180 / pi, 1e-9);
  EXPECT_NEAR(e.shoulder_contact_angle_deg, std::atan2(b.shoulder_y - b.cy, b.shoulder_x - b.cx) * 180 / pi, 1e-9);
  const FreeSurface s = free_surface(v, e);
  EXPECT_NEAR(s.angle_deg, 30.0, 0.2);
  EXPECT_LT(s.sagitta_ratio, 0.005);  // plane
  // The filling angle is half the bed's arc along the wall.
  EXPECT_NEAR(0.5 * e.arc, std::acos(0.03 / 0.075), 1e-9);
}

TEST(FlowAnalysis, ClockwiseDrumPutsTheToeOnTheRight) {
  test::SyntheticBed b = test::synthetic_bed(30.0, 0.03, -1.0, test::rigid(-1.0));
  // Mirror the bed in x about the drum centre: the surface now rises to the left.
  for (double& x : b.frame.particles.x) x = 2 * b.cx - x;
  for (double& vx : b.frame.particles.vx) vx = -vx;
  for (Frame::Wall& w : b.frame.walls) w.point.x = 2 * b.cx - w.point.x;
  const FrameView v(b.frame, b.model);
  const BedEnds e = bed_ends(v);
  ASSERT_TRUE(e.found);
  EXPECT_GT(e.toe_x, b.cx);
  EXPECT_NEAR(e.chord_repose_deg, 30.0, 0.2);
}

TEST(FlowAnalysis, RigidRotatingBedHasNoSlipNoActiveLayerNoRadialVelocity) {
  const double omega = 1.0;
  const test::SyntheticBed b = test::synthetic_bed(23.0, 0.02, omega, test::rigid(omega), omega);
  const FrameView v(b.frame, b.model);
  const BedEnds e = bed_ends(v);
  std::vector<WallSample> wall;
  wall_samples(v, e, 5e-3, wall);
  ASSERT_GT(wall.size(), 100u);
  const WallRegion w = wall_region(wall, omega, 0.1);
  for (const WallSample& s : wall) EXPECT_NEAR(s.slip_ratio, 1.0, 1e-12);
  EXPECT_NEAR(w.mid_arc_slip, 0.0, 1e-12);
  EXPECT_NEAR(w.toe_slip, 0.0, 1e-12);
  EXPECT_NEAR(w.shoulder_slip, 0.0, 1e-12);
  EXPECT_EQ(w.slip_arc_deg, 0.0);
  std::vector<BandSample> section;
  double r_s = 0;
  section_samples(v, e, 0.01, section, r_s);
  const CrossSection x = cross_section(section, r_s, v.radius, omega);
  for (const BandSample& s : section) EXPECT_NEAR(s.radial, 0.0, 1e-12);
  EXPECT_EQ(x.active_passive_ratio, 0.0);       // Parker: no change of sign
  EXPECT_NEAR(x.active_passive_ratio_ding, 0.0, 1e-12);  // Ding: solid-body rotation all through
  FieldGrid g(b.model, 30);
  g.add(v);
  using C = FieldGrid::Cell;
  for (size_t iy = 0; iy < g.cells(); ++iy)
    for (size_t ix = 0; ix < g.cells(); ++ix)
      if (g.at(ix, iy).count > 0) {
        EXPECT_NEAR(g.mean(&C::radial, ix, iy), 0.0, 1e-12);
      }
}

TEST(FlowAnalysis, FieldCellsAreNoNarrowerThanTheirMinimum) {
  // A square lattice of 2 mm discs fills pi/4 of the plane. A disc counts
  // whole in the cell of its centre, so cells of 0.75 mm (200 across the
  // drum) read up to pi / 0.5625 = 5.6 where a centre falls; cells of at
  // least 1.5 diameters (3 mm: 50 across) read the packing on average, and
  // one frame's cell at most the 2 x 2 centres that fit in it, 4 pi / 9.
  const test::SyntheticBed b = test::synthetic_bed(23.0, 0.02, 1.0, test::rigid(1.0));
  const FrameView v(b.frame, b.model);
  FieldGrid fine(b.model, 200), g(b.model, 200, 3e-3);
  EXPECT_EQ(fine.cells(), 200u);
  EXPECT_EQ(g.cells(), 50u);
  EXPECT_NEAR(g.cell_size(), 3e-3, 1e-15);
  fine.add(v);
  g.add(v);
  double fine_max = 0, g_max = 0, sum = 0;
  int inner = 0;
  for (size_t iy = 0; iy < fine.cells(); ++iy)
    for (size_t ix = 0; ix < fine.cells(); ++ix) fine_max = std::max(fine_max, fine.solid_fraction(ix, iy));
  for (size_t iy = 0; iy < g.cells(); ++iy)
    for (size_t ix = 0; ix < g.cells(); ++ix) {
      g_max = std::max(g_max, g.solid_fraction(ix, iy));
      // Cells well inside the bed: below the planted surface by 5 mm, 5 mm from the wall.
      const double dx = g.x(ix) - b.cx, dy = g.y(iy) - b.cy;
      if (dx * b.nx + dy * b.ny < -b.depth - 5e-3 && std::hypot(dx, dy) < b.radius - 5e-3) {
        sum += g.solid_fraction(ix, iy);
        ++inner;
      }
    }
  EXPECT_GT(fine_max, 1.5);
  ASSERT_GT(inner, 50);
  EXPECT_NEAR(sum / inner, pi / 4, 0.03);
  EXPECT_LE(g_max, 4 * pi / 9 + 1e-12);
}

TEST(FlowAnalysis, ShearBandOfKnownDepthGivesItsActivePassiveRatio) {
  const double omega = 1.0, R = 0.075, depth = 0.02;
  // Planted: the bed turns rigidly below r1; above, the velocity along the
  // chord falls linearly to zero at r0 and the cascade flows back above it.
  const double r0 = 0.043, r1 = 0.05;
  test::SyntheticBed probe = test::synthetic_bed(23.0, depth, omega, test::rigid(omega));
  const double ex = probe.ex, ey = probe.ey, ux = -probe.nx, uy = -probe.ny;  // u into the bed
  const auto velocity = [&](double x, double y) {
    const double r = (x - 0.077) * ux + (y - 0.077) * uy;
    if (r >= r1) return test::rigid(omega)(x, y);
    const double along = omega * r1 * (r - r0) / (r1 - r0);
    return std::pair{along * ex, along * ey};
  };
  const test::SyntheticBed b = test::synthetic_bed(23.0, depth, omega, velocity);
  const FrameView v(b.frame, b.model);
  const BedEnds e = bed_ends(v);
  std::vector<BandSample> section;
  double r_s = 0;
  section_samples(v, e, 0.01, section, r_s);
  EXPECT_NEAR(r_s, b.top_r, 1e-3);  // the top row of the section
  const CrossSection x = cross_section(section, r_s, R, omega);
  const double expected = (r0 - r_s) / (R - r0);
  EXPECT_NEAR(x.parker_r, r0, 0.05 * (r0 - r_s));
  EXPECT_NEAR(x.active_passive_ratio / expected, 1.0, 0.05);
  // Ding: solid-body rotation from r1 outwards (within a bin).
  EXPECT_NEAR(x.ding_r, r1, (R - r_s) / 20.0 + 1e-9);
}

TEST(FlowAnalysis, SineTracerPeriodWithinHalfAPercent) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 2e-4);
  const double a = 0.011, b = 2 * pi / 0.28, c = 1.2, d = 0.022;  // the thesis's 0.28 s circulation
  std::vector<double> t, x;
  for (int k = 0; k < 104; ++k) {  // 0.27 s sampled as the thesis's frames (2.6 ms)
    t.push_back(0.4 + 0.0026 * k);
    x.push_back(a * std::sin(b * t.back() + c) + d + noise(rng));
  }
  const SineFit f = fit_sine(t, x);
  EXPECT_NEAR(f.period() / 0.28, 1.0, 0.005);
  EXPECT_NEAR(f.a, a, 5e-4);
  EXPECT_NEAR(f.d, d, 5e-4);
}

TEST(FlowAnalysis, TracerOnAPeriodicAxisIsUnrolled) {
  test::SyntheticBed b = test::synthetic_bed(23.0, 0.02, 1.0, test::rigid(1.0));
  Tracers tr({0}, 0.0025, 5e-3);
  for (int k = 0; k < 10; ++k) {
    b.frame.time = 0.01 * k;
    b.frame.particles.z[0] = std::fmod(0.0009 * k, 0.0025);  // moving +z at 0.09 m/s through a 2.5 mm box
    const FrameView v(b.frame, b.model);
    tr.add(v, bed_ends(v));
  }
  const TracerTrack& k = tr.tracks()[0];
  EXPECT_NEAR(k.z.back(), 0.0081, 1e-12);
}

TEST(FlowAnalysis, PlantedAvalanchesAllFoundNoneExtra) {
  // The toe's angle grows at the drum speed and drops by A_k at t_k; noise
  // below the threshold makes no avalanche.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> noise(-0.04, 0.04);
  const std::vector<double> when{0.31, 0.52, 0.60, 0.93, 1.20, 1.41, 1.77};
  const std::vector<double> drop{1.5, 0.6, 2.2, 0.8, 1.1, 0.5, 1.9};
  std::vector<double> t, x;
  double level = 45.0;
  size_t next = 0;
  for (int k = 0; k <= 2000; ++k) {
    const double tk = 0.001 * k;
    if (next < when.size() && tk >= when[next]) level -= drop[next++];
    t.push_back(tk);
    x.push_back(level + 57.3 * 1.0 * tk + noise(rng));  // 1 rad/s = 57.3 deg/s
  }
  const std::vector<Avalanche> found = find_avalanches(t, x, 0.2);
  ASSERT_EQ(found.size(), when.size());
  for (size_t k = 0; k < when.size(); ++k) {
    EXPECT_NEAR(found[k].peak_time, when[k], 0.0025) << k;
    EXPECT_NEAR(found[k].amplitude(), drop[k] - 0.057, 0.1) << k;  // less the one-sample rise
  }
  EXPECT_NEAR(found[1].interval, when[1] - when[0], 0.003);
}

TEST(FlowAnalysis, SegregatedAndRandomLabelsGiveTheIndicesLimits) {
  const test::SyntheticBed b = test::synthetic_bed(23.0, 0.02, 1.0, test::rigid(1.0));
  const FrameView v(b.frame, b.model);
  const double cell = 8e-3;  // 16 particles
  const MixingIndices seg = mixing_indices(v, labels_by_half(v), cell);
  EXPECT_LT(seg.lacey, 0.1);
  EXPECT_LT(seg.entropy, 0.1);
  EXPECT_GT(seg.segregation_intensity, 0.45);  // sqrt(p q) = 0.5 for pure cells
  EXPECT_LT(double(seg.red_black_contacts) / double(b.frame.pairs.size()), 0.03);
  std::mt19937_64 rng(9);
  std::vector<int8_t> random(v.index_of_id.size());
  for (auto& l : random) l = static_cast<int8_t>(rng() % 2);
  const MixingIndices mixed = mixing_indices(v, random, cell);
  EXPECT_NEAR(mixed.lacey, 1.0, 0.15);
  EXPECT_GT(mixed.entropy, 0.9);
  EXPECT_LT(mixed.segregation_intensity, 0.2);  // sqrt(p q / n) = 0.125
  EXPECT_NEAR(mixed.red_black_fraction, 0.5, 0.05);
  // M(t) = 1 - exp(-r t): the rate comes back.
  std::vector<double> t, m;
  for (int k = 0; k < 50; ++k) t.push_back(0.1 * k), m.push_back(1.0 - std::exp(-0.8 * 0.1 * k));
  EXPECT_NEAR(mixing_rate(t, m), 0.8, 1e-6);
}

TEST(FlowAnalysis, EachRegimesEvidenceIsClassifiedRight) {
  RegimeEvidence rolling{0.4, 0.0, 0.002, 0.97, 0.98, 0.01, 0.5};
  EXPECT_EQ(classify_regime(rolling).name, "rolling");
  RegimeEvidence cascading = rolling;
  cascading.surface_sagitta_ratio = 0.06;
  EXPECT_EQ(classify_regime(cascading).name, "cascading");
  RegimeEvidence slumping = rolling;
  slumping.flowing_fraction = 0.2;
  EXPECT_EQ(classify_regime(slumping).name, "slumping");
  RegimeEvidence slipping = rolling;
  slipping.wall_slip_ratio = 0.1;
  slipping.flowing_fraction = 0.0;
  EXPECT_EQ(classify_regime(slipping).name, "slipping");
  RegimeEvidence cataracting = rolling;
  cataracting.airborne_fraction = 0.08;
  EXPECT_EQ(classify_regime(cataracting).name, "cataracting");
  RegimeEvidence centrifuging = cataracting;
  centrifuging.wall_coverage = 1.0;
  centrifuging.above_axis_wall_fraction = 0.45;
  EXPECT_EQ(classify_regime(centrifuging).name, "centrifuging");
  EXPECT_NE(classify_regime(centrifuging).rule.find("45 %"), std::string::npos);
}

TEST(FlowAnalysis, RegimeNumbersOfTheThesis) {
  // 4.1.1: eps ~71 deg, Theta ~23 deg, Theta_0 ~29 deg, f 30 %, Fr 0.0076, d 1 mm, D 0.15 m.
  const RegimeNumbers n = regime_numbers(0.075, std::sqrt(0.0076 * 9.81 / 0.075), 9.81, 0.001, 71.0, 23.0, 29.0,
                                         23.0, 29.0);
  EXPECT_NEAR(n.froude, 0.0076, 1e-12);
  EXPECT_NEAR(n.fill_fraction, 0.30, 0.005);            // eq 4.2
  EXPECT_NEAR(n.critical_wall_friction, 0.23, 0.005);   // eq 4.1: "approximately 0.23"
  EXPECT_NEAR(n.froude_slump_roll_mellmann, 0.0019, 0.00005);  // eq 4.3
  EXPECT_NEAR(n.froude_slump_roll_liu, 0.00032, 0.00001);      // eq 4.4
  EXPECT_NEAR(n.froude_roll_cataract, 0.070, 0.0005);          // eq 4.5
  EXPECT_NEAR(n.critical_speed, 11.5, 0.05);                   // eq 2.1 (3.3.4.2: 11.5 rad/s)
}

TEST(FlowAnalysis, SteadyStateFromARelaxingSeries) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<double> t, x;
  for (int k = 0; k < 600; ++k) {
    t.push_back(0.01 * k);
    x.push_back(23.6 + 20.0 * std::exp(-t.back() / 0.3) + noise(rng));
  }
  const SteadyState s = steady_state(t, x, 0.5);
  ASSERT_TRUE(s.found);
  EXPECT_NEAR(s.level, 23.6, 0.1);
  // 20 exp(-t/0.3) falls below the 0.5 deg band at t = 0.3 ln 40 = 1.1 s.
  EXPECT_NEAR(s.from, 1.1, 0.25);
  // A series still drifting (a bed turning as a solid body) has none.
  std::vector<double> ramp;
  for (size_t k = 0; k < t.size(); ++k) ramp.push_back(57.3 * t[k] + noise(rng));
  EXPECT_FALSE(steady_state(t, ramp, 0.5).found);
}

}  // namespace
}  // namespace drumdem
