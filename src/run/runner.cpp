#include "run/runner.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <memory>
#include <numbers>

#include "analysis/drum_numbers.hpp"
#include "analysis/monitors.hpp"
#include "core/error.hpp"
#include "core/kill_point.hpp"
#include "granulation/granulation.hpp"
#include "granulation/granules.hpp"
#include "io/checkpoint.hpp"
#include "io/csv_file.hpp"
#include "io/csv_recorder.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_frames.hpp"
#include "io/run_directory.hpp"
#include "io/run_reader.hpp"
#include "io/vtk.hpp"
#include "sim/step.hpp"

namespace fs = std::filesystem;

namespace drumdem {
namespace {

constexpr int max_threads = 1024;
constexpr const char* monitors_header =
    "time_s,stage,particle_contacts,wall_contacts,mean_speed_m_s,max_speed_m_s,com_x_m,com_y_m,com_z_m,"
    "kinetic_energy_J,porosity,drum_speed_rad_s,drum_revolutions,drum_force_x_N,drum_force_y_N,drum_force_z_N,"
    "drive_torque_N_m,drive_power_W,bed_angular_velocity_rad_s,wall_slip_ratio,filling_angle_deg,fill_fraction,"
    "repose_deg,critical_wall_friction,wall_friction";
constexpr const char* frames_header = "frame,time_s,step,stage,particles_file,contacts_file\n";
// Frame k's drum file (io/vtk.hpp: write_drum_vtp), beside its particles and contacts.
std::string drum_frame_file(int64_t k) { return fmt::format("frames/drum_{:06d}.vtp", k); }

// Progress on a terminal (one rewritten line) or as periodic log lines.
class ProgressLine {
 public:
  ProgressLine(bool quiet, int64_t total_steps, size_t particles)
      : quiet_(quiet), terminal_(isatty(STDOUT_FILENO)), total_(total_steps), particles_(particles) {}
  void update(const State& s, int64_t steps_done, const std::string& stage, bool force = false) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_ < std::chrono::seconds(terminal_ ? 1 : 30)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const int64_t done_here = steps_done - first_;
    const double rate = elapsed > 0 ? double(done_here) * double(particles_) / elapsed : 0.0;
    const double eta = done_here > 0 ? elapsed * double(total_ - steps_done) / double(done_here) : 0.0;
    fmt::print("{}[{}] t = {:.5f} s  {:.3f} rev  step {}/{}  {:.3g} particle-steps/s  ETA {:.0f} s{}",
               terminal_ ? "\r" : "", stage, s.time, s.drum_angle / (2.0 * std::numbers::pi), steps_done, total_,
               rate, eta, terminal_ ? "    " : "\n");
    std::fflush(stdout);
  }
  void start_at(int64_t steps_done) { first_ = steps_done; }
  void finish() {
    if (!quiet_ && terminal_) fmt::print("\n");
  }

