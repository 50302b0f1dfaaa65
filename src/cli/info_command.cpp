#include "cli/info_command.hpp"

#include "cli/wait_policy.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "analysis/drum_numbers.hpp"
#include "bench/drum_scene.hpp"
#include "bench/scenes.hpp"
#include "core/error.hpp"
#include "scenario/scenario.hpp"
#include "sim/step.hpp"

namespace drumdem {
namespace {

// Revolutions in a stage: the integral of its speed schedule over its duration / 2 pi.
double stage_revolutions(const StageSpec& st) {
  if (!st.model.drum) return 0.0;
  const int n = 2000;
  double angle = 0.0;
  for (int k = 0; k < n; ++k) angle += st.model.drum->speed.speed_at((k + 0.5) * st.duration / n) * st.duration / n;
  return angle / (2.0 * std::numbers::pi);
}

}  // namespace

int info_command(const std::string& file, bool json, int threads, bool settle) {
  if (threads > 0) omp_set_num_threads(threads);
  Scenario sc = load_scenario(file);
  const Model& m = sc.model();
  const size_t n = sc.state.particles.size();
  const double g = norm(m.gravity);
  double speed = 0.0, revolutions = 0.0;
  for (const auto& st : sc.stages) {
    revolutions += stage_revolutions(st);
    if (st.model.drum)
      for (const auto& p : st.model.drum->speed.points) speed = std::max(speed, std::fabs(p.speed));
  }
  const double radius = m.drum ? m.drum->radius : 0.0;
  const double froude = m.drum && g > 0 ? froude_number(radius, speed, g) : 0.0;
  const double omega_c = m.drum && g > 0 ? critical_speed(g, 2.0 * radius, sc.mean_diameter) : 0.0;
  // The rate of this machine on the bed the run turns (bench/drum_scene.hpp:
  // info_probe), spun up first (probe_warm_up_steps), then about 1e7
  // particle-steps timed (a second or two) in five parts, the median
  // part's rate taken, on a copy: shorter probes varied by up to 50 % on a
  // loaded machine.
  const InfoProbe probe = info_probe(file, settle);
  const int64_t trial = std::clamp<int64_t>(int64_t(1e7 / double(std::max<size_t>(n, 1))), 5, 10000);
  const ProbeRun dry = probe_rate(probe, trial);
  const double rate = dry.rate;
  std::string trial_failed = dry.error;
  // Steps with a spray on run the granulation step (wetting, bonds, the JKR
  // reach): timed on their own, on the same bed with the sprays on.
  const int64_t wet_steps = spray_steps(sc);
  double wet_rate = 0.0;
  if (wet_steps > 0 && trial_failed.empty()) {
    const ProbeRun wet = probe_rate(probe, trial, true);
    wet_rate = wet.rate;
    trial_failed = wet.error;
  }
  const double expected =
      run_seconds_at(sc.total_steps() - wet_steps, n, rate) + run_seconds_at(wet_steps, n, wet_rate);
  const double trial_contacts = dry.contacts_per_particle;  // of the bed timed
  const int64_t trial_steps = dry.steps;
  // A loose fill that the probe left with few contacts runs faster than
  // the bed it will form: the estimate is then a lower bound. A small fill
  // may land during the probe, and is timed as landed.
  const bool loose = !probe.settled && trial_contacts < 1.0;
  const std::string basis = loose ? probe.basis + "; few contacts: a lower bound" : probe.basis;
  if (json) {
    // Valid JSON: strings escaped, a non-finite number as null.
    const auto num = [](double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string("null"); };
    const auto str = [](const std::string& v) {
      std::string out = "\"";
      for (const unsigned char c : v) {
        if (c == '"' || c == '\\')
          out += fmt::format("\\{}", char(c));
        else if (c < 0x20)
          out += fmt::format("\\u{:04x}", c);
        else
          out += char(c);
      }
      return out + "\"";
    };
    fmt::print(
        "{{\"scenario\": {}, \"particles\": {}, \"dimension\": {}, \"stages\": {}, \"drum_speed_rad_s\": {}, "
        "\"froude_number\": {}, \"critical_speed_rad_s\": {}, \"fraction_of_critical_speed\": {}, "
        "\"critical_time_step_s\": {}, \"time_step_s\": {}, \"steps\": {}, \"revolutions\": {}, "
        "\"expected_run_time_s\": {}, \"expected_run_time_is_lower_bound\": {}, \"estimate_basis\": {}, "
        "\"estimate_on_settled_bed\": {}, \"measured_particle_steps_per_second\": {}, \"trial_steps\": {}, "
        "\"trial_warm_up_steps\": {}, "
        "\"trial_contacts_per_particle\": {}, \"spray_steps\": {}, \"measured_wet_particle_steps_per_second\": {}, "
        "\"threads\": {}, \"trial_error\": {}}}\n",
        str(sc.file), n, m.dimension, sc.stages.size(), num(speed), num(froude), num(omega_c),
        num(omega_c > 0 ? speed / omega_c : 0.0), num(sc.critical_time_step), num(m.time_step), sc.total_steps(),
        num(revolutions), num(expected), loose, str(basis), probe.settled, num(rate), trial_steps,
        probe_warm_up_steps(trial, n), num(trial_contacts), wet_steps, num(wet_rate), omp_get_max_threads(),
        str(trial_failed));
    return 0;
  }
  fmt::print("scenario        {}\n", sc.file);
  fmt::print("particles       {} ({}D), mean diameter {:.4g} m\n", n, m.dimension, sc.mean_diameter);
  if (m.drum) {
    fmt::print("drum            radius {:.4g} m{}, top speed {:.4g} rad/s\n", radius,
               m.dimension == 3 ? fmt::format(", length {:.4g} m", m.drum->length) : "", speed);
    fmt::print(
        "speed           Froude number R w^2/g = {:.4g} (eq 2.2); {:.3g} of critical speed {:.4g} rad/s "
        "(eq 2.1)\n",
        froude, omega_c > 0 ? speed / omega_c : 0.0, omega_c);
  }
  fmt::print("time step       {:.4g} s = {:.3g} x critical {:.4g} s (Rayleigh, A.48)\n", m.time_step,
             m.time_step / sc.critical_time_step, sc.critical_time_step);
  for (const auto& st : sc.stages)
    fmt::print("stage {:<10}{:.6g} s, {} steps, {:.3f} revolutions\n", st.name, st.duration, st.steps,
               stage_revolutions(st));
  fmt::print("total           {} steps, {:.3f} revolutions\n", sc.total_steps(), revolutions);
  fmt::print(
      "expected time   {}{:.0f} s ({:.2g} h) on {} thread(s): {} steps x {} particles at {:.3g} "
      "particle-steps/s\n",
      loose ? "at least " : "", expected, expected / 3600.0, omp_get_max_threads(), sc.total_steps() - wet_steps, n,
      rate);
  fmt::print("                measured over {} steps, after {} untimed, on {}; {:.2f} contacts/particle after them\n",
             trial_steps, probe_warm_up_steps(trial, n), basis, trial_contacts);
  if (wet_steps > 0)
    fmt::print(
        "                {} steps with a spray on at {:.3g} particle-steps/s (the granulation step, sprays on)\n",
        wet_steps, wet_rate);
  fmt::print("threads wait    {}\n", omp_wait_description());
  if (!trial_failed.empty()) fmt::print("WARNING         the quick trial run failed: {}\n", trial_failed);
  return 0;
}

}  // namespace drumdem
