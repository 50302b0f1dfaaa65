#include "sim/drum_slots.hpp"

#include <algorithm>
#include <utility>

namespace drumdem {

void assign_drum_slots(const Model& model, State& s) {
  const size_t n = s.particles.size();
  if (!model.drum) {
    s.drum_slot.clear();
    s.drum_history.clear();
    s.drum_active.clear();
    s.drum_load.clear();
    return;
  }
  const Drum& d = *model.drum;
  const Particles& p = s.particles;
  const bool caps = d.ends == DrumEnds::caps && model.dimension == 3;
  const size_t m = static_cast<size_t>(drum_slots(d));  // histories a particle keeps
  const bool per_particle = s.drum_slot.size() != n && s.drum_history.size() == m * n;
  if (s.drum_slot.size() != n) {
    s.drum_slot.assign(n, -1);
    if (!per_particle) s.drum_history.clear();  // not this state's: fresh drum contacts
  }
  if (s.drum_active.size() != s.drum_history.size()) {  // a restored state: flags from the histories
    s.drum_active.resize(s.drum_history.size());
    for (size_t k = 0; k < s.drum_history.size(); ++k)
      s.drum_active[k] = s.drum_history[k].normal_force != 0.0 || s.drum_history[k].max_overlap != 0.0;
  }
  const auto old_slot = [&](size_t i) -> int64_t { return per_particle ? static_cast<int64_t>(i) : s.drum_slot[i]; };

  // The new slots, in particle order.
  std::vector<int32_t> next(n);
  const double margin = model.skin;
  // Lifters reach in to R - height (their tips' corners half a width further).
  const double inner = d.lifters.count > 0 ? d.lifters.height + 0.5 * d.lifters.width : 0.0;
  int32_t slots = 0;
  for (size_t i = 0; i < n; ++i) {
    const int64_t old = old_slot(i);
    bool open = false;
    if (old >= 0)
      for (size_t k = 0; k < m; ++k) open = open || s.drum_active[m * static_cast<size_t>(old) + k];
    const double dx = p.x[i] - d.centre_x, dy = p.y[i] - d.centre_y, reach = d.radius - inner - p.radius[i] - margin;
    bool near = reach < 0.0 || dx * dx + dy * dy > reach * reach;
    if (caps)
      near = near || p.z[i] - d.z_min < p.radius[i] + margin || d.z_min + d.length - p.z[i] < p.radius[i] + margin;
    // A wall bead is part of the drum: its slot holds the load it passes on
    // (sim/step.cpp, wall_layer_loads).
    next[i] = near || open || p.fixed(i) ? slots++ : -1;
  }

  // Each kept particle's histories moved in place to its new slot. Old and
  // new slots both rise with the particle index, so a block moving down,
  // taken in particle order, lands only on blocks already moved or given
  // up, and a block moving up, taken in reverse order, likewise; a particle
  // new to the drum gets zero histories last.
  const size_t kept = m * static_cast<size_t>(slots);
  if (s.drum_history.size() < kept) {
    s.drum_history.resize(kept);
    s.drum_active.resize(kept);
  }
  const auto move = [&](size_t i) {
    const int64_t from = old_slot(i), to = next[i];
    std::copy_n(s.drum_history.begin() + m * from, m, s.drum_history.begin() + m * to);
    std::copy_n(s.drum_active.begin() + m * from, m, s.drum_active.begin() + m * to);
  };
  for (size_t i = 0; i < n; ++i)
    if (old_slot(i) >= 0 && next[i] >= 0 && next[i] < old_slot(i)) move(i);
  for (size_t i = n; i-- > 0;)
    if (old_slot(i) >= 0 && next[i] > old_slot(i)) move(i);
  for (size_t i = 0; i < n; ++i)
    if (old_slot(i) < 0 && next[i] >= 0) {
      std::fill_n(s.drum_history.begin() + m * next[i], m, ContactHistory{});
      std::fill_n(s.drum_active.begin() + m * next[i], m, uint8_t{0});
    }
  s.drum_history.resize(kept);
  s.drum_active.resize(kept);
  s.drum_slot = std::move(next);
  // A slot's load is zero while none of its contacts is live
  // (boundary/drum.cpp), and the step writes it before any read otherwise.
  s.drum_load.assign(static_cast<size_t>(slots), DrumLoad{});
}

}  // namespace drumdem
