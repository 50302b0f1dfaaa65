// Turning drums for `drumdem bench`:
// - `--case SCENARIO` (e.g. cascading-3d): the scenario's own bed. Its
//   stages before the drum first turns (a settle stage) are run as a user's
//   run runs them; a scenario that turns from the start (the thesis's
//   cascading-3d: "the drum turns and gravity acts from the start", 3.4.2)
//   is settled fast in the resting drum instead (strong gravity and global
//   damping, then normal gravity). The settled state is cached on disk,
//   keyed by the FNV-1a hash of the scenario's bytes. The timed steps follow
//   a spin-up of the turning stage.
// - `--case large-drum --particles N`: a drum slice scaled to N spheres
//   (bench/large_drum.hpp), stacked on a lattice, no long settle.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "bench/scenes.hpp"
#include "model/model.hpp"
#include "scenario/scenario.hpp"
#include "state/state.hpp"

namespace drumdem {

struct DrumBenchOptions {
  int threads = 1;
  int64_t steps = 1000;     // timed steps
  int64_t spin_steps = -1;  // untimed turning steps before the timed ones (-1: kDefaultSpinSteps)
  int64_t sort_interval = -1;  // list builds between re-sorts, 0 never (-1: the scenario's, neighbor/resort.hpp)
  std::string normal;       // override every pair's normal law after the settle ("": keep)
  std::string tangential;   // override every pair's tangential law after the settle ("": keep)
  std::string lammps_data;  // write the settled state as a LAMMPS data file here (bench/lammps_export.hpp)
  // > 0: number the settled particles in a random order (this seed) before
  // the spin-up, as a drum turned for many revolutions mixes the order the
  // bed was built in (shuffle_particles); 0: keep the settled order.
  uint64_t shuffle_seed = 0;
  // A scenario with sprays: true, the wet slice (its sprays on from the
  // spin-up, wetting and bonds every step, granulation/granulation.hpp);
  // false, the dry slice (no sprays).
  bool wet = false;
};

// Steps the drum turns before the timed steps by default (the spin-up the
// LAMMPS comparison repeats: 1/50 of a quarter revolution of cascading-3d at
// its time step, plus 200).
inline constexpr int64_t kDefaultSpinSteps = 8174;

// A settled drum: the turning stage's model and the state at its start.
struct SettledDrum {
  Model turning;
  State state;
  std::string basis;  // how it was settled, for the output
  bool from_cache = false;
  double seconds = 0.0;  // wall-clock to settle or load, s
};

// Renumber the particles of s in a random order drawn from `seed` (every
// particle-indexed part of the state follows, neighbor/resort.hpp); the
// pair list is then stale. The bed is the same bed.
void shuffle_particles(State& s, uint64_t seed);

// Settle `file` (see above), or load it from the cache.
SettledDrum settled_drum(const std::string& file);
// Whether settled_drum(file) would load from the cache.
bool settled_drum_cached(const std::string& file);

// The bed `drumdem info` times its estimate on, best first: the scenario's
// [initial] checkpoint (already a bed), the settled drum from the cache
// (bench --case, or an earlier info --settle), settled now when `settle`
// (and cached), else the loose fill the run starts from (if it still holds
// few contacts after the probe, info calls its estimate a lower bound).
struct InfoProbe {
  Model model;        // the model the probe steps run with
  State state;        // prepared
  std::string basis;  // what the estimate is based on, for the output
  bool settled = false;
};
InfoProbe info_probe(const std::string& file, bool settle);

// Steps a probe of n particles runs untimed before its `steps` timed ones:
// a tenth of them (the list build, the threads' start, the copy's first
// touch), and at least kProbeSpinUp, at most 2e8 particle-steps. A settled
// bed that starts turning sheds contacts over its first few thousand steps
// (the cascading-3d slice: 4.3 contacts a particle at rest, 4.0 after 300
// steps, 3.5 after 1,000, 2.5 after 3,000 and 10,000), and the run turns
// the bed after that for nearly all of its steps.
inline constexpr int64_t kProbeSpinUp = 3000;
int64_t probe_warm_up_steps(int64_t steps, size_t n);

// What a probe measured on the bed it timed.
struct ProbeRun {
  double rate = 0.0;                   // particle-steps/s
  int64_t steps = 0;                   // timed steps done
  double contacts_per_particle = 0.0;  // of the bed after them (2 x pairs + walls and drum, over N)
  std::string error;                   // set (the rate is then that of the steps done) if the steps fail
};
// Time `steps` steps of the probe, on a copy of its state, after
// probe_warm_up_steps untimed, in kProbeSegments timed parts: the rate is
// the median part's, so a moment the machine gives the run's cores to
// another job does not set it (one whole timing of regime-2d-20-quick's
// probe, 0.6 s, came out 20 % slower than four others). `wet`: the
// granulation step with the model's sprays on from the probe's instant
// (wetting, bonds and the JKR reach every step, as `bench --case` wet).
ProbeRun probe_rate(const InfoProbe& probe, int64_t steps, bool wet = false);
inline constexpr int64_t kProbeSegments = 5;
// The median of the parts' rates (the mean of the middle two for an even
// count), 0 for none.
double median_rate(std::vector<double> rates);

// How many of the scenario's steps run with a spray on (the granulation
// step), the stages run end to end from the initial state's time.
int64_t spray_steps(const Scenario& sc);

// Seconds `steps` steps of n particles take at `rate` particle-steps/s (0 if
// rate is not positive).
double run_seconds_at(int64_t steps, size_t n, double rate);

// Spin up and time a settled drum (turning.stage_start is set here).
BedBenchResult time_turning_drum(SettledDrum& drum, const DrumBenchOptions& options);

// The two together for a scenario file.
BedBenchResult run_drum_benchmark(const std::string& scenario, const DrumBenchOptions& options);

// Replace every pair's normal and/or tangential law by name (empty: keep).
// Throws Error for an unknown name or a combination the registry rejects.
void override_laws(Model& model, const std::string& normal, const std::string& tangential);

}  // namespace drumdem
