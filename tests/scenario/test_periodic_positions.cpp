// On a periodic axis a centre more than one period outside the box cannot be
// wrapped exactly and is refused in one line, whether it comes from a
// [[particle]] or a saved state (scenario.cpp, check_periodic_positions); one
// within a period is wrapped as before.
#include <gtest/gtest.h>

#include <string>

#include "support/scenario_texts.hpp"

namespace drumdem::test {
namespace {

// The periodic slice (z period 0.003 m from z = 0) with one bead at height z.
std::string one_bead_at(const std::string& z) {
  return edited(periodic_slice,
                "[fill]\nregion = \"drum\"\nsizes = [[0.0008, 120], [0.0010, 80]]\nmaterial = \"bead\"\nseed = 4\n",
                "[[particle]]\nposition = [0.0081, 0.004, " + z + "]\nradius = 0.0004\nmaterial = \"bead\"\n");
}

TEST(PeriodicPositions, CentreWithinAPeriodOfTheBoxIsKept) {
  const Scenario sc = parse_scenario(one_bead_at("0.004"), "slice.toml");
  ASSERT_EQ(sc.state.particles.size(), 1u);
  EXPECT_EQ(sc.state.particles.z[0], 0.004);
}

TEST(PeriodicPositions, CentreFarOutsideTheBoxIsRefused) {
  const std::string text = one_bead_at("-2.5e268");
  expect_scenario_error(text, "slice.toml",
                        {"slice.toml:" + std::to_string(line_of(text, "[[particle]]")) + ":",
                         "particle 0 has z = ", "more than one period outside the periodic box [0, 0.003) m along z"});
  expect_scenario_error(one_bead_at("0.0061"), "slice.toml", {"particle 0 has z = 0.0061 m"});
}

}  // namespace
}  // namespace drumdem::test
