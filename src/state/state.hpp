// Everything that changes during a run.
#pragma once
#include <cstdint>
#include <vector>

#include "state/contact_history.hpp"
#include "state/pair_list.hpp"
#include "state/particles.hpp"
#include "state/wetting.hpp"

namespace drumdem {

// Where a staged run stands (run/runner.cpp); saved in every checkpoint so a
// resumed run picks up its outputs exactly where they were.
struct RunProgress {
  int32_t stage = 0;          // index of the current stage
  int32_t finished = 0;       // 1 once the last stage is done
  int64_t stage_step = 0;     // steps done in the current stage
  double stage_start = 0.0;   // s, state time at which the current stage began
  int64_t frames = 0;         // frames written so far
  int64_t output_bytes[8] = {-1, -1, -1, -1, -1, -1, -1, -1};  // lengths of the CSV outputs at the checkpoint (5: granules.csv, 6: bond_events.csv)
};

// Which run a state belongs to (docs/run-directory.md): saved in every
// checkpoint, so `resume` refuses another run's checkpoint and a scenario
// refuses a state of the other dimension.
struct RunTag {
  uint64_t run_id[2] = {0, 0};   // random, fixed when the run starts (run.toml's run_id)
  uint64_t scenario_hash = 0;    // FNV-1a 64 of the run's scenario.toml bytes
  int32_t dimension = 0;         // 2 or 3 (0: unknown)
  int32_t reserved = 0;
};

// Load a particle puts on the drum this step (for force, torque, power draw).
struct DrumLoad {
  double fx = 0.0, fy = 0.0, fz = 0.0;  // force on the drum, N
  double axial_torque = 0.0;            // torque on the drum about its axis (z), N m
};

// Wall-clock seconds spent in each phase of the step (for benchmarks).
struct PhaseTimes {
  double neighbours = 0.0, contacts = 0.0, walls = 0.0, integration = 0.0;
};

struct State {
  Particles particles;
  PairList pairs;
  std::vector<ContactHistory> wall_history;  // [wall * N + particle]
  // 1 B per wall_history entry: 1 while it holds a contact, so the step reads
  // the 96 B history only for particles touching the wall (or once, when the
  // contact opens). Derived from wall_history (max_overlap != 0) by prepare,
  // adopt and advance whenever its size does not match.
  std::vector<uint8_t> wall_active;
  // Drum contacts only for particles near the drum (sim/drum_slots.hpp):
  // drum_slot[i] is particle i's place in drum_history and drum_load, or -1
  // while it is away from the drum wall and caps (a wall bead always has one).
  std::vector<int32_t> drum_slot;            // [particle]
  std::vector<ContactHistory> drum_history;  // [3 * drum_slot[i] + k]: k = 0 drum wall, 1 lower cap, 2 upper cap
  // 1 B per drum_history entry, as wall_active: the step reads a drum contact's
  // history only while it is live. Derived (normal_force or max_overlap != 0).
  std::vector<uint8_t> drum_active;
  std::vector<DrumLoad> drum_load;     // [drum_slot[i]], this step's loads on the drum (not history); zero without contact
  Wetting wetting;                           // spray zones' work on the particles (empty without sprays)
  std::vector<Bond> bonds;                   // bonded contacts, sorted by (i, j) (granulation/bonds.hpp)
  double drum_angle = 0.0;                   // rad turned by the drum since t = 0
  RunProgress progress;
  RunTag run;                                // the run this state belongs to
  double time = 0.0;                         // s
  int64_t step = 0;
  bool pair_list_stale = true;               // a particle moved more than skin/2 since the last build
  PhaseTimes timing;

  // Each array's name and capacity in bytes, f(name, bytes), scratch
  // included; bytes() is their sum (bench's bytes_per_particle).
  template <class F>
  void each_array(F&& f) const {
    const auto b = [](const auto& v) { return capacity_bytes(v); };
    f("particles", particles.bytes());
    pairs.each_array(f);
    f("wall_history", b(wall_history));
    f("wall_active", b(wall_active));
    f("drum_slot", b(drum_slot));
    f("drum_history", b(drum_history));
    f("drum_active", b(drum_active));
    f("drum_load", b(drum_load));
    f("wetting", b(wetting.spray_time) + b(wetting.dry_time) + b(wetting.zone_energy) + b(wetting.spray) +
                     b(wetting.inside) + b(wetting.residence) + b(wetting.passes));
    f("bonds", b(bonds));
  }
  size_t bytes() const {
    size_t total = 0;
    each_array([&](const char*, size_t b) { total += b; });
    return total;
  }
};

}  // namespace drumdem
