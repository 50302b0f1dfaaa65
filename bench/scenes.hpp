// Scenes shared by benchmarks, tests and the CLI.
//
// The settled bed: the thesis's 3D particle bed (Table 3.6 size
// distribution, glass-like beads E = 3 GPa, nu = 0.3, rho = 2440 kg/m^3,
// mu = 0.35, Thornton normal + Mindlin-Deresiewicz tangential) resting on a
// plane floor (normal +y), periodic in x and z (z = 2.5 mm slice; x sized so
// the bed is ~8 mm deep), gravity -9.81 m/s^2 along y, time step 0.4 of the
// Rayleigh critical step. Prepared fast: sequential deposition (each sphere
// dropped and rolled into a pocket of three supports, no DEM), then a damped
// DEM run at normal gravity loads the contacts and a short undamped run
// checks the bed stays at rest. The settled state is cached in a binary
// file keyed by n and the parameters, regenerated when absent.
#pragma once
#include <cstdint>
#include <string>

#include "model/model.hpp"
#include "state/state.hpp"

namespace drumdem {

struct BedSceneOptions {
  uint64_t seed = 1;            // placement and size shuffle
  double depth = 8.0e-3;        // target settled bed depth, m (sets the x length)
  double z_length = 2.5e-3;     // periodic slice thickness, m
  double damping_ratio = 0.1;   // contact dashpot fraction of critical, -
  double skin_fraction = 0.05;  // Verlet skin of the returned model / mean diameter, -
  bool use_cache = true;        // read/write the settled state under cache_dir
  std::string cache_dir;        // empty: the build tree's scene-cache folder
  bool verbose = false;         // print settling progress to stderr
};

struct BedSceneInfo {
  bool from_cache = false;
  double prepare_seconds = 0.0;        // wall-clock to settle or load, s
  int64_t settle_steps = 0;            // steps taken to settle (0 when loaded)
  double box_x = 0.0, box_z = 0.0;     // periodic lengths, m
  double bed_depth = 0.0;              // height of the highest particle top above the floor, m
  double max_speed = 0.0;              // largest particle speed at the end, m/s
  double contacts_per_particle = 0.0;  // (2 touching pairs + wall contacts) / N
  std::string cache_file;              // path used (empty when caching is off)
};

struct BedScene {
  Model model;  // final model: normal gravity, no global damping
  State state;  // settled and prepared: advance(model, state, k) may be called at once
  BedSceneInfo info;
};

// A settled bed of n spheres (n >= 50). Throws Error on failure.
BedScene make_bed_scene(int n, const BedSceneOptions& options = {});

// Touching contacts by geometry (centre distance < r_i + r_j, minimum image;
// floor overlap > 0).
struct ContactCount {
  int64_t pairs = 0;
  int64_t walls = 0;
  double per_particle(size_t n) const { return n ? (2.0 * pairs + walls) / static_cast<double>(n) : 0.0; }
};
ContactCount count_contacts(const Model& model, const State& state);

struct BedBenchResult {
  int n = 0;
  int threads = 0;
  int64_t steps = 0;
  double seconds = 0.0;                    // wall-clock of the timed steps, s
  double cpu_seconds = 0.0;                // process CPU time of the timed steps, all threads, s
  double particle_steps_per_second = 0.0;  // n * steps / seconds
  double bytes_per_particle = 0.0;         // state.bytes() / n: the arrays' own bytes, B
  double peak_rss_per_particle = 0.0;      // peak resident memory of the process / n, B
  double rebuild_per_particle = 0.0;       // the last list rebuild's workspace / n, B: held only while it runs
  double contacts_per_particle = 0.0;      // (2 touching pairs + wall contacts) / n
  double slots_per_particle = 0.0;         // Verlet half-list slots / n
  int64_t rebuilds = 0;                    // pair-list builds during the timed steps
  // Per-phase wall-clock of the timed steps (state.timing), s.
  double neighbours_seconds = 0.0, contacts_seconds = 0.0, walls_seconds = 0.0, integration_seconds = 0.0;
  double scene_seconds = 0.0;  // time to build or load the scene, s
  bool scene_from_cache = false;
  std::string basis;       // how the timed state was prepared
  int64_t spin_steps = 0;  // untimed steps before the timed ones
};

// Peak resident memory of this process so far, B (getrusage).
double peak_rss_bytes();

// Build (or load) the settled bed of n spheres, run a few warm-up steps, then
// time `steps` steps on `threads` OpenMP threads (restored afterwards).
BedBenchResult run_bed_benchmark(int n, int threads, int steps);

}  // namespace drumdem
