#include "render/render_run.hpp"

#include <hdf5.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <memory>
#include <sstream>

#include "boundary/drum.hpp"
#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_frames.hpp"
#include "io/run_reader.hpp"
#include "render/movie.hpp"
#include "render/particle_datasets.hpp"
#include "render/shapes.hpp"
#include "scenario/scenario.hpp"

namespace fs = std::filesystem;

namespace drumdem {

FrameSelection parse_frame_selection(const std::string& text) {
  FrameSelection s;
  if (text == "last") return s;
  s.kind = FrameSelection::Kind::range;
  if (text == "all") return s;
  auto fail = [&](const std::string& why) {
    return Error(fmt::format("--frames '{}': {} (last, all, N, or A:B[:K]: frames A to B, every K-th)", text, why));
  };
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ':')) parts.push_back(part);
  if (!text.empty() && text.back() == ':') parts.push_back("");
  if (parts.empty() || parts.size() > 3) throw fail("not a frame selection");
  auto number = [&](const std::string& p, int64_t fallback) {
    if (p.empty()) return fallback;
    int64_t v = 0;
    const auto r = std::from_chars(p.data(), p.data() + p.size(), v);
    if (r.ec != std::errc() || r.ptr != p.data() + p.size() || v < 0)
      throw fail(fmt::format("'{}' is not a frame number", p));
    return v;
  };
  s.first = number(parts[0], 0);
  s.last = parts.size() == 1 ? s.first : number(parts[1], -1);
  s.step = parts.size() == 3 ? number(parts[2], 1) : 1;
  if (parts.size() == 1 && parts[0].empty()) throw fail("not a frame selection");
  if (s.step < 1) throw fail("the step K must be at least 1");
  if (s.last >= 0 && s.last < s.first) throw fail("the last frame is before the first");
  return s;
}

namespace {

// The run as the renderer needs it: each stage's model (the scenario the
// run saved) and the drum speed the colours are scaled to.
struct Run {
  Scenario scenario;
  double reference_speed = 0.0;  // rad/s, signed

  const Model& model(int32_t stage) const {
    return scenario.stages[std::clamp<int32_t>(stage, 0, int32_t(scenario.stages.size()) - 1)].model;
  }
};

Run load_run(const fs::path& dir) {
  Run run;
  run.scenario = load_run_scenario(dir.string(), nullptr, RunUse::pictures);  // the formats: render_run
  // Colours against the last turning stage's drum speed (a settling stage turns at 0).
  const auto& stages = run.scenario.stages;
  for (auto k = stages.rbegin(); k != stages.rend() && run.reference_speed == 0.0; ++k)
    if (k->model.drum)
      for (const auto& pt : k->model.drum->speed.points)
        if (std::fabs(pt.speed) > std::fabs(run.reference_speed)) run.reference_speed = pt.speed;
  return run;
}

// One picture to draw: a frame of trajectory.h5, or the checkpointed state.
struct Shot {
  int64_t number = 0;  // image number
  int64_t frame = -1;  // HDF5 frame, or -1: the checkpoint
};

struct Loaded {
  Model model;
  Picture picture;
};

// Not thread-safe (HDF5): one at a time.
Loaded load(const Run& run, const FrameFile* frames, const State& state, const Shot& shot, bool contacts) {
  Loaded l;
  if (shot.frame < 0) {
    l.model = run.model(state.progress.stage);
    l.model.stage_start = state.progress.stage_start;
    l.picture = picture_of(l.model, state, contacts);
    return l;
  }
  Frame f = frames->read(shot.frame);
  l.model = run.model(f.stage);
  l.picture = picture_of(l.model, std::move(f), contacts);
  l.picture.fields = read_particle_datasets(frames->path(), shot.frame);
  return l;
}

// "cvel", "sphere_speed_oblique", ...: the style, the field, the view.
std::string image_name(const RenderOptions& o) {
  std::string name(render_style_name(o.style));
  if (!o.colour_by.empty()) name += "_" + o.colour_by;
  if (o.view.name != "front") {
    std::string v = o.view.name;
    for (char& c : v)
      if (c == ',' || c == ' ') c = '_';
    name += "_" + v;
  }
  return name;
}

}  // namespace

