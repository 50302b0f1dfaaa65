// The model: everything that is fixed during a run.
// Built once by the scenario loader (or a test), then passed as const.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "model/contact_model.hpp"
#include "model/drum.hpp"
#include "model/material.hpp"
#include "model/spray.hpp"
#include "model/wall.hpp"

namespace drumdem {

// Axis-aligned simulation box. Only periodic axes need bounds; on other
// axes the box is unbounded and the cell grid follows the particles.
struct Domain {
  std::array<bool, 3> periodic{false, false, false};
  Vec3 lower;  // m
  Vec3 upper;  // m
  Vec3 length() const { return upper - lower; }
};

struct Model {
  int dimension = 3;  // 2: motion in x-y, spin about z only (thesis 3.3.2, thesis decision 16)
  std::vector<Material> materials;
  // pair_params[a * materials.size() + b], symmetric.
  std::vector<PairParams> pair_params;
  std::vector<PlaneWall> walls;
  std::optional<Drum> drum;   // a rotating drum wall, if any
  std::vector<Spray> sprays;  // spray zones (granulation, thesis 6.2)
  double stage_start = 0.0;   // s, state time at which this stage (and its speed schedule) began
  Domain domain;
  Vec3 gravity;                       // m/s^2
  double time_step = 0.0;             // s
  double critical_time_step = 0.0;    // s, Rayleigh (A.48), for the instability messages (0: unknown)
  double global_damping = 0.0;        // mass-proportional rate c, 1/s: F = -c m v, M = -c I w (A.32-A.35)
  double global_damping_start = 0.0;  // s of stage time: global damping acts in [start, end)
  double global_damping_end = 1e300;  // s of stage time
  double skin = 0.0;                  // Verlet skin, m
  // Re-sort the particles along the cell grid before every sort_interval-th
  // list build (neighbor/resort.hpp); 0: never. Off in a model built in
  // code; the scenario loader's default is [simulation] sort_interval's.
  int64_t sort_interval = 0;
  // How the pair loop finds the slots that touch (contact/pair_driver.hpp):
  // ahead of their laws (look_ahead_fetching: and their partners' values
  // fetched ahead), or as it comes to them; by default the faster for the
  // list (look_ahead_pays, partners_out_of_cache). The same bits each way.
  enum class PairPath { automatic, look_ahead, look_ahead_fetching, direct };
  PairPath pair_path = PairPath::automatic;

  const PairParams& pair(int material_a, int material_b) const {
    return pair_params[static_cast<size_t>(material_a) * materials.size() + static_cast<size_t>(material_b)];
  }
  int material_index(const std::string& name) const;  // -1 if absent
  // Set the law of pair (a, b) and (b, a); sizes the table to the materials.
  void set_pair(int material_a, int material_b, const PairParams& params);
};

// The elastic part of a pair's parameters: E* (A.5), G* (A.13) and
// sqrt(4 G*/E*); the laws and their parameters are set by make_pair_params
// (contact/law_registry.hpp).
PairParams elastic_pair_params(const Material& a, const Material& b);

}  // namespace drumdem
