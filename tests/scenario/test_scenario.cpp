// Scenario files: a good one loads to the right model; each kind of bad
// input gives one Error naming file, line, key and the rule broken.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "contact/law_registry.hpp"
#include "core/error.hpp"
#include "scenario/scenario.hpp"
#include "support/scenario_texts.hpp"

namespace drumdem {
namespace {

const std::string good = R"(
[simulation]
dimension = 3
duration = 1.0e-4
time_step_fraction = 0.2
gravity = [0.0, -9.81, 0.0]

[[material]]
name = "glass"
youngs_modulus = 70.0e9
poisson_ratio = 0.3
density = 2650.0

[[contact]]
materials = ["glass", "glass"]
normal = "thornton"
yield_pressure = 1.2077e6
friction = 0.35
damping_ratio = 0.1

[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 2.0, 0.0]
material = "glass"

[[particle]]
position = [0.0, 1.0e-3, 0.0]
radius = 0.5e-3
material = "glass"

[[particle]]
position = [2.0e-3, 1.0e-3, 0.0]
velocity = [-1.0, 0.0, 0.0]
radius = 0.25e-3
material = "glass"

[record]
particles = [0, 1]
contacts = [[0, 1]]
wall_contacts = [[0, 0]]
)";

// Replace the first occurrence of `from` in the good scenario.
std::string edit(const std::string& from, const std::string& to) {
  std::string s = good;
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// Loading `text` fails with a message containing every fragment.
void expect_error(const std::string& text, std::initializer_list<std::string> fragments) {
  try {
    parse_scenario(text, "bad.toml");
    ADD_FAILURE() << "no error for a bad scenario; expected: " << *fragments.begin();
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    EXPECT_EQ(msg.rfind("bad.toml", 0), 0u) << msg;
    for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << "missing '" << f << "' in: " << msg;
  }
}

TEST(Scenario, GoodFileCompilesModelAndState) {
  const Scenario sc = parse_scenario(good, "good.toml");
  ASSERT_EQ(sc.state.particles.size(), 2u);
  EXPECT_EQ(sc.model().walls.size(), 1u);
  EXPECT_DOUBLE_EQ(sc.model().walls[0].normal.y, 1.0);  // normalised
  const PairParams& p = sc.model().pair(0, 0);
  EXPECT_EQ(p.laws.normal, law_id<Thornton1997>);
  EXPECT_NEAR(p.effective_modulus, 70.0e9 / (2.0 * (1.0 - 0.09)), 1.0);
  EXPECT_DOUBLE_EQ(p.yield_pressure, 1.2077e6);
  // Rayleigh step of the smallest sphere (A.48), times 0.2.
  const double G = 70.0e9 / 2.6;
  const double dtc = M_PI * 0.25e-3 / (0.1631 * 0.3 + 0.876605) * std::sqrt(2650.0 / G);
  EXPECT_NEAR(sc.critical_time_step, dtc, 1e-6 * dtc);
  EXPECT_NEAR(sc.model().time_step, 0.2 * dtc, 1e-6 * dtc);
  EXPECT_EQ(sc.stages[0].steps, static_cast<int64_t>(std::ceil(1.0e-4 / (0.2 * dtc))));
  EXPECT_NEAR(sc.state.particles.mass[1], 2650.0 * 4.0 / 3.0 * M_PI * std::pow(0.25e-3, 3), 1e-15);
  EXPECT_EQ(sc.record.contacts.size(), 1u);
}

// A fill appends its particles one at a time; the loaded state holds the
// particle arrays at their size (20 doubles and 2 ints a particle), not
// std::vector's doubled capacity.
TEST(Scenario, FilledParticlesHoldNoSpareCapacity) {
  const Scenario sc = parse_scenario(test::capped_drum, "capped.toml");
  const size_t n = sc.state.particles.size();
  ASSERT_EQ(n, 40u);
  EXPECT_EQ(sc.state.particles.bytes(), n * (20 * sizeof(double) + 2 * sizeof(int32_t)));
}

TEST(Scenario, RestitutionSetsTheDashpot) {
  const Scenario sc = parse_scenario(edit("damping_ratio = 0.1", "restitution = 0.5"), "r.toml");
  const double l = std::log(0.5);
  EXPECT_NEAR(sc.model().pair(0, 0).damping_ratio, std::sqrt(5.0 / 6.0) * -l / std::sqrt(l * l + M_PI * M_PI), 1e-12);
}

TEST(Scenario, UnknownKeyNamesKeyAndLine) {
  expect_error(edit("radius = 0.5e-3", "radius = 0.5e-3\nradios = 1.0"),
               {"bad.toml:29:", "particle[0].radios", "not a known key"});
}
TEST(Scenario, UnknownTopLevelTable) { expect_error(good + "\n[sprayer]\nradius = 1.0\n", {"'sprayer'", "not a known key"}); }
TEST(Scenario, MissingRequiredKey) { expect_error(edit("duration = 1.0e-4\n", ""), {"simulation.duration", "required"}); }
TEST(Scenario, WrongType) { expect_error(edit("radius = 0.5e-3", "radius = \"big\""), {"particle[0].radius", "must be a number"}); }
TEST(Scenario, NegativeRadius) { expect_error(edit("radius = 0.5e-3", "radius = -0.5e-3"), {"particle[0].radius", "must be > 0"}); }
TEST(Scenario, InitialOverlap) {
  expect_error(edit("position = [2.0e-3, 1.0e-3, 0.0]", "position = [0.6e-3, 1.0e-3, 0.0]"),
               {"[[particle]] 0 overlaps [[particle]] 1", "initial state"});
}
TEST(Scenario, ParticleThroughWall) {
  expect_error(edit("position = [0.0, 1.0e-3, 0.0]", "position = [0.0, 0.2e-3, 0.0]"), {"[[wall]] 0", "initial state"});
}
TEST(Scenario, UndefinedMaterial) {
  expect_error(edit("material = \"glass\"\n\n[[particle]]", "material = \"steel\"\n\n[[particle]]"),
               {"material", "'steel'", "no [[material]] defines"});
}
TEST(Scenario, MissingContactPair) {
  expect_error(edit("[[wall]]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 2.0, 0.0]\nmaterial = \"glass\"",
                    "[[wall]]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 2.0, 0.0]\nmaterial = \"steel\"\n\n"
                    "[[material]]\nname = \"steel\"\nyoungs_modulus = 200e9\npoisson_ratio = 0.3\ndensity = 7800.0"),
               {"no [[contact]] for materials", "steel"});
}
TEST(Scenario, TimeStepAboveCritical) {
  expect_error(edit("time_step_fraction = 0.2", "time_step = 1.0e-5"), {"simulation.time_step", "above the critical time step"});
}
TEST(Scenario, SupercriticalStepAllowedWhenAsked) {
  const Scenario sc =
      parse_scenario(edit("time_step_fraction = 0.2", "time_step = 1.0e-5\nallow_supercritical_time_step = true"), "ok.toml");
  EXPECT_DOUBLE_EQ(sc.model().time_step, 1.0e-5);
}
TEST(Scenario, PoissonRatioOutOfRange) {
  expect_error(edit("poisson_ratio = 0.3", "poisson_ratio = 0.7"), {"material[0].poisson_ratio", "(-1, 0.5)"});
}
TEST(Scenario, UnknownLaw) { expect_error(edit("normal = \"thornton\"", "normal = \"hooke\""), {"contact[0].normal", "'hooke'", "known: hertz, thornton"}); }
TEST(Scenario, ThorntonNeedsYieldPressure) {
  expect_error(edit("yield_pressure = 1.2077e6\n", ""), {"contact[0].yield_pressure", "required"});
}
TEST(Scenario, RestitutionOutOfRange) {
  expect_error(edit("damping_ratio = 0.1", "restitution = 1.5"), {"contact[0].restitution", "(0, 1]"});
}
TEST(Scenario, BothDampingKeys) {
  expect_error(edit("damping_ratio = 0.1", "damping_ratio = 0.1\nrestitution = 0.5"), {"restitution", "give one"});
}
TEST(Scenario, VectorOfWrongLength) { expect_error(edit("gravity = [0.0, -9.81, 0.0]", "gravity = [0.0, -9.81]"), {"simulation.gravity", "3 numbers"}); }
TEST(Scenario, ZeroWallNormal) { expect_error(edit("normal = [0.0, 2.0, 0.0]", "normal = [0.0, 0.0, 0.0]"), {"wall[0].normal", "non-zero"}); }
TEST(Scenario, RecordOfMissingParticle) { expect_error(edit("particles = [0, 1]", "particles = [0, 7]"), {"record.particles", "0 to 1"}); }
TEST(Scenario, TwoDimensionalRunRejectsOutOfPlaneVelocity) {
  expect_error(edit("dimension = 3", "dimension = 2").replace(good.find("velocity = [-1.0, 0.0, 0.0]"), 27,
                                                                "velocity = [-1.0, 0.0, 0.5]"),
               {"particle[1].velocity", "2D"});
}
TEST(Scenario, SyntaxErrorNamesLine) { expect_error(edit("duration = 1.0e-4", "duration = = 1"), {"bad.toml:4:", "syntax"}); }
TEST(Scenario, MissingFile) {
  try {
    load_scenario("/nonexistent/drum.toml");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/drum.toml: cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace drumdem
