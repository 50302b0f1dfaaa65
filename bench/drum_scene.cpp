#include "bench/drum_scene.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <numbers>
#include <numeric>
#include <random>
#include <sstream>

#include "bench/lammps_export.hpp"
#include "contact/law_registry.hpp"
#include "core/error.hpp"
#include "granulation/granulation.hpp"
#include "io/checkpoint.hpp"
#include "neighbor/resort.hpp"
#include "scenario/scenario.hpp"
#include "sim/step.hpp"

#ifndef DRUMDEM_SCENE_CACHE_DIR
#define DRUMDEM_SCENE_CACHE_DIR "scene-cache"
#endif

namespace drumdem {
namespace {

constexpr int kDrumSceneVersion = 10;

std::filesystem::path cache_dir() {
  const char* env = std::getenv("DRUMDEM_SCENE_CACHE");
  return env && *env ? std::filesystem::path(env) : std::filesystem::path(DRUMDEM_SCENE_CACHE_DIR);
}

bool turns(const StageSpec& st) {
  if (!st.model.drum) return false;
  for (const auto& p : st.model.drum->speed.points)
    if (p.speed != 0.0) return true;
  return false;
}

double max_speed(const Particles& p) {
  double v2 = 0.0;
  for (size_t i = 0; i < p.size(); ++i) v2 = std::max(v2, p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
  return std::sqrt(v2);
}

// A stage as the runner runs it (run/runner.cpp): its own model from the
// stage's start, ended early by its stop_max_speed rule, tested at the
// stage's monitor rows.
void run_stage(const StageSpec& st, State& s) {
  Model m = st.model;
  m.stage_start = s.time;
  const int64_t chunk = st.output.monitor_every > 0 ? st.output.monitor_every : 2000;
  for (int64_t done = 0; done < st.steps;) {
    const int64_t k = std::min(chunk, st.steps - done);
    advance(m, s, k);
    done += k;
    if (st.stop_max_speed > 0.0 && s.time - m.stage_start >= st.stop_after &&
        max_speed(s.particles) < st.stop_max_speed)
      break;
  }
}

// Settle in the resting drum, for a scenario that turns from its first
// step: 8 ms at 100 g with light damping (a fall across the drum takes
// ~7 ms; at 1000 g the overlaps grow so large that the Rayleigh step no
// longer resolves the stiffened contacts), gravity eased back to 1 g over
// 6 ms under strong damping (the compressed bed would otherwise spring
// apart), then 2 ms at 1 g with light damping.
void fast_settle(const Model& turning, State& s) {
  Model m = turning;
  m.drum->speed = SpeedSchedule{};  // at rest
  m.stage_start = s.time;
  m.global_damping_start = 0.0;
  m.global_damping_end = 1e300;
  const auto steps = [&](double t) { return std::max<int64_t>(1, static_cast<int64_t>(t / m.time_step)); };
  const double g_factor = 100.0;
  m.global_damping = 30.0;  // 1/s
  m.gravity = g_factor * turning.gravity;
  advance(m, s, steps(8e-3));
  m.global_damping = 500.0;
  for (int k = 1; k <= 30; ++k) {
    m.gravity = std::pow(g_factor, 1.0 - k / 30.0) * turning.gravity;
    advance(m, s, steps(2e-4));
  }
  m.global_damping = 20.0;
  advance(m, s, steps(2e-3));
}

}  // namespace

void override_laws(Model& model, const std::string& normal, const std::string& tangential) {
  const auto find = [](LawSlot slot, const std::string& name) -> std::optional<LawId> {
    if (name.empty()) return std::nullopt;
    const auto id = find_law(slot, name);
    if (!id) throw Error(fmt::format("bench: unknown {} law '{}'", slot_name(slot), name));
    return id;
  };
  const auto nl = find(LawSlot::normal, normal), tl = find(LawSlot::tangential, tangential);
  for (PairParams& pp : model.pair_params) {
    if (nl) pp.laws.normal = *nl;
    if (tl) pp.laws.tangential = *tl;
    const std::string why = incompatibility(pp.laws);
    if (!why.empty()) throw Error(fmt::format("bench: laws {} + {}: {}", normal, tangential, why));
  }
}

namespace {

std::string file_bytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot open scenario file", file));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::filesystem::path settle_cache(const std::string& bytes) {
  // The checkpoint format's version in the name: a new format settles afresh.
  return cache_dir() / fmt::format("drum-v{}-c{}-{:016x}.chk", kDrumSceneVersion, checkpoint_version,
                                   fnv1a(bytes.data(), bytes.size()));
}

}  // namespace

bool settled_drum_cached(const std::string& file) { return std::filesystem::exists(settle_cache(file_bytes(file))); }

SettledDrum settled_drum(const std::string& file) {
  const std::string bytes = file_bytes(file);
  Scenario sc = parse_scenario(bytes, file);
  if (!sc.model().drum) throw Error(fmt::format("{}: bench --case needs a drum scenario", file));
  size_t first_turning = 0;
  while (first_turning < sc.stages.size() && !turns(sc.stages[first_turning])) ++first_turning;
  if (first_turning == sc.stages.size())
    throw Error(fmt::format("{}: bench --case needs a stage in which the drum turns", file));

  const auto t0 = std::chrono::steady_clock::now();
  SettledDrum d;
  d.turning = sc.stages[first_turning].model;
  d.basis = first_turning > 0 ? fmt::format("the scenario's own stages before the drum turns ({}{})", sc.stages[0].name,
                                            first_turning > 1 ? ", ..." : "")
                              : std::string("fast settle in the resting drum (the scenario turns from its first step)");
  const std::filesystem::path cache = settle_cache(bytes);
  d.state = std::move(sc.state);
  d.from_cache = std::filesystem::exists(cache);
  if (d.from_cache) {
    read_checkpoint(cache, d.state);
  } else {
    if (sc.initial_checkpoint.empty())
      prepare(sc.model(), d.state);
    else
      adopt(sc.model(), d.state);
    if (first_turning > 0)
      for (size_t k = 0; k < first_turning; ++k) run_stage(sc.stages[k], d.state);
    else
      fast_settle(d.turning, d.state);
    std::filesystem::create_directories(cache.parent_path());
    write_checkpoint(cache, d.state);
  }
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return d;
}

void shuffle_particles(State& s, uint64_t seed) {
  std::vector<int32_t> order(s.particles.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937_64(seed));
  permute_state(s, order);
  s.pair_list_stale = true;
}

BedBenchResult time_turning_drum(SettledDrum& d, const DrumBenchOptions& o) {
  const int saved_threads = omp_get_max_threads();
  omp_set_num_threads(std::max(1, o.threads));
  Model& model = d.turning;
  State& s = d.state;
  override_laws(model, o.normal, o.tangential);
  if (o.sort_interval >= 0) model.sort_interval = o.sort_interval;
  // In today's cell order, as a run's last re-sort leaves it (a cached
  // settle keeps the order of the build that made it); then shuffled if asked.
  permute_state(s, cell_order(model, s.particles));
  s.pair_list_stale = true;
  if (o.shuffle_seed > 0) shuffle_particles(s, o.shuffle_seed);
  if (!o.lammps_data.empty()) write_lammps_data(model, s, o.lammps_data);
  if (std::getenv("DRUMDEM_BENCH_VERBOSE")) {  // describe the settled bed on stderr
    double cy = 0, cz = 0;
    for (size_t i = 0; i < s.particles.size(); ++i) {
      cy += s.particles.y[i] - model.drum->centre_y;
      cz += s.particles.z[i];
    }
    fmt::print(stderr, "settled: {} touching pairs, max speed {:.3g} m/s, t = {:.4g} s, mean y {:.4g}, z {:.4g}\n",
               count_contacts(model, s).pairs, max_speed(s.particles), s.time, cy / s.particles.size(),
               cz / s.particles.size());
  }
  // The drum turns from rest at the settled state's instant, as the first
  // turning stage of a run does; spin up, then time.
  model.stage_start = s.time;
  if (o.wet) {
    for (Spray& sp : model.sprays) {
      sp.start = s.time;
      sp.stop = INFINITY;
    }
  } else {
    model.sprays.clear();
  }
  const auto step = [&](int64_t k) {
    if (o.wet)
      advance_granulation(model, s, k, nullptr);
    else
      advance(model, s, k);
  };
  const auto t0 = std::chrono::steady_clock::now();
  const int64_t spin = o.spin_steps >= 0 ? o.spin_steps : kDefaultSpinSteps;
  step(spin);
  BedBenchResult r;
  r.scene_seconds = d.seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.scene_from_cache = d.from_cache;
  r.basis = d.basis;
  r.spin_steps = spin;

  const size_t n = s.particles.size();
  s.timing = PhaseTimes{};
  const int64_t builds = s.pairs.builds;
  const auto t1 = std::chrono::steady_clock::now();
  step(o.steps);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  r.n = static_cast<int>(n);
  r.threads = o.threads;
  r.steps = o.steps;
  r.particle_steps_per_second = double(n) * double(o.steps) / r.seconds;
  r.bytes_per_particle = double(s.bytes()) / double(n);
  r.rebuild_per_particle = double(s.pairs.rebuild_workspace) / double(n);
  if (std::getenv("DRUMDEM_BENCH_VERBOSE")) {  // the arrays behind bytes_per_particle, on stderr
    s.each_array([&](const char* name, size_t bytes) {
      if (bytes > 0) fmt::print(stderr, "memory: {:<22} {:8.1f} B/particle\n", name, double(bytes) / double(n));
    });
    fmt::print(stderr, "memory: {} open pair contacts ({} store entries, capacity {}), {} drum slots\n",
               s.pairs.open_contacts(), s.pairs.history.size(), s.pairs.history.capacity(), s.drum_load.size());
    if (!s.pairs.reverse_start.empty())
      fmt::print(stderr, "pairs: {} slots, {} between force blocks of {} particles\n", s.pairs.slots(),
                 s.pairs.reverse_start.back(), s.pairs.force_block);
  }
  r.peak_rss_per_particle = peak_rss_bytes() / double(n);
  // Touching by geometry (as the bed benchmark counts), drum contacts by flag.
  const int64_t touching = count_contacts(model, s).pairs;
  int64_t wall = 0;
  for (uint8_t a : s.drum_active) wall += a;
  r.contacts_per_particle = (2.0 * double(touching) + double(wall)) / double(n);
  r.slots_per_particle = double(s.pairs.slots()) / double(n);
  r.rebuilds = s.pairs.builds - builds;
  r.neighbours_seconds = s.timing.neighbours;
  r.contacts_seconds = s.timing.contacts;
  r.walls_seconds = s.timing.walls;
  r.integration_seconds = s.timing.integration;
  omp_set_num_threads(saved_threads);
  return r;
}

InfoProbe info_probe(const std::string& file, bool settle) {
  Scenario sc = load_scenario(file);
  InfoProbe p;
  const bool drum_turns = std::any_of(sc.stages.begin(), sc.stages.end(), turns);
  if (!sc.initial_checkpoint.empty()) {
    p.model = sc.model();
    p.state = std::move(sc.state);
    adopt(p.model, p.state);
    p.basis = fmt::format("the bed of the scenario's initial checkpoint ({})", sc.initial_checkpoint);
    p.settled = true;
  } else if (drum_turns && (settle || settled_drum_cached(file))) {
    const bool cached = settled_drum_cached(file);
    SettledDrum d = settled_drum(file);
    p.model = d.turning;
    p.model.stage_start = d.state.time;
    p.state = std::move(d.state);
    p.basis = fmt::format("the settled bed, drum turning ({}; {})", d.basis,
                          cached ? "cached by bench --case or info --settle" : "settled now, cached");
    p.settled = true;
  } else {
    p.model = sc.model();
    p.state = std::move(sc.state);
    prepare(p.model, p.state);
    p.basis = drum_turns ? std::string("the loose fill the run starts from (info --settle settles the bed first, "
                                       "once, cached)")
                         : std::string("the scenario's first stage from its initial state");
  }
  return p;
}

int64_t probe_warm_up_steps(int64_t steps, size_t n) {
  const int64_t spin = std::min<int64_t>(kProbeSpinUp, static_cast<int64_t>(2e8 / double(std::max<size_t>(n, 1))));
  return std::max<int64_t>({1, steps / 10, spin});
}

double median_rate(std::vector<double> rates) {
  if (rates.empty()) return 0.0;
  std::sort(rates.begin(), rates.end());
  const size_t m = rates.size() / 2;
  return rates.size() % 2 ? rates[m] : 0.5 * (rates[m - 1] + rates[m]);
}

ProbeRun probe_rate(const InfoProbe& probe, int64_t steps, bool wet) {
  ProbeRun r;
  State s = probe.state;
  Model model = probe.model;
  for (Spray& sp : model.sprays) {
    sp.start = s.time;
    sp.stop = INFINITY;
  }
  const auto step = [&](int64_t k) {
    if (wet && !model.sprays.empty())
      advance_granulation(model, s, k, nullptr);
    else
      advance(model, s, k);
  };
  try {
    step(probe_warm_up_steps(steps, s.particles.size()));
  } catch (const Error& e) {
    r.error = e.what();
    return r;
  }
  const int64_t step0 = s.step;
  std::vector<double> rates;
  const int64_t segments = std::clamp<int64_t>(steps, 1, kProbeSegments);
  for (int64_t k = 0; k < segments && r.error.empty(); ++k) {
    const int64_t before = s.step;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      step(steps * (k + 1) / segments - steps * k / segments);
    } catch (const Error& e) {
      r.error = e.what();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s.step > before && seconds > 0) rates.push_back(double(s.particles.size()) * double(s.step - before) / seconds);
  }
  r.steps = s.step - step0;
  r.rate = median_rate(rates);
  int64_t drum = 0;
  for (uint8_t a : s.drum_active) drum += a;
  const ContactCount c = count_contacts(model, s);
  r.contacts_per_particle =
      c.per_particle(s.particles.size()) + double(drum) / double(std::max<size_t>(s.particles.size(), 1));
  return r;
}

int64_t spray_steps(const Scenario& sc) {
  int64_t wet = 0;
  double t = sc.state.time;
  for (const StageSpec& st : sc.stages) {
    const double dt = st.model.time_step;
    if (!st.model.sprays.empty())
      for (int64_t k = 0; k < st.steps; ++k) {
        const double tk = t + double(k) * dt;  // a step is wet if a spray is on at its start
        wet += std::any_of(st.model.sprays.begin(), st.model.sprays.end(), [&](const Spray& sp) { return sp.on(tk); });
      }
    t += double(st.steps) * dt;
  }
  return wet;
}

double run_seconds_at(int64_t steps, size_t n, double rate) {
  return rate > 0.0 ? double(steps) * double(n) / rate : 0.0;
}

BedBenchResult run_drum_benchmark(const std::string& file, const DrumBenchOptions& o) {
  const int saved_threads = omp_get_max_threads();
  omp_set_num_threads(std::max(1, o.threads));  // the settle runs on the bench's threads too
  SettledDrum d = settled_drum(file);
  omp_set_num_threads(saved_threads);
  return time_turning_drum(d, o);
}

}  // namespace drumdem
