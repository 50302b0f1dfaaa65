// A scenario file (TOML, docs/scenario-format.md) compiled into one Model
// per stage, the initial State and what to write. All checks happen here,
// before a run starts.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "io/run_directory.hpp"
#include "model/model.hpp"
#include "state/state.hpp"

namespace drumdem {

struct RecordSpec {
  std::vector<int32_t> particles;                     // particle ids
  std::vector<std::array<int32_t, 2>> contacts;       // particle id pairs
  std::vector<std::array<int32_t, 2>> wall_contacts;  // [particle id, wall index]
  bool empty() const { return particles.empty() && contacts.empty() && wall_contacts.empty(); }
};

// What a stage writes, as step counts (0: never).
struct OutputSpec {
  int64_t record_every = 1;      // CSV rows
  int64_t monitor_every = 0;     // monitors.csv rows
  int64_t frame_every = 0;       // VTK + HDF5 frames
  int64_t checkpoint_every = 0;  // checkpoint.bin
};

// One stage of a run (settle, rotate, ...): its own model and duration.
struct StageSpec {
  std::string name;
  Model model;
  double duration = 0.0;        // s
  int64_t steps = 0;            // ceil(duration / time_step)
  double stop_max_speed = 0.0;  // m/s: end the stage early once every particle is slower (0: off)
  double stop_after = 0.0;      // s of stage time before the stop test applies
  OutputSpec output;
};

struct Scenario {
  std::string file;
  std::vector<StageSpec> stages;      // at least one
  State state;                        // initial state (empty when starting from a checkpoint)
  std::string initial_checkpoint;     // [initial] checkpoint: take particles and contacts from it
  double critical_time_step = 0.0;    // s (Rayleigh, A.48)
  double mean_diameter = 0.0;         // m, number mean (critical speed, eq 2.1)
  RecordSpec record;
  bool write_vtk = true, write_hdf5 = true;

  const Model& model() const { return stages.front().model; }
  int64_t total_steps() const {
    int64_t n = 0;
    for (const auto& s : stages) n += s.steps;
    return n;
  }
};

// Parse and check FILE. Throws Error "FILE:LINE: key '...' rule".
Scenario load_scenario(const std::string& file);
// The same from text (tests); `file` names it in messages and resolves
// relative paths. With `saved` (a resumed run's checkpoint state, moved from),
// the particles are that state's: [initial], [fill] and [[particle]] are not
// read, and the start-only checks (overlaps, inside the drum) are skipped.
Scenario parse_scenario(const std::string& text, const std::string& file, State* saved = nullptr);
// The scenario a run directory saved (its scenario.toml, read as the source
// file named in run.toml, so relative paths resolve as in the first run);
// `saved` as for parse_scenario; `use` what the caller reads of the run
// (io/run_directory.hpp: the formats run.toml must name).
Scenario load_run_scenario(const std::string& run_directory, State* saved = nullptr, RunUse use = RunUse::frames);

// The most particles a [fill] may place (default 2^30: ids are 32-bit). The
// fuzz targets lower it so that one input stays short; a larger fill is then
// refused like one past the default.
void set_fill_limit(int64_t particles);
int64_t fill_limit();

}  // namespace drumdem
