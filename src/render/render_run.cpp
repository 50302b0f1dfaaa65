#include "render/render_run.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "boundary/drum.hpp"
#include "core/error.hpp"
#include "core/periodic.hpp"
#include "io/checkpoint.hpp"
#include "render/frame_reader.hpp"
#include "scenario/scenario.hpp"

namespace fs = std::filesystem;

namespace drumdem {
namespace {

struct FrameRow {
  double time = 0.0;
  int64_t step = 0;
  int32_t stage = 0;
};

// frames.csv: frame,time_s,step,stage,...
std::vector<FrameRow> read_frames_csv(const fs::path& file) {
  std::vector<FrameRow> rows;
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) return rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string frame, time, step, stage;
    if (!std::getline(ss, frame, ',') || !std::getline(ss, time, ',') || !std::getline(ss, step, ',') ||
        !std::getline(ss, stage, ','))
      break;
    rows.push_back({std::stod(time), std::stoll(step), std::stoi(stage)});
  }
  return rows;
}

// The run as the renderer needs it: each stage's model, when it began, and
// the drum angle at any time.
struct Run {
  fs::path dir;
  Scenario scenario;
  std::vector<FrameRow> rows;
  std::vector<double> stage_start;  // s
  double reference_speed = 0.0;     // rad/s

  int32_t stage_of(int64_t frame, int64_t step) const {
    if (frame >= 0 && size_t(frame) < rows.size() && rows[frame].step == step) return rows[frame].stage;
    int64_t end = 0;  // the stage whose steps hold `step` (no frames.csv)
    for (size_t k = 0; k < scenario.stages.size(); ++k)
      if (step < (end += scenario.stages[k].steps)) return static_cast<int32_t>(k);
    return static_cast<int32_t>(scenario.stages.size()) - 1;
  }
  Model model(int32_t stage) const {
    Model m = scenario.stages[stage].model;
    m.stage_start = stage_start[stage];
    return m;
  }
  double drum_angle(int32_t stage, double time) const {
    double angle = 0.0;
    for (int32_t k = 0; k <= stage; ++k) {
      const auto& d = scenario.stages[k].model.drum;
      const double end = k < stage ? stage_start[k + 1] : time;
      if (d) angle += drum_angle_increment(d->speed, 0.0, end - stage_start[k]);
    }
    return angle;
  }
};

Run load_run(const fs::path& dir) {
  Run run;
  run.dir = dir;
  run.scenario = load_run_scenario(dir.string());
  run.rows = read_frames_csv(dir / "frames.csv");
  const auto& stages = run.scenario.stages;
  run.stage_start.assign(stages.size(), 0.0);
  for (size_t k = 0; k < stages.size(); ++k) {
    run.stage_start[k] = k == 0 ? 0.0 : run.stage_start[k - 1] + double(stages[k - 1].steps) * stages[k - 1].model.time_step;
    for (const FrameRow& r : run.rows)  // a stage's first frame is written at its start
      if (r.stage == int32_t(k)) { run.stage_start[k] = r.time; break; }
  }
  // Colour bands against the last stage's drum speed (a settling stage turns at 0).
  for (auto k = stages.rbegin(); k != stages.rend() && run.reference_speed == 0.0; ++k)
    if (k->model.drum)
      for (const auto& pt : k->model.drum->speed.points)
        run.reference_speed = std::max(run.reference_speed, std::fabs(pt.speed));
  return run;
}

// A frame as a picture: contacts by index, partners at their minimum image.
Picture picture_of_frame(const Model& model, Hdf5Frame&& f, double drum_angle) {
  Picture pic;
  pic.time = f.time;
  pic.drum_angle = drum_angle;
  pic.particles = std::move(f.particles);
  const Particles& p = pic.particles;
  std::unordered_map<int32_t, int32_t> index;
  for (size_t i = 0; i < p.size(); ++i) index[p.id[i]] = static_cast<int32_t>(i);
  auto at = [&](int32_t id) {
    const auto it = index.find(id);
    if (it == index.end()) throw Error(fmt::format("frame {}: a contact names particle id {}, not in the frame", f.index, id));
    return it->second;
  };
  const Vec3 len = model.domain.length();
  const PeriodicImage image(model.domain.periodic, {len.x, len.y, len.z});
  for (const Hdf5Frame::Pair& c : f.pairs) {
    const int32_t i = at(c.a), j = at(c.b);
    const Vec3 d = p.position(j) - p.position(i);
    pic.contacts.push_back(
        {i, j, p.position(i) + Vec3{image.fold(0, d.x), image.fold(1, d.y), image.fold(2, d.z)}, c.normal_force});
  }
  for (const Hdf5Frame::Wall& c : f.walls) {
    if (c.wall < 0 || size_t(c.wall) >= model.walls.size()) continue;
    const int32_t i = at(c.particle);
    const PlaneWall& w = model.walls[c.wall];
    const Vec3 x = p.position(i);
    pic.contacts.push_back({i, -1, x - dot(x - (w.point + f.time * w.velocity), w.normal) * w.normal, c.normal_force});
  }
  add_drum_contacts(model, p, {}, pic.contacts);
  return pic;
}

// One picture to draw: a frame of trajectory.h5, or the checkpointed state.
struct Shot {
  int64_t number = 0;     // image number
  int64_t frame = -1;     // HDF5 frame, or -1: the checkpoint
};

