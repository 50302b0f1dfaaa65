// [[contact]] rolling resistance keys (contact/rolling_law.hpp): the laws,
// their parameters, and bad input as one-line FILE:LINE: key errors.
#include <gtest/gtest.h>

#include "contact/law_registry.hpp"
#include "support/scenario_texts.hpp"

namespace drumdem {
namespace {

// [[contact]] rolling keys: laws, parameters, errors.
const std::string rolling_text = "friction = 0.35\nrolling = \"constant_torque\"\nrolling_friction = 0.1\n";
std::string with_rolling(const std::string& keys) { return test::edited(test::capped_drum, "friction = 0.35\n", keys); }

TEST(Rolling, ScenarioKeysAndErrors) {
  const Scenario sc = parse_scenario(with_rolling(rolling_text), "roll.toml");
  const PairParams& p = sc.model().pair(0, 0);
  EXPECT_EQ(p.laws.rolling, law_id<ConstantTorqueRolling>);
  EXPECT_DOUBLE_EQ(p.rolling_friction, 0.1);
  EXPECT_EQ(sc.model().pair(0, 1).laws.rolling, law_id<NoRolling>);  // default "none"
  const Scenario e = parse_scenario(
      with_rolling("friction = 0.35\nrolling = \"epsd\"\nrolling_friction = 0.1\nrolling_stiffness = 2.25\n"
                   "rolling_damping = 0.3\n"),
      "roll.toml");
  EXPECT_EQ(e.model().pair(0, 0).laws.rolling, law_id<EpsdRolling>);
  EXPECT_DOUBLE_EQ(e.model().pair(0, 0).rolling_damping, 0.3);

  const std::string bad = with_rolling(test::edited(rolling_text, "0.1", "-0.1"));
  test::expect_scenario_error(bad, "bad.toml",
                              {"bad.toml:" + std::to_string(test::line_of(bad, "rolling_friction")) + ":",
                               "contact[0].rolling_friction", "must be >= 0"});
  test::expect_scenario_error(with_rolling("friction = 0.35\nrolling = \"constant_torque\"\n"), "bad.toml",
                              {"contact[0].rolling_friction", "required"});
  test::expect_scenario_error(with_rolling("friction = 0.35\nrolling = \"spring\"\n"), "bad.toml",
                              {"contact[0].rolling", "'spring'", "constant_torque, viscous, epsd"});
  test::expect_scenario_error(with_rolling("friction = 0.35\nrolling_friction = 0.1\n"), "bad.toml",
                              {"contact[0].rolling_friction", "used only by"});
  test::expect_scenario_error(with_rolling("friction = 0.35\nrolling = \"epsd\"\nrolling_friction = 0.1\n"), "bad.toml",
                              {"contact[0].rolling_stiffness", "required"});
}

}  // namespace
}  // namespace drumdem