 private:
  bool quiet_, terminal_;
  int64_t total_;
  size_t particles_;
  int64_t first_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
};

struct Outputs {
  std::unique_ptr<CsvRecorder> records;
  CsvFile monitors, frames;
  std::unique_ptr<Hdf5FrameWriter> hdf5;
  std::unique_ptr<PvdSeries> drum_pvd;
  std::unique_ptr<PvdSeries> particles_pvd, contacts_pvd;
  CsvFile granules, bond_events;  // granulation runs (sprays) only
  std::vector<BondEvent> events;  // bond events not yet written
};

// A run with sprays writes granules.csv, bond_events.csv and the granulation monitors.
bool has_sprays(const Scenario& sc) { return !sc.model().sprays.empty(); }

// drive_torque: the torque the motor applies to hold the drum's speed against
// the bed (minus the bed's torque on the drum about its axis); drive_power =
// drive_torque x omega, the power draw.
void write_monitors(CsvFile& f, const Model& model, const State& s, const Monitors& m) {
  const double speed = model.drum ? model.drum->speed.speed_at(s.time - model.stage_start) : 0.0;
  f.print(
      "{:.9e},{},{},{},{:.9e},{:.9e},{:.12e},{:.12e},{:.12e},{:.9e},{:.6f},{:.9e},{:.9e},{:.9e},"
      "{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}",
      s.time, s.progress.stage, m.particle_contacts, m.wall_contacts, m.mean_speed, m.max_speed, m.centre_of_mass.x,
      m.centre_of_mass.y, m.centre_of_mass.z, m.kinetic_energy, m.porosity, speed,
      s.drum_angle / (2.0 * std::numbers::pi), m.drum_force.x, m.drum_force.y, m.drum_force.z, -m.drum_axial_torque,
      -m.drum_axial_torque * speed, m.slip.bed_angular_velocity, m.slip.wall_slip_ratio, m.slip.filling_angle_deg,
      m.slip.fill_fraction, m.slip.repose_deg, m.slip.critical_wall_friction, m.slip.wall_friction);
  f.write(model.sprays.empty() ? "\n" : granulation_monitor_values(model, s) + "\n");
}

void write_frame(Outputs& o, const Scenario& sc, const Model& model, State& s, const fs::path& dir) {
  const int64_t k = s.progress.frames;
  const std::string pf = fmt::format("frames/particles_{:06d}.vtp", k), cf = fmt::format("frames/contacts_{:06d}.vtp", k);
  const ContactForces contacts = contact_forces(model, s);  // of this instant, for both formats
  if (sc.write_vtk) {
    write_particles_vtp(dir / pf, s);
    write_contacts_vtp(dir / cf, s, contacts);
    o.particles_pvd->add(s.time, dir / pf);
    o.contacts_pvd->add(s.time, dir / cf);
    // A shaped drum at this frame's angle, for ParaView (a cylinder's run keeps its files as they were).
    if (model.drum && (model.drum->facets > 0 || model.drum->lifters.count > 0)) {
      const fs::path df = dir / drum_frame_file(k);
      write_drum_vtp(df, model, s);
      o.drum_pvd->add(s.time, df);
    }
  }
  if (o.hdf5) o.hdf5->write_frame(model, s, contacts, sc.stages[s.progress.stage].name);
  if (o.granules) o.granules.write(granules_csv_row(s.time, find_granules(model, s), s.particles));
  o.frames.print("{},{:.17g},{},{},{},{}\n", k, s.time, s.step, s.progress.stage, sc.write_vtk ? pf : "",
             sc.write_vtk ? cf : "");
  ++s.progress.frames;
}

// The lengths of the CSV outputs go into the state, so that a resume cuts
// them back to this instant.
void record_output_lengths(Outputs& o, State& s) {
  int64_t rec[3];
  if (o.records) o.records->offsets(rec);
  else rec[0] = rec[1] = rec[2] = -1;
  s.progress.output_bytes[0] = rec[0];
  s.progress.output_bytes[1] = rec[1];
  s.progress.output_bytes[2] = rec[2];
  s.progress.output_bytes[3] = o.monitors.flush_and_tell();
  s.progress.output_bytes[4] = o.frames.flush_and_tell();
  s.progress.output_bytes[5] = o.granules ? o.granules.flush_and_tell() : -1;
  s.progress.output_bytes[6] = o.bond_events ? o.bond_events.flush_and_tell() : -1;
}

void save_checkpoint(Outputs& o, State& s, const fs::path& path) {
  record_output_lengths(o, s);
  write_checkpoint(path, s);
}

// Rebuild the .pvd series from frames.csv (resume); the drum's files go by
// frame number.
void reload_pvd(const fs::path& dir, PvdSeries& particles, PvdSeries& contacts, PvdSeries& drum) {
  for (const FrameIndexRow& row : read_frame_index(dir / "frames.csv")) {
    if (row.particles_file.empty()) continue;
    particles.add(row.time, dir / row.particles_file);
    contacts.add(row.time, dir / row.contacts_file);
    std::error_code ec;
    if (fs::exists(dir / drum_frame_file(row.frame), ec)) drum.add(row.time, dir / drum_frame_file(row.frame));
  }
}

void open_outputs(Outputs& o, const Scenario& sc, const State& s, const fs::path& dir, bool resume) {
  const int64_t* at = resume ? s.progress.output_bytes : nullptr;
  if (!sc.record.empty())
    o.records = std::make_unique<CsvRecorder>(dir.string(), sc.record.particles, sc.record.contacts,
                                              sc.record.wall_contacts, s, at);
  const std::string extra = has_sprays(sc) ? granulation_monitor_header(sc.model()) : "";
  o.monitors = CsvFile((dir / "monitors.csv").string(), std::string(monitors_header) + extra + "\n", resume ? at[3] : -1);
  if (has_sprays(sc)) {
    o.granules = CsvFile((dir / "granules.csv").string(), granules_csv_header(), resume ? at[5] : -1);
    o.bond_events = CsvFile((dir / "bond_events.csv").string(), bond_events_csv_header(), resume ? at[6] : -1);
  }
  o.frames = CsvFile((dir / "frames.csv").string(), frames_header, resume ? at[4] : -1);
  std::error_code made;
  fs::create_directories(dir / "frames", made);
  if (made)
    throw Error(fmt::format("{}: cannot create: {}", (dir / "frames").string(), io_failure_reason(made.value())));
  if (sc.write_hdf5) {
    const fs::path h5 = dir / "trajectory.h5";
    std::error_code ec;
    const bool missing = resume && !fs::exists(h5, ec);
    o.hdf5 = std::make_unique<Hdf5FrameWriter>(h5, resume);
    if (resume) {
      const int64_t kept = o.hdf5->truncate(s.progress.frames);
      if (kept < s.progress.frames)
        fmt::print(stderr, "drumdem: warning: {}: {}; it holds {} of the {} frames written before the checkpoint, "
                           "and the frames from {} on\n",
                   h5.string(), missing ? "was missing and is started anew" : "lacks frames", kept,
                   s.progress.frames, s.progress.frames);
    }
  }
  o.particles_pvd = std::make_unique<PvdSeries>(dir / "particles.pvd");
  o.contacts_pvd = std::make_unique<PvdSeries>(dir / "contacts.pvd");
  o.drum_pvd = std::make_unique<PvdSeries>(dir / "drum.pvd");
  if (resume) {
    o.frames.flush_and_tell();
    reload_pvd(dir, *o.particles_pvd, *o.contacts_pvd, *o.drum_pvd);
  }
}

bool due(int64_t step, int64_t every) { return every > 0 && step % every == 0; }

// Steps to the next output event of the stage, at most `cap`.
int64_t steps_to_next_event(const StageSpec& st, int64_t step, int64_t cap) {
  int64_t n = std::min(cap, st.steps - step);
  for (int64_t every : {st.output.record_every, st.output.monitor_every, st.output.frame_every,
                        st.output.checkpoint_every})
    if (every > 0) n = std::min(n, every - step % every);
  return std::max<int64_t>(n, 1);
}

void run_stages(const Scenario& sc, State& s, const fs::path& dir, const RunnerOptions& opt, bool resume) {
  Outputs out;
  open_outputs(out, sc, s, dir, resume);
  // A checkpoint of the start: a run killed at any later instant can resume.
  if (!resume) save_checkpoint(out, s, dir / "checkpoint.bin");
  const int64_t total = sc.total_steps();
  int64_t done_before = 0;
  for (int32_t k = 0; k < s.progress.stage; ++k) done_before += sc.stages[k].steps;
  ProgressLine progress(opt.quiet, total, s.particles.size());
  progress.start_at(done_before + s.progress.stage_step);

  const fs::path checkpoint = dir / "checkpoint.bin";
  int64_t budget = opt.max_steps > 0 ? opt.max_steps : std::numeric_limits<int64_t>::max();  // --max-steps
  for (; s.progress.stage < static_cast<int32_t>(sc.stages.size()); ++s.progress.stage) {
    const StageSpec& st = sc.stages[s.progress.stage];
    Model model = st.model;
    if (s.progress.stage_step == 0) s.progress.stage_start = s.time;
    model.stage_start = s.progress.stage_start;
    if (s.progress.stage_step == 0) {  // outputs at the stage's first instant
      if (out.records && st.output.record_every > 0) out.records->write(model, s);
      if (st.output.monitor_every > 0) write_monitors(out.monitors, model, s, measure_monitors(model, s));
      if (st.output.frame_every > 0) write_frame(out, sc, model, s, dir);
    }
    bool stop = false;
    while (s.progress.stage_step < st.steps && !stop) {
      if (budget == 0) {  // a pause, not an end: the checkpoint is where resume continues
        save_checkpoint(out, s, checkpoint);
        progress.finish();
        if (!opt.quiet)
          fmt::print("stopped after {} steps (--max-steps) at t = {:.6g} s; continue with 'drumdem resume {}'\n",
                     opt.max_steps, s.time, dir.string());
        return;
      }
      const int64_t n = steps_to_next_event(st, s.progress.stage_step, std::min<int64_t>(2000, budget));
      budget -= n;
      advance_granulation(model, s, n, &out.events);
      if (!out.events.empty()) {
        if (out.bond_events) out.bond_events.write(bond_events_csv_rows(out.events));
        out.events.clear();
      }
      kill_point("step");
      const int64_t k = s.progress.stage_step += n;
      if (out.records && due(k, st.output.record_every)) out.records->write(model, s);
      if (due(k, st.output.monitor_every)) {
        const Monitors m = measure_monitors(model, s);
        write_monitors(out.monitors, model, s, m);
        stop = st.stop_max_speed > 0.0 && s.time - model.stage_start >= st.stop_after &&
               m.max_speed < st.stop_max_speed;
        if (stop) s.progress.stage_step = st.steps;  // the stage is over: a checkpoint now must say so
      }
      if (due(k, st.output.frame_every)) write_frame(out, sc, model, s, dir);
      if (due(k, st.output.checkpoint_every)) save_checkpoint(out, s, checkpoint);
      progress.update(s, done_before + k, st.name);
    }
    if (stop && !opt.quiet)
      fmt::print("\n[{}] stopped at t = {:.5f} s: every particle slower than {} m/s\n", st.name, s.time,
                 st.stop_max_speed);
    done_before += st.steps;
    s.progress.stage_step = 0;
    // The state at the end of each stage, to start other scenarios from ([initial] checkpoint).
    State copy = s;
    ++copy.progress.stage;
    write_checkpoint(dir / fmt::format("{}.chk", st.name), copy);
  }
  s.progress.finished = 1;
  progress.update(s, total, sc.stages.back().name, true);
  progress.finish();
  // final.chk before the checkpoint that says "finished": a kill between the
  // two resumes from the previous checkpoint and writes final.chk again.
  record_output_lengths(out, s);
  write_checkpoint(dir / "final.chk", s);
  write_checkpoint(checkpoint, s);
}

void copy_scenario(const std::string& file, const fs::path& dir) {
  std::error_code ec;
  fs::copy_file(file, dir / "scenario.toml", fs::copy_options::overwrite_existing, ec);
  if (ec)
    throw Error(fmt::format("{}: cannot copy scenario into {}: {}", file, dir.string(), io_failure_reason(ec.value())));
}

// OpenMP threads: 0 keeps OpenMP's default (all cores). More threads than
// cores oversubscribe them: each step then waits for descheduled threads.
void set_threads(int threads) {
  if (threads == 0) return;
  if (threads < 1 || threads > max_threads)
    throw Error(fmt::format("--threads must lie in [1, {}] (got {})", max_threads, threads));
  if (threads > omp_get_num_procs())
    fmt::print(stderr, "drumdem: warning: {} threads on {} cores; each step waits for the threads that do not get "
                       "a core, so the run is slower than with --threads {}\n",
               threads, omp_get_num_procs(), omp_get_num_procs());
  omp_set_num_threads(threads);
}

// The run's progress from a checkpoint agrees with the scenario's stages.
void check_progress(const Scenario& sc, const State& s, const fs::path& file) {
  const RunProgress& p = s.progress;
  const auto bad = [&](const std::string& why) {
    throw Error(fmt::format("{}: inconsistent with the run's scenario.toml: {}", file.string(), why));
  };
  const int32_t stages = static_cast<int32_t>(sc.stages.size());
  if (p.finished != 0 && p.finished != 1) bad("finished flag");
  if (p.stage < 0 || p.stage > stages || (p.stage == stages && !p.finished)) bad(fmt::format("stage {}", p.stage));
  if (p.stage < stages && (p.stage_step < 0 || p.stage_step > sc.stages[p.stage].steps))
    bad(fmt::format("step {} of stage {}", p.stage_step, p.stage));
  if (p.frames < 0) bad("frame count");
  for (int64_t b : p.output_bytes)
    if (b < -1) bad("output lengths");
  if (!std::isfinite(s.time) || !std::isfinite(p.stage_start)) bad("time");
}

void print_summary(const Scenario& sc, const fs::path& dir) {
  const Model& m = sc.model();
  fmt::print("{}: {} particles, {}D, time step {:.4g} s ({:.3g} of critical {:.4g} s), {} stage(s), {} steps\n",
             sc.file, sc.state.particles.size(), m.dimension, m.time_step, m.time_step / sc.critical_time_step,
             sc.critical_time_step, sc.stages.size(), sc.total_steps());
  fmt::print("output: {}\n", dir.string());
}

}  // namespace

