// Rigid wall and drum materials (Material::rigid, `rigid = true`): a sphere
// on a rigid plane gets the Hertz stiffness of the sphere alone, E* = E/(1 -
// nu^2) (Chung & Ooi 2011, test 2), so its impact lasts and loads as the
// closed form says (docs/reference-formulas.md "Hertz"); a wall of an elastic
// material keeps E* from both bodies. Bad input gives FILE:LINE: key errors.
#include <gtest/gtest.h>

#include "support/scenario_texts.hpp"
#include "support/scenes.hpp"

namespace drumdem::test {
namespace {

constexpr double kRadius = 1e-3, kSpeed = 0.5;  // m, m/s

// Impact of a glass sphere on a plane wall of `wall`: its duration and largest force.
ImpactRecord wall_impact(const Material& wall, double& mass) {
  const Material g = glass();
  Model m;
  m.materials = {g, wall};
  m.set_pair(0, 0, make_pair_params(g, g, laws_of<Hertz, NoTangential, NoDashpot>, 0.0, 0.0, 0.0));
  m.set_pair(0, 1, make_pair_params(g, wall, laws_of<Hertz, NoTangential, NoDashpot>, 0.0, 0.0, 0.0));
  mass = sphere_mass(kRadius, g.density);
  m.time_step = hertz_impact(effective_modulus(g, g), kRadius, mass, kSpeed).duration / 4000.0;
  m.skin = 0.1 * kRadius;
  m.walls.push_back({{0, 0, 0}, {0, 1, 0}, {0, 0, 0}, 1});
  State s;
  s.particles.add({0, kRadius + 5 * kSpeed * m.time_step, 0}, {0, -kSpeed, 0}, {0, 0, 0}, kRadius, g.density, 0);
  prepare(m, s);
  ImpactRecord rec = run_impact(
      m, s, [&](const State& st) { return wall_overlap(m, st, 0, 0); },
      [](const State& st) { return st.particles.fy[0]; }, 1000000);
  EXPECT_TRUE(rec.finished);
  return rec;
}

TEST(RigidMaterial, SphereOnRigidPlaneHasTheSpheresStiffnessAlone) {
  ThreadLimit one_thread(1);
  const Material g = glass();
  const double e_rigid = g.youngs_modulus / (1 - g.poisson_ratio * g.poisson_ratio);
  const PairParams p = make_pair_params(g, {"plane", 0, 0, 0, true}, laws_of<Hertz, MindlinDeresiewicz>, 0.3, 0, 0);
  EXPECT_DOUBLE_EQ(p.effective_modulus, e_rigid);
  EXPECT_DOUBLE_EQ(p.effective_shear_modulus, g.shear_modulus() / (2 - g.poisson_ratio));
  double mass = 0;
  for (bool rigid : {true, false}) {
    SCOPED_TRACE(rigid ? "rigid plane" : "glass plane");
    const Material wall = rigid ? Material{"plane", 0, 0, 0, true} : g;
    const ImpactRecord rec = wall_impact(wall, mass);
    // The elastic glass wall keeps today's E* = E / (2 (1 - nu^2)).
    const HertzImpact hz = hertz_impact(rigid ? e_rigid : 0.5 * e_rigid, kRadius, mass, kSpeed);
    std::printf("%s: duration %.6e s (Hertz %.6e), largest force %.6e N (Hertz %.6e)\n", rigid ? "rigid" : "glass",
                rec.duration(), hz.duration, rec.max_force(), hz.max_force);
    EXPECT_LT(relative_error(rec.duration(), hz.duration), 1e-3);
    EXPECT_LT(relative_error(rec.max_force(), hz.max_force), 1e-3);
  }
}

TEST(RigidMaterial, ParsedForWallsOnly) {
  const std::string kWalled = glass_sphere_on_rigid_floor();
  const Scenario sc = parse_scenario(kWalled, "w.toml");
  const Model& m = sc.model();
  EXPECT_TRUE(m.materials[1].rigid);
  EXPECT_FALSE(m.materials[0].rigid);
  EXPECT_DOUBLE_EQ(m.pair(0, 1).effective_modulus, 70e9 / (1 - 0.09));
  EXPECT_DOUBLE_EQ(m.pair(0, 0).effective_modulus, 0.5 * 70e9 / (1 - 0.09));
  expect_scenario_error(edited(kWalled, "rigid = true", "rigid = true\ndensity = 1.0"), "w.toml",
                        {"w.toml:16:", "density", "rigid material"});
  expect_scenario_error(
      edited(kWalled, "radius = 1.0e-3\nmaterial = \"glass\"", "radius = 1.0e-3\nmaterial = \"floor\""), "w.toml",
      {"w.toml:", "material", "'floor', which is rigid"});
  expect_scenario_error(edited(kWalled, "materials = [\"glass\", \"glass\"]", "materials = [\"floor\", \"floor\"]"),
                        "w.toml", {"w.toml:", "materials", "both rigid"});
  expect_scenario_error(edited(kWalled, "rigid = true", "rigid = 1"), "w.toml", {"w.toml:", "rigid"});
}

}  // namespace
}  // namespace drumdem::test
