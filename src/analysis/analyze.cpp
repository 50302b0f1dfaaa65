#include "analysis/analyze.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "analysis/flow_analysis.hpp"
#include "core/error.hpp"

namespace drumdem {
namespace fs = std::filesystem;

namespace {

// The analysis window in frame numbers [first, last].
struct Window {
  int64_t first = 0, last = -1;
  double from = 0.0, to = 0.0;
};

Window choose_window(const RunDirectory& run, const AnalyzeOptions& o, std::vector<FrameFile::Info>& info) {
  const int64_t n = run.frames.count();
  info.clear();
  for (int64_t k = 0; k < n; ++k) info.push_back(run.frames.info(k));
  const std::string where = run.dir.string();
  const double t0 = info.front().time, t1 = info.back().time;
  if (std::isfinite(o.from) && o.from > t1)
    throw Error(fmt::format("{}: --from {} s is after the run's last frame (t = {:.6g} s)", where, o.from, t1));
  if (std::isfinite(o.to) && o.to < t0)
    throw Error(fmt::format("{}: --to {} s is before the run's first frame (t = {:.6g} s)", where, o.to, t0));
  if (std::isfinite(o.from) && std::isfinite(o.to) && !(o.from < o.to))
    throw Error(fmt::format("{}: --from {} s must be before --to {} s", where, o.from, o.to));
  double from = o.from;
  if (!std::isfinite(from)) {
    // The first frame of the last stage that turns the drum.
    int32_t stage = -1;
    for (const auto& i : info)
      if (i.drum_speed != 0.0) stage = std::max(stage, i.stage);
    from = t0;
    for (const auto& i : info)
      if (i.stage == stage) {
        from = i.time;
        break;
      }
  }
  const double to = std::isfinite(o.to) ? o.to : t1;
  Window w;
  w.from = from;
  w.to = to;
  w.first = n;
  for (int64_t k = 0; k < n; ++k)
    if (info[k].time >= from && info[k].time <= to) w.first = std::min(w.first, k), w.last = k;
  const int64_t count = w.last >= w.first ? w.last - w.first + 1 : 0;
  if (count < 2)
    throw Error(fmt::format("{}: the window [{:.6g}, {:.6g}] s holds {} frame(s) of the run's {} (t = {:.6g} to "
                            "{:.6g} s); it needs at least 2",
                            where, from, to, count, n, t0, t1));
  return w;
}

}  // namespace

AnalyzeResult analyze_run(const AnalyzeOptions& o) {
  const RunDirectory run = open_run(o.directory);
  const FrameModel& model = run.frames.model();
  if (!model.drum)
    throw Error(fmt::format("{}: the run has no [drum]; the flow analyses are of rotating drums",
                            run.dir.string()));
  std::vector<FrameFile::Info> info;
  const Window w = choose_window(run, o, info);

  FlowAnalysis a(model, o);
  // Pass 1: every frame of the window (series, tracers, mixing).
  for (int64_t k = w.first; k <= w.last; ++k) a.add_series_frame(bed_frame(run.frames.read(k), model));
  a.finish_series();
  // Pass 2: the steady frames (pooled measurements).
  const double steady_from = std::max(w.from, std::isfinite(a.steady_from()) ? a.steady_from() : w.from);
  int64_t steady = 0;
  for (int64_t k = w.first; k <= w.last; ++k)
    if (info[k].time >= steady_from) {
      a.add_steady_frame(bed_frame(run.frames.read(k), model));
      ++steady;
    }
  a.finish_steady();

  AnalyzeResult r;
  r.out = run.dir / "analysis";
  std::error_code ec;
  fs::create_directories(r.out, ec);
  if (ec) throw Error(fmt::format("{}: cannot create the directory: {}", r.out.string(), ec.message()));
  r.from = w.from;
  r.to = w.to;
  r.steady_from = steady_from;
  r.steady_found = std::isfinite(a.steady_from());
  r.frames = w.last - w.first + 1;
  r.steady_frames = steady;
  r.written = a.write(r.out, run, r);
  r.regime = a.regime().name;
  r.regime_rule = a.regime().rule;
  return r;
}

}  // namespace drumdem
