// Thesis 3.3.2 and 3.3.3 on the shipped equilibrium-22 scenario (22 spheres
// of radius 9.5 mm, density 2650 kg/m^3, settled in the 0.15 m 2D drum),
// run end to end by the runner into a temporary directory:
//  - the summed force on the drum wall (State::drum_load) is the bed's
//    weight: y within 0.2 % (thesis Table 3.3: 0.15 %), x below 1 % of it;
//  - every ball-wall tangential force is perpendicular to the drum radius
//    through the contact (thesis Table 3.5: 86.1-90.1 degrees), within 0.5
//    degrees, and within the friction cap.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "drum/drum_support.hpp"
#include "io/checkpoint.hpp"
#include "run/runner.hpp"
#include "sim/drum_slots.hpp"

namespace drumdem {
namespace {

using test::TempDir;

// The last row of monitors.csv, split at commas, with the header's names.
std::vector<std::pair<std::string, std::string>> last_monitor_row(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::vector<std::pair<std::string, std::string>> out;
  std::stringstream h(header), v(last);
  std::string name, value;
  while (std::getline(h, name, ',') && std::getline(v, value, ',')) out.emplace_back(name, value);
  return out;
}

double column(const std::vector<std::pair<std::string, std::string>>& row, const std::string& name) {
  for (const auto& [n, v] : row)
    if (n == name) return std::stod(v);
  ADD_FAILURE() << "monitors.csv has no column " << name;
  return NAN;
}

class SettledBed22 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("equilibrium22");
    RunnerOptions opt;
    opt.out = dir_->path.string();
    opt.quiet = true;
    opt.threads = 1;  // 22 particles: threads only add barrier waits on a shared machine
    file_ = test::source_path("scenarios/equilibrium-22.toml");
    run_scenario(file_, opt);
    state_ = new State;
    read_checkpoint(dir_->path / "final.chk", *state_);
  }
  static void TearDownTestSuite() {
    delete state_;
    delete dir_;
  }
  static inline TempDir* dir_ = nullptr;
  static inline State* state_ = nullptr;
  static inline std::string file_;
};

TEST_F(SettledBed22, WallForceSumIsTheBedWeight) {
  const Scenario sc = load_scenario(file_);
  const Model& m = sc.model();
  ASSERT_TRUE(m.drum.has_value());
  const State& s = *state_;
  ASSERT_EQ(s.particles.size(), 22u);
  ASSERT_EQ(s.drum_load.size() * 3, s.drum_history.size());  // one load a drum slot
  EXPECT_EQ(s.progress.finished, 1);
  EXPECT_NEAR(s.time, 1.5, 1e-5);

  double weight = 0.0;
  for (size_t i = 0; i < s.particles.size(); ++i) {
    EXPECT_DOUBLE_EQ(s.particles.radius[i], 0.0095);
    weight += s.particles.mass[i] * std::fabs(m.gravity.y);
  }
  // 22 spheres: 22 * 2650 * 4/3 pi 0.0095^3 * 9.81 = 2.05398 N (thesis Table 3.3: 2.0539837 N).
  EXPECT_NEAR(weight, 22 * 2650.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(0.0095, 3) * 9.81, 1e-9);
  EXPECT_NEAR(weight, 2.0539837, 1e-5);

  double fx = 0.0, fy = 0.0;
  for (const DrumLoad& l : s.drum_load) {
    fx += l.fx;
    fy += l.fy;
  }
  RecordProperty("drum_force_x_N", std::to_string(fx));
  RecordProperty("drum_force_y_N", std::to_string(fy));
  std::printf("22-sphere bed: weight %.9f N, wall force (%.3g, %.9f) N: y off by %.3g %%, |x| = %.3g %% of weight\n",
              weight, fx, fy, 100.0 * (-fy - weight) / weight, 100.0 * std::fabs(fx) / weight);
  EXPECT_LT(std::fabs(-fy - weight), 0.002 * weight) << "sum of the wall forces, y: " << fy;
  EXPECT_LT(std::fabs(fx), 0.01 * weight) << "sum of the wall forces, x: " << fx;

  // The runner's monitor of the same quantity on its last row (the last whole
  // 1 ms monitor interval, within 1 ms of the end): the same balance.
  const auto row = last_monitor_row(dir_->path / "monitors.csv");
  EXPECT_NEAR(column(row, "time_s"), s.time, 1e-3);
  EXPECT_LT(std::fabs(-column(row, "drum_force_y_N") - weight), 0.002 * weight);
  EXPECT_LT(std::fabs(column(row, "drum_force_x_N")), 0.01 * weight);
  EXPECT_NEAR(column(row, "drum_force_z_N"), 0.0, 1e-12);
  EXPECT_LT(column(row, "max_speed_m_s"), 1e-3) << "the bed should be settled";
  std::printf("22-sphere bed: monitors.csv at t = %.6f s: max speed %.3g m/s, wall force y %.7f N\n",
              column(row, "time_s"), column(row, "max_speed_m_s"), column(row, "drum_force_y_N"));
}

