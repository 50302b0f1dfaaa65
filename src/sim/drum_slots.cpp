#include "sim/drum_slots.hpp"

#include <utility>

namespace drumdem {

void assign_drum_slots(const Model& model, State& s) {
  const size_t n = s.particles.size();
  if (!model.drum) {
    s.drum_slot.clear();
    s.drum_history.clear();
    s.drum_active.clear();
    return;
  }
  const Drum& d = *model.drum;
  const Particles& p = s.particles;
  const bool caps = d.ends == DrumEnds::caps && model.dimension == 3;
  const size_t m = static_cast<size_t>(drum_slots(d));  // histories a particle keeps
  const bool per_particle = s.drum_slot.size() != n && s.drum_history.size() == m * n;
  if (s.drum_slot.size() != n) s.drum_slot.assign(n, -1);
  if (s.drum_active.size() != s.drum_history.size()) {  // a restored state: flags from the histories
    s.drum_active.resize(s.drum_history.size());
    for (size_t k = 0; k < s.drum_history.size(); ++k)
      s.drum_active[k] = s.drum_history[k].normal_force != 0.0 || s.drum_history[k].max_overlap != 0.0;
  }
  std::vector<ContactHistory>& history = s.drum_history_next;
  std::vector<uint8_t>& active = s.drum_active_next;
  history.clear();
  active.clear();
  const double margin = model.skin;
  int32_t slots = 0;
  for (size_t i = 0; i < n; ++i) {
    const int64_t old = per_particle ? static_cast<int64_t>(i) : s.drum_slot[i];
    bool open = false;
    if (old >= 0)
      for (size_t k = 0; k < m; ++k) open = open || s.drum_active[m * old + k];
    // Lifters reach in to R - height (their tips' corners half a width further).
    const double inner = d.lifters.count > 0 ? d.lifters.height + 0.5 * d.lifters.width : 0.0;
    const double dx = p.x[i] - d.centre_x, dy = p.y[i] - d.centre_y, reach = d.radius - inner - p.radius[i] - margin;
    bool near = reach < 0.0 || dx * dx + dy * dy > reach * reach;
    if (caps)
      near = near || p.z[i] - d.z_min < p.radius[i] + margin || d.z_min + d.length - p.z[i] < p.radius[i] + margin;
    if (!near && !open) {
      s.drum_slot[i] = -1;
      continue;
    }
    s.drum_slot[i] = slots++;
    for (size_t k = 0; k < m; ++k) {
      history.push_back(old >= 0 ? s.drum_history[m * old + k] : ContactHistory{});
      active.push_back(old >= 0 ? s.drum_active[m * old + k] : 0);
    }
  }
  std::swap(s.drum_history, history);
  std::swap(s.drum_active, active);
}

}  // namespace drumdem
