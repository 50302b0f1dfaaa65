// Escapes (thesis B.2.1, thesis decision 15): a particle thrown outward with a
// time step far above the critical one (allowed on request) passes the drum
// wall in one step. The run must stop with an Error naming the particle, its
// position and the step, not carry on or re-place it silently.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <string>

#include "core/error.hpp"
#include "drum/drum_support.hpp"
#include "run/runner.hpp"

namespace drumdem {
namespace {

// A 2D drum (R = 0.075 m, axis at the origin), a step of 1 ms (the critical
// step is 67 us), and the particles given.
std::string escape_scenario_with(const std::string& particles) {
  return R"(
[simulation]
dimension = 2
time_step = 1.0e-3
allow_supercritical_time_step = true
gravity = [0.0, -9.81, 0.0]

[[material]]
name = "glass"
youngs_modulus = 70.0e6
poisson_ratio = 0.30
density = 2650.0

[[contact]]
materials = ["glass", "glass"]
normal = "hertz"
friction = 0.35
damping_ratio = 0.1

[drum]
radius = 0.075
centre = [0.0, 0.0]
material = "glass"

[[stage]]
name = "run"
duration = 0.01
drum_speed = 2.0
)" + particles;
}

std::string particle_block(double x, double y, double vx = 0.0, double vy = 0.0) {
  return fmt::format(
      "\n[[particle]]\nposition = [{}, {}, 0.0]\nvelocity = [{}, {}, 0.0]\nradius = 0.002\n"
      "material = \"glass\"\n",
      x, y, vx, vy);
}

// Particle 1 of three sits 5 mm inside the wall moving outward at 10 m/s, so
// after one step it is 5 mm beyond the wall.
std::string escape_scenario() {
  return escape_scenario_with(particle_block(0.0, -0.07) + particle_block(0.07, 0.0, 10.0) +
                              particle_block(-0.03, 0.0));
}

// The error that stops the run in its first step, or "" if it goes on.
std::string first_step_error(Scenario& sc) {
  try {
    test::run_stages(sc, 1, [](size_t, const Model&, const State&) {});
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(DrumEscape, FastParticleStopsTheRunNamingParticlePositionAndStep) {
  Scenario sc = parse_scenario(escape_scenario(), "escape.toml");
  ASSERT_EQ(sc.state.particles.size(), 3u);
  ASSERT_DOUBLE_EQ(sc.model().time_step, 1e-3);
  ASSERT_GT(sc.model().time_step, 10.0 * sc.critical_time_step);  // critical: 67 us
  const std::string message = first_step_error(sc);
  ASSERT_FALSE(message.empty()) << "the run went on with a particle outside the drum";
  std::printf("escape: %s\n", message.c_str());
  // Step 1: no contact at the start, so v = (10, -9.81e-3) m/s and x = x0 + v dt
  // (semi-implicit Euler, A.34-A.38).
  const double dt = 1e-3, x = 0.07 + 10.0 * dt, y = -9.81 * dt * dt;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
  EXPECT_TRUE(message.find("escaped the drum") != std::string::npos ||
              message.find("unstable run") != std::string::npos)
      << message;
  EXPECT_NE(message.find("particle 1 "), std::string::npos) << message;
  EXPECT_NE(message.find(fmt::format("({:.6g}, {:.6g}, {:.6g}) m", x, y, 0.0)), std::string::npos)
      << "position of particle 1 after step 1: " << message;
  EXPECT_NE(message.find("at step 1 "), std::string::npos) << message;
  EXPECT_NE(message.find(fmt::format("{:.6g} m from the axis", std::hypot(x, y))), std::string::npos) << message;
  // The state is left where the error was found (for a post-mortem): step 1.
  EXPECT_EQ(sc.state.step, 1);
  EXPECT_DOUBLE_EQ(sc.state.particles.x[1], x);
}

// Twenty particles, so that the step updates them several at a time in
// vector lanes (sim/step.cpp, integrate): particles 11 and 13 leave the drum
// in the same lanes (of four or eight) and 18 after them; the run names the
// first, 11, and a particle beside them in its lanes moves as one alone would.
TEST(DrumEscape, TheFirstOfSeveralEscapesInOneStepIsNamed) {
  std::string particles;
  for (int k = 0; k < 20; ++k) {
    if (k == 11)
      particles += particle_block(0.0, 0.07, 0.0, 10.0);
    else if (k == 13)
      particles += particle_block(0.07, 0.0, 10.0, 0.0);
    else if (k == 18)
      particles += particle_block(-0.07, 0.0, -10.0, 0.0);
    else
      particles += particle_block(-0.05 + 0.01 * (k % 10), -0.02 + 0.02 * (k / 10), 0.5, 0.0);
  }
  Scenario sc = parse_scenario(escape_scenario_with(particles), "escapes.toml");
  ASSERT_EQ(sc.state.particles.size(), 20u);
  const std::string message = first_step_error(sc);
  ASSERT_FALSE(message.empty()) << "the run went on with a particle outside the drum";
  EXPECT_NE(message.find("particle 11 "), std::string::npos) << message;
  EXPECT_NE(message.find("at step 1 "), std::string::npos) << message;
  // Particle 12, between the two in the lanes, to the bit: v = v0 + dt_eff g
  // (dt_eff = 1/(1/dt) without global damping, A.34), x = x0 + v dt.
  const double dt = 1e-3, dt_eff = 1.0 / (1.0 / dt), vy = dt_eff * -9.81;
  EXPECT_EQ(sc.state.particles.vx[12], 0.5);
  EXPECT_EQ(sc.state.particles.vy[12], vy);
  EXPECT_EQ(sc.state.particles.x[12], (-0.05 + 0.01 * 2) + 0.5 * dt);
  EXPECT_EQ(sc.state.particles.y[12], (-0.02 + 0.02 * 1) + vy * dt);
}

// The same through the runner (what `drumdem run` calls): the Error reaches
// the caller and the run leaves no final checkpoint behind.
TEST(DrumEscape, RunnerStopsWithTheSameError) {
  test::TempDir dir("escape");
  const auto file = dir.path / "escape.toml";
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(escape_scenario().c_str(), f);
    std::fclose(f);
  }
  RunnerOptions opt;
  opt.out = (dir.path / "out").string();
  opt.quiet = true;
  try {
    run_scenario(file.string(), opt);
    FAIL() << "run_scenario returned normally";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("particle 1 "), std::string::npos) << msg;
    EXPECT_NE(msg.find("at step 1 "), std::string::npos) << msg;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path / "out" / "final.chk"));
}

}  // namespace
}  // namespace drumdem
