// The benchmark scenes: the LAMMPS export of a settled slice, the long drum
// of slices laid end to end, and the cached settle of `bench --case`.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "bench/drum_scene.hpp"
#include "bench/lammps_export.hpp"
#include "bench/large_drum.hpp"
#include "contact/law_registry.hpp"
#include "io/checkpoint.hpp"
#include "sim/step.hpp"
#include "support/scenario_texts.hpp"

namespace drumdem {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("drumdem_bench_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

SettledDrum prepared_slice() {
  Scenario sc = parse_scenario(test::periodic_slice, "slice.toml");
  SettledDrum d;
  d.turning = sc.stages[1].model;
  d.state = std::move(sc.state);
  prepare(sc.model(), d.state);
  d.basis = "prepared";
  return d;
}

TEST(LammpsExport, RestitutionInvertsTheTsujiDampingRatio) {
  for (double e : {0.3, 0.5, 0.7, 0.9, 0.99})
    EXPECT_NEAR(restitution_from_damping_ratio(damping_ratio_from_restitution(e)), e, 1e-12) << e;
  EXPECT_DOUBLE_EQ(restitution_from_damping_ratio(0.0), 1.0);
}

TEST(LammpsExport, DataFileHoldsTheSliceAboutTheDrumAxis) {
  const SettledDrum d = prepared_slice();
  const fs::path dir = scratch("lammps");
  write_lammps_data(d.turning, d.state, (dir / "slice.data").string());
  std::ifstream in(dir / "slice.data");
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  std::getline(in, line);
  EXPECT_EQ(line, "200 atoms");
  while (std::getline(in, line) && line != "Atoms # sphere") {
  }
  std::getline(in, line);
  const Particles& p = d.state.particles;
  for (size_t i = 0; i < p.size(); ++i) {
    ASSERT_TRUE(std::getline(in, line));
    std::istringstream row(line);
    int id = 0, type = 0;
    double diameter = 0, density = 0, x = 0, y = 0, z = 0;
    row >> id >> type >> diameter >> density >> x >> y >> z;
    EXPECT_EQ(id, int(i) + 1);
    EXPECT_EQ(diameter, 2.0 * p.radius[i]);
    EXPECT_EQ(density, 2440.0);
    EXPECT_NEAR(x, p.x[i] - 0.0081, 1e-15);
    EXPECT_NEAR(y, p.y[i] - 0.0081, 1e-15);
    EXPECT_GE(z, 0.0);
    EXPECT_LT(z, 0.003);
  }
  std::map<std::string, double> var;
  std::ifstream params(dir / "slice.data.params");
  while (std::getline(params, line)) {
    std::istringstream row(line);
    std::string word, name, equal;
    double v = 0;
    if (row >> word >> name >> equal >> v && word == "variable") var[name] = v;
  }
  EXPECT_EQ(var["dt"], d.turning.time_step);
  EXPECT_EQ(var["omega"], 10.0);
  EXPECT_EQ(var["drum_radius"], 0.008);
  EXPECT_EQ(var["mu"], 0.35);
  EXPECT_NEAR(var["e"], restitution_from_damping_ratio(0.1), 1e-15);
  EXPECT_NEAR(var["gravity"], 9.81, 1e-12);
  EXPECT_NEAR(var["gz"], std::sin(5.0 * std::numbers::pi / 180.0), 1e-12);  // the 5 degree incline
  EXPECT_EQ(var["skin"], d.turning.skin);
}

TEST(LargeDrum, SlicesLaidEndToEndKeepEveryContact) {
  const fs::path dir = scratch("large");
  setenv("DRUMDEM_SCENE_CACHE", (dir / "cache").c_str(), 1);
  std::ofstream(dir / "slice.toml") << test::periodic_slice;
  const SettledDrum slice = settled_drum((dir / "slice.toml").string());
  unsetenv("DRUMDEM_SCENE_CACHE");
  const size_t n = slice.state.particles.size();
  EXPECT_EQ(large_drum_copies(7 * int64_t(n) + 10, int64_t(n)), 7);
  EXPECT_EQ(large_drum_copies(10, 50000), 1);
  const SettledDrum big = large_drum(slice, 3);
  const Particles& p = big.state.particles;
  ASSERT_EQ(p.size(), 3 * n);
  EXPECT_DOUBLE_EQ(big.turning.drum->length, 0.009);
  EXPECT_DOUBLE_EQ(big.turning.domain.length().z, 0.009);
  double mass = 0, slice_mass = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    mass += p.mass[i];
    EXPECT_GE(p.z[i], big.turning.domain.lower.z);
    EXPECT_LT(p.z[i], big.turning.domain.upper.z);
  }
  for (size_t i = 0; i < n; ++i) slice_mass += slice.state.particles.mass[i];
  EXPECT_NEAR(mass, 3.0 * slice_mass, 1e-12 * mass);
  // The slice's contacts across its periodic ends join neighbouring copies:
  // three times the pairs, no new ones.
  const int64_t pairs = count_contacts(slice.turning, slice.state).pairs;
  EXPECT_GT(pairs, 0);
  EXPECT_EQ(count_contacts(big.turning, big.state).pairs, 3 * pairs);
}

TEST(DrumBench, SettleStageRunsOnceAndIsCached) {
  const fs::path dir = scratch("settle");
  setenv("DRUMDEM_SCENE_CACHE", (dir / "cache").c_str(), 1);
  const fs::path file = dir / "slice.toml";
  std::ofstream(file) << test::periodic_slice;
  const SettledDrum first = settled_drum(file.string());
  EXPECT_FALSE(first.from_cache);
  EXPECT_NE(first.basis.find("settle"), std::string::npos) << first.basis;
  EXPECT_GE(first.state.time, 0.05 - 1e-12);  // the whole settle stage
  EXPECT_LT(first.state.time, 0.05 + 2.0 * first.turning.time_step);
  EXPECT_EQ(first.turning.drum->speed.points.back().speed, 10.0);
  const SettledDrum second = settled_drum(file.string());
  EXPECT_TRUE(second.from_cache);
  EXPECT_EQ(state_hash(second.state), state_hash(first.state));
  // Another scenario text is another cache entry.
  std::ofstream(file) << test::edited(test::periodic_slice, "seed = 4", "seed = 5");
  EXPECT_FALSE(settled_drum(file.string()).from_cache);
  unsetenv("DRUMDEM_SCENE_CACHE");
}

// A shuffled bed is the same bed in another memory order: each particle
// (by id) where it was, the same touching pairs, the order changed.
TEST(DrumBench, ShuffledParticlesKeepTheBed) {
  const SettledDrum d = prepared_slice();
  SettledDrum s = d;
  shuffle_particles(s.state, 7);
  const Particles &a = d.state.particles, &b = s.state.particles;
  ASSERT_EQ(a.size(), b.size());
  std::vector<int64_t> at(a.size(), -1);
  for (size_t k = 0; k < a.size(); ++k) at[static_cast<size_t>(a.id[k])] = static_cast<int64_t>(k);
  size_t moved = 0;
  for (size_t k = 0; k < b.size(); ++k) {
    const int64_t i = at[static_cast<size_t>(b.id[k])];
    ASSERT_GE(i, 0);
    EXPECT_EQ(b.x[k], a.x[i]);
    EXPECT_EQ(b.vy[k], a.vy[i]);
    EXPECT_EQ(b.radius[k], a.radius[i]);
    moved += static_cast<size_t>(i) != k;
  }
  EXPECT_GT(moved, a.size() * 9 / 10);
  EXPECT_TRUE(s.state.pair_list_stale);
  EXPECT_EQ(count_contacts(s.turning, s.state).pairs, count_contacts(d.turning, d.state).pairs);
}

TEST(DrumBench, LawOverrideReplacesEveryPairsLaws) {
  SettledDrum d = prepared_slice();
  override_laws(d.turning, "hertz", "mindlin_no_slip");
  for (const PairParams& pp : d.turning.pair_params) {
    EXPECT_EQ(pp.laws.normal, law_id<Hertz>);
    EXPECT_EQ(pp.laws.tangential, law_id<MindlinNoSlip>);
  }
  EXPECT_THROW(override_laws(d.turning, "", "no_such_law"), Error);
}

TEST(InfoEstimate, RunTimeFromAMeasuredRate) {
  // cascading-3d: 3,451,777 steps of 50,000 spheres at 8e6 particle-steps/s.
  EXPECT_DOUBLE_EQ(run_seconds_at(3451777, 50000, 8.0e6), 3451777.0 * 50000.0 / 8.0e6);
  EXPECT_NEAR(run_seconds_at(3451777, 50000, 8.0e6) / 3600.0, 5.993, 1e-3);
  EXPECT_EQ(run_seconds_at(1000, 50000, 0.0), 0.0);  // no rate measured: no estimate
}

TEST(InfoEstimate, SpinsTheBedUpBeforeTiming) {
  EXPECT_EQ(probe_warm_up_steps(200, 50000), kProbeSpinUp);  // the 3D slice: 3,000 steps, 1.5e8 particle-steps
  EXPECT_EQ(probe_warm_up_steps(10, 1000000), 200);          // at most 2e8 particle-steps
  EXPECT_EQ(probe_warm_up_steps(10, 4000000), 50);
  EXPECT_EQ(probe_warm_up_steps(100000, 10), 10000);  // at least a tenth of the timed steps
  EXPECT_EQ(probe_warm_up_steps(5, 1000000000), 1);   // and one
}

TEST(InfoEstimate, CountsTheStepsWithASprayOn) {
  // A spray on in [3e-5, 7e-5) s of the capped drum's one stage (1e-4 s):
  // the steps k with 3e-5 <= k dt < 7e-5; none before it comes on; every
  // step when it is on from the start and never stops.
  const auto with_window = [](const std::string& window) {
    return parse_scenario(test::wet_capped_drum(test::edited(test::table62_spray, "start = 0.4", window)), "wet.toml");
  };
  const Scenario windowed = with_window("start = 3.0e-5\nstop = 7.0e-5");
  const double dt = windowed.stages[0].model.time_step;
  const int64_t steps = windowed.stages[0].steps;
  int64_t expected = 0;
  for (int64_t k = 0; k < steps; ++k) expected += k * dt >= 3.0e-5 && k * dt < 7.0e-5;
  EXPECT_NEAR(double(expected), 4.0e-5 / dt, 1.0);  // the window's length in steps
  EXPECT_EQ(spray_steps(windowed), expected);
  EXPECT_EQ(spray_steps(with_window("start = 0.4")), 0);
  EXPECT_EQ(spray_steps(with_window("start = 0.0")), steps);
  EXPECT_EQ(spray_steps(parse_scenario(test::capped_drum, "dry.toml")), 0);
}

TEST(InfoEstimate, TakesTheMedianPartsRate) {
  // One slow part (the machine busy elsewhere) does not move the rate.
  EXPECT_EQ(median_rate({1.2e7, 1.1e7, 0.4e7, 1.3e7, 1.15e7}), 1.15e7);
  EXPECT_EQ(median_rate({2.0, 4.0}), 3.0);
  EXPECT_EQ(median_rate({7.0}), 7.0);
  EXPECT_EQ(median_rate({}), 0.0);
}

TEST(InfoEstimate, ProbesTheSettledBedOnceItIsCached) {
  const fs::path dir = scratch("info");
  setenv("DRUMDEM_SCENE_CACHE", (dir / "cache").c_str(), 1);
  const std::string file = (dir / "slice.toml").string();
  std::ofstream(file) << test::periodic_slice;
  const InfoProbe loose = info_probe(file, false);
  EXPECT_FALSE(loose.settled);
  EXPECT_NE(loose.basis.find("loose fill"), std::string::npos) << loose.basis;
  EXPECT_EQ(loose.model.drum->speed.points.back().speed, 0.0);  // the first (settle) stage
  const InfoProbe settled = info_probe(file, true);             // settles now, and caches
  EXPECT_TRUE(settled.settled);
  EXPECT_NE(settled.basis.find("settled now"), std::string::npos) << settled.basis;
  EXPECT_EQ(settled.model.drum->speed.points.back().speed, 10.0);  // the turning stage
  EXPECT_GT(count_contacts(settled.model, settled.state).pairs, count_contacts(loose.model, loose.state).pairs);
  const InfoProbe again = info_probe(file, false);
  EXPECT_TRUE(again.settled);
  EXPECT_NE(again.basis.find("cached"), std::string::npos) << again.basis;
  const ProbeRun dry = probe_rate(again, 23);  // five timed parts of 4 or 5 steps
  EXPECT_GT(dry.rate, 0.0);
  EXPECT_EQ(dry.steps, 23);
  EXPECT_TRUE(dry.error.empty()) << dry.error;
  // The bed timed: the settled one after the spin-up, its contacts counted as count_contacts does.
  EXPECT_GT(dry.contacts_per_particle,
            0.5 * count_contacts(again.model, again.state).per_particle(again.state.particles.size()));
  const ProbeRun wet = probe_rate(again, 20, true);  // no sprays: the plain step
  EXPECT_GT(wet.rate, 0.0);
  EXPECT_EQ(wet.steps, 20);
  unsetenv("DRUMDEM_SCENE_CACHE");
}

}  // namespace
}  // namespace drumdem
