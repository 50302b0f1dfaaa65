#include "cli/bench_command.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <vector>

#include "bench/drum_scene.hpp"
#include "bench/large_drum.hpp"
#include "bench/scenes.hpp"
#include "core/error.hpp"

namespace drumdem {
namespace {

void print_result(const BedBenchResult& r, const std::string& name, bool json) {
  const double total = r.neighbours_seconds + r.contacts_seconds + r.walls_seconds + r.integration_seconds;
  auto share = [&](double t) { return total > 0 ? 100.0 * t / total : 0.0; };
  const double per_rebuild = r.rebuilds > 0 ? r.neighbours_seconds / double(r.rebuilds) : 0.0;
  if (json) {
    fmt::print(
        "{{\"case\": \"{}\", \"particles\": {}, \"threads\": {}, \"steps\": {}, \"spin_steps\": {}, "
        "\"seconds\": {:.6g}, \"particle_steps_per_second\": {:.6g}, \"bytes_per_particle\": {:.6g}, "
        "\"rebuild_bytes_per_particle\": {:.6g}, \"peak_rss_bytes_per_particle\": {:.6g}, "
        "\"contacts_per_particle\": {:.6g}, \"verlet_slots_per_particle\": {:.6g}, \"rebuilds\": {}, "
        "\"seconds_per_rebuild\": {:.6g}, "
        "\"phase_seconds\": {{\"neighbours\": {:.6g}, \"contacts\": {:.6g}, \"walls\": {:.6g}, "
        "\"integration\": {:.6g}}}}}\n",
        name, r.n, r.threads, r.steps, r.spin_steps, r.seconds, r.particle_steps_per_second, r.bytes_per_particle,
        r.rebuild_per_particle, r.peak_rss_per_particle, r.contacts_per_particle, r.slots_per_particle, r.rebuilds,
        per_rebuild, r.neighbours_seconds, r.contacts_seconds, r.walls_seconds, r.integration_seconds);
    return;
  }
  fmt::print(
      "{} | {} particles | {} thread(s) | {:.3g} particle-steps/s | {:.2f} contacts/particle"
      " | {} rebuilds in {} steps, {:.3g} s each\n",
      name, r.n, r.threads, r.particle_steps_per_second, r.contacts_per_particle, r.rebuilds, r.steps, per_rebuild);
  fmt::print(
      "    memory: arrays {:.0f} B/particle (a list rebuild adds {:.0f} while it runs), peak resident {:.0f} "
      "B/particle\n",
      r.bytes_per_particle, r.rebuild_per_particle, r.peak_rss_per_particle);
  fmt::print("    phases: neighbours {:.1f}%  contacts {:.1f}%  walls {:.1f}%  integration {:.1f}%\n",
             share(r.neighbours_seconds), share(r.contacts_seconds), share(r.walls_seconds),
             share(r.integration_seconds));
}

// A shipped drum scenario by name (scenarios/NAME.toml), or a scenario file.
std::string scenario_file(const std::string& name) {
  std::filesystem::path file = name;
  if (!std::filesystem::exists(file)) file = std::filesystem::path(DRUMDEM_SCENARIO_DIR) / (name + ".toml");
  if (!std::filesystem::exists(file))
    throw Error(
        fmt::format("bench: unknown --case '{}' (known: bed, large-drum, or a scenario such as cascading-3d)", name));
  return file.string();
}

}  // namespace

int bench_command(const BenchOptions& o) {
  if (o.particles < 50) throw Error("bench: --particles must be >= 50");
  if (o.steps < 1) throw Error("bench: --steps must be >= 1");
  if (o.shuffle_seed < 0) throw Error("bench: --shuffle must be a seed >= 1 (0: keep the settled order)");
  const std::vector<int> threads = o.threads > 0 ? std::vector<int>{o.threads} : std::vector<int>{1, 2};
  if (o.bench_case == "bed") {
    if (!o.normal.empty() || !o.tangential.empty() || !o.lammps_data.empty() || o.spin_steps >= 0 ||
        o.sort_interval >= 0 || o.shuffle_seed != 0)
      throw Error(
          "bench: --normal, --tangential, --lammps-data, --spin-steps, --sort-interval and --shuffle need a drum "
          "--case");
    if (!o.json)
      fmt::print(
          "settled bed of spheres (thesis Table 3.6 sizes, E = 3 GPa, Thornton + Mindlin-Deresiewicz) on a "
          "floor, periodic in x and z\n");
    for (int t : threads) print_result(run_bed_benchmark(o.particles, t, o.steps), o.bench_case, o.json);
    return 0;
  }
  const bool long_drum = o.bench_case == "large-drum";
  const std::string file = scenario_file(long_drum ? o.slice : o.bench_case);
  for (int t : threads) {
    DrumBenchOptions d;
    d.threads = t;
    d.steps = o.steps;
    d.spin_steps = o.spin_steps;
    d.sort_interval = o.sort_interval;
    d.shuffle_seed = static_cast<uint64_t>(o.shuffle_seed);
    d.normal = o.normal;
    d.tangential = o.tangential;
    d.lammps_data = o.lammps_data;
    SettledDrum drum = settled_drum(file);
    if (long_drum) drum = large_drum(drum, large_drum_copies(o.particles, int64_t(drum.state.particles.size())));
    if (!o.json && t == threads.front())
      fmt::print("{}: {}{}; turning {} steps from rest, then timed\n", file, drum.basis,
                 drum.from_cache ? " (cached)" : "", d.spin_steps >= 0 ? d.spin_steps : kDefaultSpinSteps);
    const bool sprays = !drum.turning.sprays.empty();
    print_result(time_turning_drum(drum, d), sprays ? o.bench_case + " dry" : o.bench_case, o.json);
    if (sprays) {  // the wet slice on the same settled bed
      d.wet = true;
      SettledDrum wet = settled_drum(file);
      if (long_drum) wet = large_drum(wet, large_drum_copies(o.particles, int64_t(wet.state.particles.size())));
      print_result(time_turning_drum(wet, d), o.bench_case + " wet", o.json);
    }
  }
  return 0;
}

}  // namespace drumdem