void run_scenario(const std::string& file, const RunnerOptions& opt) {
  set_threads(opt.threads);
  Scenario sc = load_scenario(file);  // every input check before anything is written
  const fs::path dir = opt.out;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw Error(fmt::format("{}: exists and is not a directory; give --out a directory", dir.string()));
  if (fs::is_directory(dir, ec) && !opt.force) {
    const std::vector<std::string> found = run_outputs_in(dir);
    if (!found.empty())
      throw Error(fmt::format("{}: holds a run ({}{}); continue it with 'drumdem resume {}', or replace it with "
                              "--force",
                              dir.string(), found.front(), found.size() > 1 ? fmt::format(" and {} more", found.size() - 1) : "",
                              dir.string()));
  }
  fs::create_directories(dir, ec);
  if (ec) throw Error(fmt::format("{}: cannot create output directory: {}", dir.string(), io_failure_reason(ec.value())));
  const RunLock lock(dir);
  if (opt.force) remove_run_outputs(dir);
  copy_scenario(file, dir);
  State& s = sc.state;
  s.run = new_run_tag(file_hash(dir / "scenario.toml"), sc.model().dimension);
  write_run_identity(dir, s.run, fs::absolute(file).string());
  if (!opt.quiet) print_summary(sc, dir);
  if (sc.initial_checkpoint.empty()) prepare(sc.model(), s);
  else adopt(sc.model(), s);
  s.progress = RunProgress{};
  const auto start = std::chrono::steady_clock::now();
  run_stages(sc, s, dir, opt, false);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!opt.quiet && s.progress.finished)  // not after a --max-steps pause
    fmt::print("done: {} steps of {} particles in {:.1f} s ({:.3g} particle-steps/s); outputs in {}\n",
               sc.total_steps(), s.particles.size(), wall,
               wall > 0 ? double(sc.total_steps()) * double(s.particles.size()) / wall : 0.0, dir.string());
}

