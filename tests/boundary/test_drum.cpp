// Drum wall and end-cap contact (src/boundary/drum.hpp): the wall as the
// tangent plane at the contact point (thesis 3.2, B.2.2), the same kernels as
// a pair, and the load the particle puts on the drum.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "contact/law_registry.hpp"
#include "boundary/drum.hpp"
#include "model/model.hpp"
#include "state/particles.hpp"
#include "state/state.hpp"

namespace drumdem {
namespace {

constexpr double pi = std::numbers::pi;

Material glass() { return {"glass", 70e9, 0.3, 2650}; }
Material steel() { return {"steel", 210e9, 0.29, 7850}; }

double e_star(const Material& a, const Material& b) {
  return 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                (1 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
}
double hertz(double es, double r, double overlap) { return 4.0 / 3.0 * es * std::sqrt(r) * std::pow(overlap, 1.5); }

// Materials: 0 particle (glass), 1 drum wall (glass), 2 caps (steel).
Model drum_model(LawId law, DrumEnds ends, int dimension = 3) {
  Model m;
  m.dimension = dimension;
  m.materials = {glass(), glass(), steel()};
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b)
      m.set_pair(a, b, make_pair_params(m.materials[a], m.materials[b], {law_id<Hertz>, law}, 0.35, 0.0, 0.0));
  Drum d;
  d.centre_x = 0.1;
  d.centre_y = 0.2;
  d.radius = 0.075;
  d.length = 0.01;
  d.z_min = -0.002;
  d.ends = ends;
  d.material = 1;
  d.cap_material = 2;
  m.drum = d;
  m.time_step = 1e-7;
  return m;
}

constexpr double r0 = 1e-3;  // particle radius, m

Particles one_particle(Vec3 x) {
  Particles p;
  p.add(x, {}, {}, r0, 2650, 0);
  return p;
}

// Particle at polar angle theta, centre at distance rho from the axis.
Vec3 at(const Drum& d, double theta, double rho, double z) {
  return {d.centre_x + rho * std::cos(theta), d.centre_y + rho * std::sin(theta), z};
}

struct Result {
  Vec3 f, torque;
  DrumLoad load;
};

Result contact(const Model& m, double speed, const Particles& p, ContactHistory* h) {
  Result r;
  uint8_t active[drum_contact_count];  // as the step derives them
  for (int k = 0; k < drum_contact_count; ++k) active[k] = h[k].normal_force != 0.0 || h[k].max_overlap != 0.0;
  drum_contacts(m, *m.drum, speed, 0.0, p, 0, m.time_step, h, active, r.f, r.torque, r.load);
  return r;
}

double angle_between(Vec3 a, Vec3 b) {  // rad, robust near 0 and pi/2
  return std::atan2(norm(cross(a, b)), dot(a, b));
}

TEST(DrumWall, RadialPressGivesHertzForceInward) {
  const Model m = drum_model(law_id<MindlinDeresiewicz>, DrumEnds::periodic);
  const Drum& d = *m.drum;
  const double overlap = 2e-6, theta = 0.7;
  const Particles p = one_particle(at(d, theta, d.radius - r0 + overlap, 0.0));
  ContactHistory h[3] = {};
  const Result r = contact(m, 0.0, p, h);
  const double expected = hertz(e_star(glass(), glass()), r0, overlap);
  const Vec3 radial{std::cos(theta), std::sin(theta), 0.0};
  EXPECT_NEAR(norm(r.f), expected, 1e-9 * expected);
  EXPECT_NEAR(dot(r.f, radial), -expected, 1e-9 * expected);
  EXPECT_LT(angle_between(r.f, -radial), 1e-9);
  EXPECT_NEAR(norm(r.torque), 0.0, 1e-12 * expected * r0);
  // Newton's third law on the drum; a radial force has no moment about the axis.
  EXPECT_EQ(r.load.fx, -r.f.x);
  EXPECT_EQ(r.load.fy, -r.f.y);
  EXPECT_EQ(r.load.fz, -r.f.z);
  EXPECT_NEAR(r.load.axial_torque, 0.0, 1e-12 * expected * d.radius);
  EXPECT_GT(h[drum_wall].normal_force, 0.0);
}

TEST(DrumWall, NoContactNoForceAndHistoryResetOnOpening) {
  const Model m = drum_model(law_id<MindlinDeresiewicz>, DrumEnds::periodic);
  const Drum& d = *m.drum;
  Particles p = one_particle(at(d, 2.0, d.radius - r0 + 1e-6, 0.0));
  ContactHistory h[3] = {};
  contact(m, 3.0, p, h);  // turning: tangential history builds up
  ASSERT_NE(h[drum_wall].tangential[0], 0.0);
  p.x[0] = d.centre_x;  // leave the wall
  p.y[0] = d.centre_y + d.radius - r0 - 1e-6;
  const Result r = contact(m, 3.0, p, h);
  EXPECT_EQ(norm(r.f), 0.0);
  EXPECT_EQ(norm(r.torque), 0.0);
  EXPECT_EQ(norm(Vec3{r.load.fx, r.load.fy, r.load.fz}), 0.0);
  EXPECT_EQ(r.load.axial_torque, 0.0);
  const ContactHistory zero{};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(h[drum_wall].tangential[k], zero.tangential[k]);
    EXPECT_EQ(h[drum_wall].direction[k], zero.direction[k]);
  }
  EXPECT_EQ(h[drum_wall].normal_force, 0.0);
  EXPECT_EQ(h[drum_wall].path, 0);
}

class DrumWallFriction : public ::testing::TestWithParam<LawId> {};

// Drum turning under a particle at rest: the drag is perpendicular to the
// radius, along the wall velocity, and saturates at mu N; the drum feels the
// opposite force and a torque R x T that opposes its turning.
TEST_P(DrumWallFriction, TurningDrumDragsAlongWallVelocityCappedAtMuN) {
  const Model m = drum_model(GetParam(), DrumEnds::periodic);
  const Drum& d = *m.drum;
  const double overlap = 2e-6, omega = 2.0;
  for (double theta : {-2.5, -0.4, 0.3, 1.2, 2.9}) {
    const Particles p = one_particle(at(d, theta, d.radius - r0 + overlap, 0.0));
    const Vec3 n{std::cos(theta), std::sin(theta), 0.0};
    const Vec3 wall_velocity = omega * d.radius * Vec3{-n.y, n.x, 0.0};
    const double N = hertz(e_star(glass(), glass()), r0, overlap);
    ContactHistory h[3] = {};
    Result r;
    for (int step = 0; step < 4000; ++step) r = contact(m, omega, p, h);
    const Vec3 ft = r.f - dot(r.f, n) * n;  // tangential part on the particle
    EXPECT_NEAR(dot(r.f, n), -N, 1e-9 * N);
    EXPECT_LT(std::fabs(pi / 2 - angle_between(ft, n)), 1e-9) << "theta " << theta;
    EXPECT_LT(angle_between(ft, wall_velocity), 1e-9) << "theta " << theta;
    EXPECT_NEAR(norm(ft), 0.35 * N, 1e-9 * N) << "theta " << theta;
    // (The Mindlin-Deresiewicz law holds T at mu N with theta = 0 and does
    // not flag it; the linear spring flags the cap.)
    if (GetParam() == law_id<MindlinNoSlip>) {
      EXPECT_EQ(h[drum_wall].sliding, 1);
    }
    // Torque on the particle -r n x T with T = -ft on the wall: spins it with the drum.
    const Vec3 expected_torque = r0 * cross(n, ft);
    EXPECT_NEAR(r.torque.z, expected_torque.z, 1e-9 * norm(expected_torque));
    EXPECT_GT(r.torque.z, 0.0);
    // Load on the drum.
    EXPECT_EQ(r.load.fx, -r.f.x);
    EXPECT_EQ(r.load.fy, -r.f.y);
    const double axial = cross(d.radius * n, -ft).z;
    EXPECT_NEAR(r.load.axial_torque, axial, 1e-9 * std::fabs(axial));
    EXPECT_NEAR(r.load.axial_torque, -0.35 * N * d.radius, 1e-9 * N * d.radius);
  }
}

INSTANTIATE_TEST_SUITE_P(Laws, DrumWallFriction,
                         ::testing::Values(law_id<MindlinDeresiewicz>, law_id<MindlinNoSlip>),
                         [](const ::testing::TestParamInfo<LawId>& info) {
                           return info.param == law_id<MindlinNoSlip> ? "mindlin_no_slip"
                                                                                : "mindlin_deresiewicz";
                         });

TEST(DrumWall, ClockwiseDrumDragsClockwise) {
  const Model m = drum_model(law_id<MindlinDeresiewicz>, DrumEnds::periodic);
  const Drum& d = *m.drum;
  const Particles p = one_particle(at(d, -pi / 2, d.radius - r0 + 1e-6, 0.0));  // bottom of the drum
  ContactHistory h[3] = {};
  const Result r = contact(m, -1.0, p, h);
  EXPECT_LT(r.f.x, 0.0);  // at the bottom a clockwise wall moves towards -x
  EXPECT_GT(r.load.axial_torque, 0.0);
}

TEST(DrumWall, ParticleMovingWithTheWallFeelsNoDrag) {
  const Model m = drum_model(law_id<MindlinDeresiewicz>, DrumEnds::periodic);
  const Drum& d = *m.drum;
  const double omega = 5.0, theta = 0.9;
  Particles p = one_particle(at(d, theta, d.radius - r0 + 1e-6, 0.0));
  // Rigid rotation with the drum: v = omega z x (x - axis), spin omega z.
  p.vx[0] = -omega * (p.y[0] - d.centre_y);
  p.vy[0] = omega * (p.x[0] - d.centre_x);
  p.wz[0] = omega;
  ContactHistory h[3] = {};
  const Result r = contact(m, omega, p, h);
  const Vec3 n{std::cos(theta), std::sin(theta), 0.0};
  const Vec3 ft = r.f - dot(r.f, n) * n;
  // The particle's surface point sits at R + overlap from the axis, so it
  // outruns the wall by omega * overlap: a residual slip of one step's spring.
  const double slip_force = 8.0 * m.pair(0, 1).effective_shear_modulus * std::sqrt(r0 * 1e-6) * omega * 1e-6 *
                            m.time_step;
  EXPECT_LT(norm(ft), 1.01 * slip_force);
  EXPECT_LT(norm(ft), 1e-6 * norm(r.f));
}

TEST(DrumCaps, PushBackAlongZAndDragInTheTurningDirection) {
  const Model m = drum_model(law_id<MindlinDeresiewicz>, DrumEnds::caps);
  const Drum& d = *m.drum;
  const double overlap = 1e-6, omega = 4.0, theta = 0.6, rho = 0.03;
  const double N = hertz(e_star(glass(), steel()), r0, overlap);
  for (int cap : {drum_lower_cap, drum_upper_cap}) {
    const double z = cap == drum_lower_cap ? d.z_min + r0 - overlap : d.z_min + d.length - r0 + overlap;
    const double push = cap == drum_lower_cap ? 1.0 : -1.0;
    const Particles p = one_particle(at(d, theta, rho, z));
    {  // resting drum: normal force only, from the cap material
      ContactHistory h[3] = {};
      const Result r = contact(m, 0.0, p, h);
      EXPECT_NEAR(r.f.z, push * N, 1e-9 * N);
      EXPECT_NEAR(std::hypot(r.f.x, r.f.y), 0.0, 1e-12 * N);
      EXPECT_GT(h[cap].normal_force, 0.0);
      EXPECT_EQ(h[drum_wall].normal_force, 0.0);
      EXPECT_EQ(h[3 - cap].normal_force, 0.0);
      EXPECT_EQ(r.load.fz, -r.f.z);
    }
    ContactHistory h[3] = {};
    Result r;
    for (int step = 0; step < 4000; ++step) r = contact(m, omega, p, h);
    const Vec3 arm{rho * std::cos(theta), rho * std::sin(theta), 0.0};
    const Vec3 cap_velocity = omega * Vec3{-arm.y, arm.x, 0.0};
    const Vec3 ft{r.f.x, r.f.y, 0.0};
    EXPECT_NEAR(r.f.z, push * N, 1e-9 * N);
    EXPECT_LT(angle_between(ft, cap_velocity), 1e-9);
    EXPECT_NEAR(norm(ft), 0.35 * N, 1e-9 * N);
    // Torque -r n x T on the particle, n = -push z.
    const Vec3 n{0.0, 0.0, -push};
    const Vec3 expected = r0 * cross(n, ft);
    EXPECT_NEAR(norm(r.torque - expected), 0.0, 1e-9 * norm(expected));
    EXPECT_EQ(r.load.fx, -r.f.x);
    EXPECT_EQ(r.load.fy, -r.f.y);
    EXPECT_NEAR(r.load.axial_torque, cross(arm, -ft).z, 1e-9 * 0.35 * N * rho);
    EXPECT_LT(r.load.axial_torque, 0.0);
  }
}

TEST(DrumCaps, NoCapsInPeriodicModeOrIn2D) {
  for (const Model& m : {drum_model(law_id<MindlinDeresiewicz>, DrumEnds::periodic),
                         drum_model(law_id<MindlinDeresiewicz>, DrumEnds::caps, 2)}) {
    const Drum& d = *m.drum;
    const Particles p = one_particle(at(d, 0.1, 0.02, d.z_min + 0.5 * r0));
    ContactHistory h[3] = {};
    const Result r = contact(m, 1.0, p, h);
    EXPECT_EQ(norm(r.f), 0.0);
    EXPECT_EQ(norm(r.torque), 0.0);
    EXPECT_EQ(h[drum_lower_cap].normal_force, 0.0);
  }
}

TEST(DrumCaps, CornerParticleTouchesWallAndCap) {
  const Model m = drum_model(law_id<MindlinDeresiewicz>, DrumEnds::caps);
  const Drum& d = *m.drum;
  const double overlap = 1e-6;
  const Particles p = one_particle(at(d, 0.0, d.radius - r0 + overlap, d.z_min + r0 - overlap));
  ContactHistory h[3] = {};
  const Result r = contact(m, 0.0, p, h);
  EXPECT_NEAR(r.f.x, -hertz(e_star(glass(), glass()), r0, overlap), 1e-6);
  EXPECT_NEAR(r.f.z, hertz(e_star(glass(), steel()), r0, overlap), 1e-6);
  EXPECT_GT(h[drum_wall].normal_force, 0.0);
  EXPECT_GT(h[drum_lower_cap].normal_force, 0.0);
  EXPECT_EQ(r.load.fx, -r.f.x);
  EXPECT_EQ(r.load.fz, -r.f.z);
}

TEST(Drum, OutsideDrum) {
  Drum d;
  d.centre_x = 1.0;
  d.centre_y = -1.0;
  d.radius = 0.5;
  d.z_min = 0.0;
  d.length = 0.1;
  d.ends = DrumEnds::periodic;
  EXPECT_FALSE(outside_drum(d, 1.0, -1.0, 0.05));
  EXPECT_FALSE(outside_drum(d, 1.49, -1.0, 0.05));
  EXPECT_TRUE(outside_drum(d, 1.51, -1.0, 0.05));
  EXPECT_TRUE(outside_drum(d, 1.0, -1.6, 0.05));
  EXPECT_FALSE(outside_drum(d, 1.0, -1.0, 7.0));  // periodic: z is free
  EXPECT_TRUE(outside_drum(d, std::nan(""), -1.0, 0.0));
  d.ends = DrumEnds::caps;
  EXPECT_TRUE(outside_drum(d, 1.0, -1.0, 7.0));
  EXPECT_TRUE(outside_drum(d, 1.0, -1.0, -0.001));
  EXPECT_TRUE(outside_drum(d, 1.0, -1.0, 0.101));
  EXPECT_FALSE(outside_drum(d, 1.0, -1.0, 0.099));
  EXPECT_TRUE(outside_drum(d, 1.0, -1.0, std::nan("")));
}

TEST(Drum, AngleIncrementIntegratesTheSchedule) {
  SpeedSchedule s;
  s.points = {{0.0, 2.0}};
  EXPECT_DOUBLE_EQ(drum_angle_increment(s, 0.5, 2.0), 3.0);
  EXPECT_DOUBLE_EQ(drum_angle_increment(s, 2.0, 0.5), -3.0);
  s.points = {{1.0, 0.0}, {2.0, 10.0}};  // rest until 1 s, ramp to 10 rad/s at 2 s
  EXPECT_DOUBLE_EQ(drum_angle_increment(s, 0.0, 1.0), 0.0);
  EXPECT_NEAR(drum_angle_increment(s, 0.0, 2.0), 5.0, 1e-12);
  EXPECT_NEAR(drum_angle_increment(s, 1.5, 3.0), 0.5 * (5.0 + 10.0) * 0.5 + 10.0, 1e-12);
  s.points = {{0.0, 1.0}, {1.0, 1.0}, {1.0, -3.0}};  // a step at 1 s
  EXPECT_NEAR(drum_angle_increment(s, 0.0, 1.0), 1.0, 1e-15);
  EXPECT_NEAR(drum_angle_increment(s, 0.5, 1.5), 0.5 - 1.5, 1e-12);
  // Summing step increments gives the whole.
  double sum = 0.0;
  for (int k = 0; k < 1000; ++k) sum += drum_angle_increment(s, 0.9 + k * 2e-4, 0.9 + (k + 1) * 2e-4);
  EXPECT_NEAR(sum, drum_angle_increment(s, 0.9, 1.1), 1e-12);
}

TEST(Drum, SpeedAtUsesStageTime) {
  Model m = drum_model(law_id<MindlinDeresiewicz>, DrumEnds::periodic);
  m.drum->speed.points = {{0.0, 0.0}, {1.0, 4.0}};
  m.stage_start = 10.0;
  EXPECT_DOUBLE_EQ(drum_speed_at(m, *m.drum, 10.5), 2.0);
  EXPECT_DOUBLE_EQ(drum_speed_at(m, *m.drum, 20.0), 4.0);
}

}  // namespace
}  // namespace drumdem