// "vel", or "vel_arrows" for the arrow pictures (the thesis's vel; its cvel are the discs).
std::string image_prefix(const RenderOptions& o) {
  const bool arrows = o.arrows && (o.style == RenderStyle::vel || o.style == RenderStyle::tvel || o.style == RenderStyle::rvel);
  return fmt::format("{}{}", render_style_name(o.style), arrows ? "_arrows" : "");
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// images -> movie through ffmpeg reading PNGs on its standard input.
bool make_movie(const fs::path& ffmpeg, const std::vector<fs::path>& images, const fs::path& mp4, std::string& error) {
  const std::string cmd = fmt::format(
      "{} -y -loglevel error -f image2pipe -framerate 25 -i - -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' "
      "-pix_fmt yuv420p {}",
      shell_quote(ffmpeg.string()), shell_quote(mp4.string()));
  // An ffmpeg that stops reading must not kill us with SIGPIPE: it says why itself.
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &previous);
  FILE* pipe = popen(cmd.c_str(), "w");
  if (!pipe) {
    sigaction(SIGPIPE, &previous, nullptr);
    error = "cannot start ffmpeg";
    return false;
  }
  bool ok = true;
  for (const fs::path& png : images) {
    std::ifstream in(png, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (std::fwrite(bytes.data(), 1, bytes.size(), pipe) != bytes.size()) { ok = false; break; }
  }
  const int status = pclose(pipe);
  sigaction(SIGPIPE, &previous, nullptr);
  if (!ok || status != 0) {
    error = fmt::format("ffmpeg failed (status {}) making {}", WIFEXITED(status) ? WEXITSTATUS(status) : status,
                        mp4.string());
    return false;
  }
  return true;
}

}  // namespace

fs::path find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const fs::path p = fs::path(dir.empty() ? "." : dir) / name;
    if (fs::is_regular_file(p) && access(p.c_str(), X_OK) == 0) return p;
  }
  return {};
}

RenderRunResult render_run(const fs::path& dir, const RenderRunOptions& o) {
  RenderRunResult result;
  auto note = [&](const std::string& s) {
    result.notes.push_back(s);
    if (o.on_note) o.on_note(s);
  };
  const Run run = load_run(dir);
  const fs::path h5 = dir / "trajectory.h5";
  const int64_t frames = fs::exists(h5) ? hdf5_frame_count(h5) : 0;
  fs::path chk = dir / "final.chk";
  if (!fs::exists(chk)) chk = dir / "checkpoint.bin";
  const bool have_chk = fs::exists(chk);
  State state;
  if (have_chk) read_checkpoint(chk, state);

  std::vector<Shot> shots;
  if (o.frames == RenderRunOptions::Frames::last) {
    if (have_chk) {
      int64_t number = frames;  // later than every frame: one past the last
      if (frames > 0) {
        const Hdf5Frame last = read_hdf5_frame(h5, frames - 1);
        if (last.step == state.step) number = frames - 1;
      }
      shots.push_back({number, -1});
    } else if (frames > 0) {
      shots.push_back({frames - 1, frames - 1});
    } else {
      throw Error(fmt::format("{}: nothing to render (no final.chk, checkpoint.bin or trajectory.h5 frames)",
                              dir.string()));
    }
  } else {
    if (frames == 0)
      throw Error(fmt::format("{}: no frames in {} (the run wrote none); render the final state with --last",
                              dir.string(), h5.string()));
    if (o.frames == RenderRunOptions::Frames::one) {
      if (o.frame < 0 || o.frame >= frames)
        throw Error(fmt::format("{}: frame {} is not in trajectory.h5 (it has frames 0-{})", dir.string(), o.frame,
                                frames - 1));
      shots.push_back({o.frame, o.frame});
    } else {
      if (o.every < 1) throw Error(fmt::format("--every must be at least 1 (got {})", o.every));
      for (int64_t k = 0; k < frames; k += o.every) shots.push_back({k, k});
    }
  }

  const fs::path images = dir / "images";
  std::error_code ec;
  fs::create_directories(images, ec);
  if (ec) throw Error(fmt::format("{}: cannot create the directory: {}", images.string(), ec.message()));

  std::vector<std::vector<fs::path>> per_style(o.styles.size());
  for (const Shot& shot : shots) {
    Model model;
    Picture pic;
    if (shot.frame < 0) {
      const int32_t stage = std::min<int32_t>(state.progress.stage, int32_t(run.scenario.stages.size()) - 1);
      model = run.scenario.stages[stage].model;
      model.stage_start = state.progress.stage_start;
      pic = picture_of(model, state);
    } else {
      Hdf5Frame f = read_hdf5_frame(h5, shot.frame);
      const int32_t stage = run.stage_of(shot.frame, f.step);
      model = run.model(stage);
      const double angle = run.drum_angle(stage, f.time);
      pic = picture_of_frame(model, std::move(f), angle);
    }
    for (size_t k = 0; k < o.styles.size(); ++k) {
      RenderOptions ro;
      ro.style = o.styles[k];
      ro.size = o.size;
      ro.arrows = o.arrows;
      ro.reference_speed = run.reference_speed;
      const fs::path png = images / fmt::format("{}_{:06d}.png", image_prefix(ro), shot.number);
      render_png(png, model, pic, ro);
      per_style[k].push_back(png);
      result.written.push_back(png);
      if (o.on_written) o.on_written(png);
    }
  }

  if (o.movie) {
    const fs::path ffmpeg = find_on_path("ffmpeg");
    if (ffmpeg.empty()) {
      note(ffmpeg_missing);
    } else {
      for (size_t k = 0; k < o.styles.size(); ++k) {
        RenderOptions ro;
        ro.style = o.styles[k];
        ro.arrows = o.arrows;
        const fs::path mp4 = images / fmt::format("{}.mp4", image_prefix(ro));
        std::string error;
        if (make_movie(ffmpeg, per_style[k], mp4, error)) {
          result.written.push_back(mp4);
          if (o.on_written) o.on_written(mp4);
        } else {
          result.movie_failed = true;
          note(error);
        }
      }
    }
  }
  return result;
}

}  // namespace drumdem
