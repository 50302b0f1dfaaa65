// The drumdem command line. Every Error is printed as one line, exit code 1.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fmt/format.h>

#include "cli/analyze_command.hpp"
#include "cli/bench_command.hpp"
#include "cli/info_command.hpp"
#include "cli/render_command.hpp"
#include "core/error.hpp"
#include "run/runner.hpp"

int main(int argc, char** argv) {
  CLI::App app{"drumdem: discrete element simulation of rotating drums and drum granulation"};
  app.require_subcommand(1);

  std::string scenario, directory;
  drumdem::RunnerOptions run;
  auto* run_cmd = app.add_subcommand("run", "run a scenario file");
  run_cmd->add_option("scenario", scenario, "scenario file (TOML, see docs/scenario-format.md)")->required();
  run_cmd->add_option("--out", run.out, "output directory")->capture_default_str();
  run_cmd->add_option("--threads", run.threads, "OpenMP threads, 1 to 1024 (default: all cores)");
  run_cmd->add_flag("--quiet", run.quiet, "no progress lines");
  run_cmd->add_flag("--force", run.force, "replace the run the output directory holds");
  run_cmd->add_option("--max-steps", run.max_steps, "stop after this many steps, with a checkpoint that resume continues")
      ->check(CLI::PositiveNumber);

  auto* resume_cmd = app.add_subcommand("resume", "continue a stopped or killed run from its last checkpoint");
  resume_cmd->add_option("directory", directory, "output directory of the run")->required();
  resume_cmd->add_option("--threads", run.threads, "OpenMP threads (use the run's for a bit-identical result)");
  resume_cmd->add_flag("--quiet", run.quiet, "no progress lines");
  resume_cmd->add_option("--max-steps", run.max_steps, "stop after this many more steps, with a checkpoint")
      ->check(CLI::PositiveNumber);

  bool json = false;
  int info_threads = 0;
  auto* info_cmd = app.add_subcommand("info", "say what a scenario's run will be, before running it");
  info_cmd->add_option("scenario", scenario, "scenario file")->required();
  info_cmd->add_flag("--json", json, "print one JSON object");
  info_cmd->add_option("--threads", info_threads, "OpenMP threads for the quick timing");
  bool info_settle = false;
  info_cmd->add_flag("--settle", info_settle,
                     "time the estimate on the settled bed: settle it now if no cached one exists (cached)");

  drumdem::BenchOptions bench;
  auto* bench_cmd = app.add_subcommand("bench", "time the step loop (particle-steps per second)");
  bench_cmd->add_option("--threads", bench.threads, "OpenMP threads (default: 1 and 2)");
  bench_cmd->add_option("--particles", bench.particles, "number of spheres in the bed")->capture_default_str();
  bench_cmd->add_option("--steps", bench.steps, "timed steps")->capture_default_str();
  bench_cmd
      ->add_option("--case", bench.bench_case,
                   "bed (settled bed on a floor), large-drum (--particles spheres: the settled slice laid end "
                   "to end) or a drum scenario (name or file; its own settle, cached)")
      ->capture_default_str();
  bench_cmd->add_option("--slice", bench.slice, "large-drum: the drum scenario whose settled slice is laid end to end")
      ->capture_default_str();
  bench_cmd->add_option("--spin-steps", bench.spin_steps, "drum cases: untimed steps turning before the timed ones");
  bench_cmd->add_option("--sort-interval", bench.sort_interval,
                        "drum cases: re-sort the particles every N list builds, 0 never (default: the scenario's)");
  bench_cmd->add_option("--shuffle", bench.shuffle_seed,
                        "drum cases: number the settled particles in a random order (this seed) first, as many "
                        "revolutions mix a bed's memory order");
  bench_cmd->add_option("--normal", bench.normal, "drum cases: every pair's normal law instead (e.g. hertz)");
  bench_cmd->add_option("--tangential", bench.tangential,
                        "drum cases: every pair's tangential law instead (e.g. mindlin_no_slip)");
  bench_cmd->add_option("--lammps-data", bench.lammps_data,
                        "drum cases: write the settled state as a LAMMPS data file (and FILE.params)");
  bench_cmd->add_flag("--json", bench.json, "print one JSON object per thread count");

  drumdem::RenderCommandOptions render;
  auto* render_cmd = drumdem::add_render_subcommand(app, render);

  drumdem::AnalyzeCommandOptions analyze;
  auto* analyze_cmd = app.add_subcommand("analyze", "measure a run's flow: tables, summary.json, plots, report.html");
  analyze_cmd->add_option("directory", analyze.directory, "output directory of the run")->required();
  analyze_cmd->add_option("--from", analyze.analysis.from, "start of the window, s (default: the turning stage's)");
  analyze_cmd->add_option("--to", analyze.analysis.to, "end of the window, s (default: the last frame)");
  analyze_cmd->add_flag("--no-report", analyze.no_report, "tables and summary.json only, no plots");

  CLI11_PARSE(app, argc, argv);
  try {
    for (const auto* cmd : {run_cmd, resume_cmd, info_cmd, bench_cmd})
      if (*cmd && cmd->get_option("--threads")->count() > 0) {
        const int n = cmd == info_cmd ? info_threads : cmd == bench_cmd ? bench.threads : run.threads;
        if (n < 1 || n > 1024) throw drumdem::Error(fmt::format("--threads must lie in [1, 1024] (got {})", n));
      }
    if (*run_cmd) drumdem::run_scenario(scenario, run);
    if (*resume_cmd) drumdem::resume_run(directory, run);
    if (*info_cmd) return drumdem::info_command(scenario, json, info_threads, info_settle);
    if (*bench_cmd) return drumdem::bench_command(bench);
    if (*render_cmd) return drumdem::render_command(render);
    if (*analyze_cmd) return drumdem::analyze_command(analyze);
  } catch (const drumdem::Error& e) {
    fmt::print(stderr, "drumdem: error: {}\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "drumdem: internal error: {}\n", e.what());
    return 2;
  }
  return 0;
}