TEST_F(SettledBed22, WallTangentialForcesArePerpendicularToTheRadius) {
  const Scenario sc = load_scenario(file_);
  const Drum& d = *sc.model().drum;
  const double mu = sc.model().pair(0, d.material).friction;
  const State& s = *state_;
  const Particles& p = s.particles;
  int contacts = 0, with_tangential = 0;
  double worst = 0.0;  // largest |angle - 90 deg|, degrees
  for (size_t i = 0; i < p.size(); ++i) {
    const double rho = test::distance_from_axis(d, p, i);
    const ContactHistory* kept = drum_histories(s, i);  // null away from the drum: no contact
    const ContactHistory h = kept ? kept[0] : ContactHistory{};
    const bool touching = rho + p.radius[i] > d.radius;
    EXPECT_EQ(touching, h.normal_force > 0.0) << "particle " << i << ": history and geometry disagree";
    const DrumLoad* l = drum_load_of(s, i);  // null away from the drum: no load
    if (!touching) {
      if (l) {
        EXPECT_EQ(l->fx, 0.0);
        EXPECT_EQ(l->fy, 0.0);
      }
      continue;
    }
    ASSERT_NE(l, nullptr) << "particle " << i << " touches the drum without a slot";
    ++contacts;
    const Vec3 n{(p.x[i] - d.centre_x) / rho, (p.y[i] - d.centre_y) / rho, 0.0};
    const Vec3 t{h.tangential[0], h.tangential[1], h.tangential[2]};
    const double tmag = norm(t);
    EXPECT_LE(tmag, mu * h.normal_force * (1.0 + 1e-9)) << "particle " << i << ": beyond the friction cap";
    // The reaction on the drum is normal force along n plus the tangential force.
    const Vec3 load{l->fx, l->fy, l->fz};
    EXPECT_GT(dot(load, n), 0.0) << "particle " << i << " pulls the wall inwards";
    if (tmag == 0.0) continue;
    ++with_tangential;
    const double angle = std::acos(std::clamp(dot(t, n) / tmag, -1.0, 1.0)) * 180.0 / std::numbers::pi;
    worst = std::max(worst, std::fabs(angle - 90.0));
    EXPECT_NEAR(angle, 90.0, 0.5) << "particle " << i << " at (" << p.x[i] << ", " << p.y[i] << ")";
    // In a settled bed the tangential dashpot is negligible: the tangential
    // part of the load on the drum is the stored elastic tangential force.
    const Vec3 load_t = load - dot(load, n) * n;
    EXPECT_LT(norm(load_t - t), 0.01 * tmag + 1e-6 * h.normal_force) << "particle " << i;
  }
  std::printf("22-sphere bed: %d ball-wall contacts, %d with a tangential force; largest |angle - 90| = %.3g deg\n",
              contacts, with_tangential, worst);
  EXPECT_GE(contacts, 3);  // a settled bed of 22 balls rests on several
  EXPECT_GE(with_tangential, 3);
}

}  // namespace
}  // namespace drumdem