void resume_run(const std::string& directory, const RunnerOptions& opt) {
  set_threads(opt.threads);
  const fs::path dir = directory;
  const RunIdentity id = read_run_identity(dir);
  const RunLock lock(dir);
  const uint64_t hash = file_hash(dir / "scenario.toml");
  if (hash != id.tag.scenario_hash)
    throw Error(fmt::format("{}: scenario.toml was changed after the run started (its hash is {:016x}, run.toml "
                            "says {:016x}); put the original back, or start a new run",
                            dir.string(), hash, id.tag.scenario_hash));
  const fs::path checkpoint = dir / "checkpoint.bin";
  std::error_code ec;
  if (!fs::exists(checkpoint, ec))
    throw Error(fmt::format("{}: no checkpoint.bin: the run stopped before its first checkpoint (or has no "
                            "checkpoint_interval); start it again with 'drumdem run {} --out {} --force'",
                            dir.string(), (dir / "scenario.toml").string(), dir.string()));
  State saved;
  try {
    read_checkpoint(checkpoint, saved);
  } catch (const Error& e) {  // a damaged file is never taken: say what can be done instead
    throw Error(fmt::format("{}; the run cannot resume from it: start it again with 'drumdem run {} --out {} --force' "
                            "(its stage checkpoints, <stage>.chk, can start a scenario: [initial] checkpoint)",
                            e.what(), (dir / "scenario.toml").string(), dir.string()));
  }
  if (saved.run.run_id[0] != id.tag.run_id[0] || saved.run.run_id[1] != id.tag.run_id[1] ||
      saved.run.scenario_hash != id.tag.scenario_hash)
    throw Error(fmt::format("{}: belongs to another run (run id {}; this directory's run is {}); it cannot "
                            "continue this run",
                            checkpoint.string(), run_id_hex(saved.run), run_id_hex(id.tag)));
  Scenario sc = load_run_scenario(directory, &saved);
  check_progress(sc, sc.state, checkpoint);
  State& s = sc.state;
  if (s.progress.finished) {
    if (!opt.quiet) fmt::print("{}: the run is already complete (t = {:.6g} s)\n", dir.string(), s.time);
    return;
  }
  if (!opt.quiet)
    fmt::print("resuming {} at t = {:.6g} s (stage {}, step {})\n", dir.string(), s.time,
               sc.stages[s.progress.stage].name, s.progress.stage_step);
  run_stages(sc, s, dir, opt, true);
}

}  // namespace drumdem
