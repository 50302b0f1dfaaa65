#include "neighbor/resort.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

namespace drumdem {
namespace {

// v[k] = old v[order[k]] for each block of n entries ([block * n + i] arrays).
template <class T>
void permute_blocks(std::vector<T>& v, const std::vector<int32_t>& order) {
  const size_t n = order.size();
  if (n == 0 || v.empty()) return;
  std::vector<T> block(n);
  for (size_t first = 0; first + n <= v.size(); first += n) {
    for (size_t k = 0; k < n; ++k) block[k] = v[first + order[k]];
    std::copy(block.begin(), block.end(), v.begin() + static_cast<int64_t>(first));
  }
}

// The drum's slots renumbered in the new particle order (the order
// sim/drum_slots.cpp gives them, which a checkpoint checks), each kept
// particle's histories, flags and load moved with it (through copies: a
// re-sort allocates).
void permute_drum_slots(State& s, const std::vector<int32_t>& order) {
  const size_t n = order.size();
  if (s.drum_slot.size() != n) return;  // no drum (advance keeps one slot entry a particle with a drum)
  const size_t kept =
      static_cast<size_t>(std::count_if(s.drum_slot.begin(), s.drum_slot.end(), [](int32_t k) { return k >= 0; }));
  if (kept == 0) return;
  const size_t m = s.drum_history.size() / kept;  // histories a particle keeps (3, or 6 with a shape)
  const std::vector<ContactHistory> history = s.drum_history;
  const std::vector<uint8_t> active = s.drum_active;
  const std::vector<DrumLoad> load = s.drum_load;
  const bool flags = active.size() == history.size(), loads = load.size() == kept;
  std::vector<int32_t> slot(n, -1);
  size_t next = 0;
  for (size_t k = 0; k < n; ++k) {
    const int32_t old = s.drum_slot[order[k]];
    if (old < 0) continue;
    const size_t from = static_cast<size_t>(old);
    for (size_t c = 0; c < m; ++c) {
      s.drum_history[m * next + c] = history[m * from + c];
      if (flags) s.drum_active[m * next + c] = active[m * from + c];
    }
    if (loads) s.drum_load[next] = load[from];
    slot[k] = static_cast<int32_t>(next++);
  }
  std::swap(s.drum_slot, slot);
}

void permute_wetting(Wetting& w, const std::vector<int32_t>& order) {
  if (w.empty()) return;
  permute_blocks(w.spray_time, order);
  permute_blocks(w.dry_time, order);
  permute_blocks(w.zone_energy, order);
  permute_blocks(w.spray, order);
  permute_blocks(w.inside, order);
  permute_blocks(w.residence, order);  // [k * N + i]
  permute_blocks(w.passes, order);
}

// Each bond's pair renamed (i < j), the list sorted by (i, j) again
// (granulation/bonds.hpp). A bond's quantities do not depend on which of its
// particles comes first.
void permute_bonds(std::vector<Bond>& bonds, const std::vector<int32_t>& inverse) {
  for (Bond& b : bonds) {
    const int32_t i = inverse[b.i], j = inverse[b.j];
    b.i = std::min(i, j);
    b.j = std::max(i, j);
  }
  std::sort(bonds.begin(), bonds.end(),
            [](const Bond& a, const Bond& b) { return a.i < b.i || (a.i == b.i && a.j < b.j); });
}

}  // namespace

ContactHistory mirrored(const ContactHistory& h) {
  ContactHistory m = h;
  for (int a = 0; a < 3; ++a) {
    m.tangential[a] = -h.tangential[a];
    m.direction[a] = -h.direction[a];
    m.rolling[a] = -h.rolling[a];
  }
  return m;
}

PairOutput mirrored(const PairOutput& o) {
  // The moment -n x T keeps its sign (n and T both turn round); force and
  // rolling torque are on the first body.
  return {-1.0 * o.force, o.moment, -1.0 * o.rolling};
}

void permute_pair_list(PairList& L, const std::vector<int32_t>& order, const std::vector<int32_t>& inverse) {
  const int64_t n = static_cast<int64_t>(order.size());
  if (static_cast<int64_t>(L.start.size()) != n + 1) return;  // never built: nothing to carry
  // 1. The open contacts in old slot order, renamed; a store entry whose
  //    pair the renaming reverses is mirrored in place (the store itself
  //    stays as it is: the next build puts it in slot order).
  //    Their outputs too, where kept (granulation's bonds read them after
  //    the step that a re-sort follows).
  std::vector<int32_t> owner, partner;  // new names, i < j
  std::vector<uint32_t> entry;
  std::vector<PairOutput> output;
  const bool outputs = L.between_start.size() == static_cast<size_t>(n) + 1;
  for (int64_t i = 0; i < n; ++i)
    for (int64_t s = L.start[i]; s < L.start[i + 1]; ++s) {
      const uint32_t c = L.contact[s];
      if (c == 0) continue;
      int32_t a = inverse[i], b = inverse[L.partner[s]];
      const PairOutput o = outputs ? L.output_of(i, s) : PairOutput{};
      if (a > b) {
        std::swap(a, b);
        static_cast<ContactHistory&>(L.history[c]) = mirrored(L.history[c]);
      }
      owner.push_back(a);
      partner.push_back(b);
      entry.push_back(c);
      output.push_back(inverse[i] > inverse[L.partner[s]] ? mirrored(o) : o);
    }
  const auto m = static_cast<int64_t>(owner.size());
  // 2. Their new slots: by owner (a counting sort), then by partner within
  //    an owner (a handful each: insertion sort). Pairs are unique, so the
  //    order does not depend on the order they were found in.
  std::vector<int64_t> start(static_cast<size_t>(n) + 1, 0);
  for (int64_t c = 0; c < m; ++c) ++start[owner[c] + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int64_t> cursor(start.begin(), start.end() - 1);
  std::vector<int32_t> by_slot(static_cast<size_t>(m));  // the contact in each new slot
  for (int64_t c = 0; c < m; ++c) by_slot[cursor[owner[c]]++] = static_cast<int32_t>(c);
  for (int64_t a = 0; a < n; ++a)
    for (int64_t k = start[a] + 1; k < start[a + 1]; ++k)
      for (int64_t l = k; l > start[a] && partner[by_slot[l - 1]] > partner[by_slot[l]]; --l)
        std::swap(by_slot[l - 1], by_slot[l]);
  // 3. The slots name their entries.
  L.partner.resize(static_cast<size_t>(m));
  L.contact.resize(static_cast<size_t>(m));
  for (int64_t k = 0; k < m; ++k) {
    L.partner[k] = partner[by_slot[k]];
    L.contact[k] = entry[by_slot[k]];
  }
  std::swap(L.start, start);
  auto follow = [&](std::vector<float>& v) {
    if (v.size() != static_cast<size_t>(n)) return;
    std::vector<float> old = v;
    for (int64_t k = 0; k < n; ++k) v[k] = old[order[k]];
  };
  follow(L.x0);
  follow(L.y0);
  follow(L.z0);
  refresh_pair_index(L, static_cast<size_t>(n));  // the reverse index; every kept slot is open
  for (int64_t a = 0; a < n; ++a)
    for (int64_t k = L.start[a]; k < L.start[a + 1]; ++k) {
      const int64_t q = L.between_index(a, k);
      if (q >= 0) L.keep_between(q, output[by_slot[k]]);
    }
}

void permute_state(State& s, const std::vector<int32_t>& order) {
  const size_t n = order.size();
  std::vector<int32_t> inverse(n);
  for (size_t k = 0; k < n; ++k) inverse[order[k]] = static_cast<int32_t>(k);
  s.particles.permute(order);
  permute_pair_list(s.pairs, order, inverse);
  permute_blocks(s.wall_history, order);  // [wall * N + particle]
  permute_blocks(s.wall_active, order);
  permute_drum_slots(s, order);
  permute_wetting(s.wetting, order);
  permute_bonds(s.bonds, inverse);
}

bool resort_if_due(const Model& model, State& s) {
  const int64_t builds = s.pairs.builds;
  if (model.sort_interval <= 0 || !s.pair_list_stale || builds == 0 || builds % model.sort_interval != 0 ||
      s.particles.size() < 2)
    return false;
  permute_state(s, cell_order(model, s.particles));
  return true;
}

}  // namespace drumdem
