// `drumdem bench`: particle-steps per second on the settled 3D bed, a
// scenario's settled drum (turning), or a long drum of N spheres.
#pragma once
#include <cstdint>
#include <string>

namespace drumdem {

struct BenchOptions {
  int threads = 0;  // 0: run 1 and 2 threads
  int particles = 50000;
  int steps = 1000;
  int64_t spin_steps = -1;  // drum cases: untimed turning steps first (-1: the default)
  int64_t sort_interval = -1;  // drum cases: list builds between re-sorts, 0 never (-1: the scenario's)
  int64_t shuffle_seed = 0;    // drum cases: > 0, number the settled particles in a random order first
  bool json = false;
  std::string bench_case = "bed";      // bed, large-drum, or a drum scenario, e.g. cascading-3d
  std::string slice = "cascading-3d";  // large-drum: the scenario whose settled slice is laid end to end
  std::string normal, tangential;      // drum cases: override every pair's laws ("": the scenario's)
  std::string lammps_data;             // drum cases: also write the settled state as a LAMMPS data file
};

int bench_command(const BenchOptions& options);

}  // namespace drumdem