RenderRunResult render_run(const fs::path& dir, const RenderRunOptions& o) {
  RenderRunResult result;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // failures are our one-line errors, not HDF5's stack
  const Run run = load_run(dir);
  const fs::path h5 = dir / "trajectory.h5";
  // Frames of another format (an older drumdem's run) are not read: --frames
  // last then draws the final checkpoint if this drumdem reads it.
  std::optional<FrameFile> file;
  std::string old_frames;  // why trajectory.h5 is not read, or ""
  const int64_t version = frames_format_version(h5);
  if (version >= 0 && version != hdf5_frames_version) {
    old_frames =
        fmt::format("{} is frames format {}, this drumdem reads format {}", h5.string(), version, hdf5_frames_version);
  } else {
    try {
      if (fs::exists(h5)) file.emplace(h5);
    } catch (const Error& e) {
      throw Error(fmt::format("{} (HDF5 locks the file while a run writes it: is the run still going?)", e.what()));
    }
  }
  const std::string what_to_do = fmt::format(
      "run the scenario again with this drumdem (drumdem run {} --out NEW_DIR) or render with the drumdem that made "
      "the run",
      (dir / "scenario.toml").string());
  const FrameFile* frames_file = file ? &*file : nullptr;
  const int64_t frames = file ? file->count() : 0;
  fs::path chk = dir / "final.chk";
  if (!fs::exists(chk)) chk = dir / "checkpoint.bin";
  bool have_chk = fs::exists(chk);
  State state;  // read only for --frames last
  if (have_chk && o.frames.kind == FrameSelection::Kind::last) {
    try {
      read_checkpoint(chk, state);
    } catch (const Error& e) {
      if (old_frames.empty() && frames == 0) throw;
      if (!old_frames.empty())  // neither is this drumdem's: say what to do
        throw Error(fmt::format("{}: nothing this drumdem can draw: {}; {}; {}", dir.string(), old_frames, e.what(),
                                what_to_do));
      result.notes.push_back(fmt::format("{}; drew the last frame instead", e.what()));
      have_chk = false;
    }
  }
  if (!old_frames.empty()) {
    if (o.frames.kind != FrameSelection::Kind::last)
      throw Error(fmt::format("{}: {}: --frames last draws the final checkpoint; to draw the frames, {}", dir.string(),
                              old_frames, what_to_do));
    if (!have_chk)
      throw Error(fmt::format("{}: nothing this drumdem can draw: {}, and there is no final.chk or checkpoint.bin; {}",
                              dir.string(), old_frames, what_to_do));
    result.notes.push_back(fmt::format("{}: drew the final state from {}", old_frames, chk.filename().string()));
  }
  const bool contacts =
      std::any_of(o.styles.begin(), o.styles.end(), [](RenderStyle s) { return s == RenderStyle::cnd; });

  std::vector<Shot> shots;
  if (o.frames.kind == FrameSelection::Kind::last) {
    const int64_t last_step = frames > 0 ? file->read(frames - 1).step : -1;
    if (have_chk && state.step != last_step) {
      shots.push_back({frames, -1});  // the checkpoint, later than every frame
    } else if (frames > 0) {
      shots.push_back({frames - 1, frames - 1});  // the frame also holds every stored field
    } else {
      throw Error(
          fmt::format("{}: nothing to render (no final.chk, checkpoint.bin or trajectory.h5 frames)", dir.string()));
    }
  } else {
    if (frames == 0)
      throw Error(fmt::format("{}: no frames in {} (the run wrote none); render the final state with --frames last",
                              dir.string(), h5.string()));
    const int64_t last = o.frames.last < 0 ? frames - 1 : std::min(o.frames.last, frames - 1);
    if (o.frames.first >= frames)
      throw Error(fmt::format("{}: frame {} is not in trajectory.h5 (it has frames 0-{})", dir.string(), o.frames.first,
                              frames - 1));
    for (int64_t k = o.frames.first; k <= last; k += o.frames.step) shots.push_back({k, k});
  }

  const fs::path out = o.out.empty() ? dir / "images" : o.out;
  fs::path ffmpeg;
  if (o.movie) {
    ffmpeg = find_on_path("ffmpeg");
    if (ffmpeg.empty()) throw Error(fmt::format("--movie: {}", ffmpeg_missing));
    if (!(o.fps > 0.0) || !std::isfinite(o.fps)) throw Error(fmt::format("--fps {}: must be > 0", o.fps));
  }

  // Each style's options; the first shot drawn here checks them all before
  // anything is written. A continuous colour map spans every chosen frame.
  std::vector<RenderOptions> styles;
  for (RenderStyle st : o.styles) {
    RenderOptions ro = o.picture;
    ro.style = st;
    if (ro.reference_speed == 0.0) ro.reference_speed = run.reference_speed;
    styles.push_back(ro);
  }
  {
    const Loaded first = load(run, frames_file, state, shots.front(), contacts);
    for (const RenderOptions& ro : styles) render_image(first.model, first.picture, ro);
  }
  for (RenderOptions& ro : styles) {
    if (!uses_continuous_map(ro) || ro.range || shots.size() < 2) continue;
    std::optional<FieldRange> all;
    for (const Shot& shot : shots) {
      const Loaded l = load(run, frames_file, state, shot, false);
      if (const auto r = colour_field_range(l.model, l.picture, ro)) {
        if (!all) all = *r;
        all->lo = std::min(all->lo, r->lo);
        all->hi = std::max(all->hi, r->hi);
      }
    }
    if (!all) continue;
    if (!ro.colour_map)
      ro.colour_map =
          all->is_signed && all->lo < 0.0 && all->hi > 0.0 ? render::ColourMap::coolwarm : render::ColourMap::viridis;
    const double m = std::max(std::fabs(all->lo), std::fabs(all->hi));
    ro.range = *ro.colour_map == render::ColourMap::coolwarm ? std::pair{-m, m} : std::pair{all->lo, all->hi};
    if (!(ro.range->second > ro.range->first)) ro.range = std::pair{ro.range->first - 0.5, ro.range->first + 0.5};
  }

  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw Error(fmt::format("{}: cannot create the directory: {}", out.string(), ec.message()));
  std::vector<std::unique_ptr<MovieEncoder>> movies;
  if (o.movie)
    for (const RenderOptions& ro : styles)
      movies.push_back(std::make_unique<MovieEncoder>(ffmpeg, out / (image_name(ro) + ".mp4"), ro.size, o.fps));

  // Frames in parallel; files and callbacks in frame order.
  std::atomic<bool> failed{false};
  std::string error;
  const int threads = o.threads > 0 ? o.threads : omp_get_max_threads();
  const int64_t count = static_cast<int64_t>(shots.size());
#pragma omp parallel num_threads(threads)
  {
    render::SpriteCache sprites;
#pragma omp for ordered schedule(static, 1)
    for (int64_t k = 0; k < count; ++k) {
      std::vector<Image> images;
      std::vector<fs::path> pngs;
      if (!failed) {
        try {
          Loaded l;
#pragma omp critical(drumdem_hdf5)
          l = load(run, frames_file, state, shots[k], contacts);  // the HDF5 library is not thread-safe
          for (const RenderOptions& ro : styles) {
            images.push_back(render_image(l.model, l.picture, ro, &sprites));
            if (!o.movie) {
              pngs.push_back(out / fmt::format("{}_{:06d}.png", image_name(ro), shots[k].number));
              images.back().write_png(pngs.back());
            }
          }
        } catch (const std::exception& e) {
#pragma omp critical(drumdem_render_error)
          if (!failed.exchange(true)) error = e.what();
        }
      }
#pragma omp ordered
      if (!failed) {
        for (const fs::path& png : pngs) {
          result.written.push_back(png);
          if (o.on_written) o.on_written(png);
        }
        for (size_t s = 0; s < movies.size(); ++s) movies[s]->add(images[s]);
      }
    }
  }
  if (failed) throw Error(error);
  for (auto& m : movies) {
    std::string why;
    if (m->finish(why)) {
      result.written.push_back(m->path());
      if (o.on_written) o.on_written(m->path());
    } else {
      result.movie_failed = true;
      result.notes.push_back(why);
    }
  }
  return result;
}

}  // namespace drumdem
