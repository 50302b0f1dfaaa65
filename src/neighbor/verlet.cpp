#include "neighbor/verlet.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include <fmt/format.h>
#include <omp.h>

#include "contact/law_registry.hpp"
#include "core/error.hpp"
#include "core/periodic.hpp"
#include "core/threads.hpp"

namespace drumdem {
namespace {

struct CellGrid {
  std::array<double, 3> lower{};
  std::array<double, 3> size{};  // cell edge per axis, m
  std::array<int, 3> count{1, 1, 1};
  int64_t cells() const { return int64_t(count[0]) * count[1] * count[2]; }
  int64_t index(int ix, int iy, int iz) const { return (int64_t(iz) * count[1] + iy) * count[0] + ix; }
  int coord(int a, double p) const {
    // Clamped before the conversion: a coordinate far outside (or a NaN)
    // must not overflow the int.
    const double c = std::floor((p - lower[a]) / size[a]);
    return c >= 0.0 ? static_cast<int>(std::min(c, double(count[a] - 1))) : 0;
  }
};

double max_radius(const Particles& p) {
  double r = 0.0;
  for (double v : p.radius) r = std::max(r, v);
  return r;
}

void wrap_periodic(const Model& model, Particles& p) {
  const Domain& d = model.domain;
  std::array<std::vector<double>*, 3> axis{&p.x, &p.y, &p.z};
  const std::array<double, 3> lo{d.lower.x, d.lower.y, d.lower.z}, hi{d.upper.x, d.upper.y, d.upper.z};
  for (int a = 0; a < 3; ++a) {
    if (!d.periodic[a]) continue;
    const double len = hi[a] - lo[a];
    for (double& v : *axis[a]) v -= len * std::floor((v - lo[a]) / len);
  }
}

CellGrid make_grid(const Model& model, const Particles& p, double cutoff) {
  CellGrid g;
  const Domain& d = model.domain;
  const std::array<const std::vector<double>*, 3> axis{&p.x, &p.y, &p.z};
  const std::array<double, 3> lo{d.lower.x, d.lower.y, d.lower.z}, hi{d.upper.x, d.upper.y, d.upper.z};
  std::array<double, 3> len{};
  for (int a = 0; a < 3; ++a) {
    if (d.periodic[a]) {
      g.lower[a] = lo[a];
      len[a] = hi[a] - lo[a];
    } else {
      const auto [mn, mx] = std::minmax_element(axis[a]->begin(), axis[a]->end());
      g.lower[a] = *mn;
      len[a] = *mx - *mn;
    }
    g.count[a] = std::max(1, static_cast<int>(len[a] / cutoff));
  }
  // A sparse cloud would need many empty cells: coarsen to at most ~2 cells a particle.
  const int64_t limit = std::max<int64_t>(64, 2 * static_cast<int64_t>(p.size()));
  while (g.cells() > limit) {
    for (int a = 0; a < 3; ++a)
      if (!d.periodic[a] || g.count[a] > 3) g.count[a] = std::max(1, g.count[a] / 2);
    if (g.cells() > limit && std::all_of(g.count.begin(), g.count.end(), [](int c) { return c <= 3; })) break;
  }
  for (int a = 0; a < 3; ++a) g.size[a] = len[a] > 0.0 ? len[a] / g.count[a] : 1.0;
  return g;
}

// Cells [first, last) in grid index order: part of one x-row of the grid.
struct CellRange {
  int64_t first, last;
};

// The distinct cells around cell (ix, iy, iz), wrapping on periodic axes, as
// runs of consecutive x-cells: at most 9 rows of at most 2 runs (a row that
// wraps in x). Each cell appears once even when an axis has fewer than 3
// cells (a box ~3 cutoffs wide or less).
int stencil_ranges(const CellGrid& g, const std::array<bool, 3>& periodic, int ix, int iy, int iz,
                   std::array<CellRange, 18>& out) {
  auto neighbours = [&](int a, int c, std::array<int, 3>& q) {
    int m = 0;
    for (int d = -1; d <= 1; ++d) {
      int v = c + d;
      if (v < 0 || v >= g.count[a]) {
        if (!periodic[a]) continue;
        v = (v + g.count[a]) % g.count[a];
      }
      if (std::find(q.begin(), q.begin() + m, v) == q.begin() + m) q[m++] = v;
    }
    for (int k = 1; k < m; ++k)  // at most 3: insertion sort
      for (int l = k; l > 0 && q[l - 1] > q[l]; --l) std::swap(q[l - 1], q[l]);
    return m;
  };
  std::array<int, 3> xs{}, ys{}, zs{};
  const int nx = neighbours(0, ix, xs), ny = neighbours(1, iy, ys), nz = neighbours(2, iz, zs);
  // Runs of consecutive x-cells.
  std::array<std::array<int, 2>, 3> runs{};
  int nr = 0;
  for (int k = 0; k < nx; ++k) {
    if (nr > 0 && runs[nr - 1][1] == xs[k])
      ++runs[nr - 1][1];
    else
      runs[nr++] = {xs[k], xs[k] + 1};
  }
  int n = 0;
  for (int c = 0; c < nz; ++c)
    for (int b = 0; b < ny; ++b) {
      const int64_t row = g.index(0, ys[b], zs[c]);
      for (int r = 0; r < nr; ++r) out[n++] = {row + runs[r][0], row + runs[r][1]};
    }
  return n;
}

// A rebuild's workspace: made by each rebuild and freed after it, so that
// between rebuilds the list holds only what the step reads (a rebuild every
// tens to hundreds of steps; allocating its workspace, about 40 B a
// particle, costs it about 1 %).
struct Workspace {
  std::vector<int64_t> cell_start;  // the grid's cells: particles of cell c are cell_particles[cell_start[c] ..]
  std::vector<int32_t> cell_particles;
  std::vector<int32_t> particle_cell;
  // The old list's open contacts, by particle i in carry[carry_start[i] ..
  // carry_start[i+1]), sorted by partner: partner and store entry.
  struct Carried {
    int32_t partner;
    uint32_t contact;
  };
  std::vector<uint32_t> carry_start;  // 32-bit, as the slots
  std::vector<Carried> carry;
  std::vector<uint32_t> moved_to;    // the new entry of each old store entry (0: not carried)
  std::vector<int64_t> thread_open;  // open contacts each thread carried (their first new entry)
  // Per OpenMP thread t: [2t] the partners it found, [2t+1] its candidate buffer.
  std::vector<std::vector<int32_t>> thread_partners;

  size_t bytes() const {
    size_t b = capacity_bytes(cell_start) + capacity_bytes(cell_particles) + capacity_bytes(particle_cell) +
               capacity_bytes(carry_start) + capacity_bytes(carry) + capacity_bytes(moved_to) +
               capacity_bytes(thread_open) + capacity_bytes(thread_partners);
    for (const auto& t : thread_partners) b += capacity_bytes(t);
    return b;
  }
};

void bin_particles(const CellGrid& g, const Particles& p, Workspace& w) {
  const size_t n = p.size();
  w.particle_cell.resize(n);
  w.cell_start.assign(g.cells() + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    const int64_t c = g.index(g.coord(0, p.x[i]), g.coord(1, p.y[i]), g.coord(2, p.z[i]));
    w.particle_cell[i] = static_cast<int32_t>(c);
    ++w.cell_start[c + 1];
  }
  std::partial_sum(w.cell_start.begin(), w.cell_start.end(), w.cell_start.begin());
  w.cell_particles.resize(n);
  std::vector<int64_t> fill(w.cell_start.begin(), w.cell_start.end() - 1);
  for (size_t i = 0; i < n; ++i) w.cell_particles[fill[w.particle_cell[i]]++] = static_cast<int32_t>(i);
}

// The slots between force blocks, by partner (state/pair_list.hpp), in slot
// order: a counting sort. Partners are sorted within each owner's slots, so
// those beyond the owner's block are the last ones. Their outputs zero.
// Only a build (`give_back`) gives the arrays' memory back: a re-sort keeps
// only the open contacts' slots (a third of the slots between blocks at
// 10^6 spheres), and the build that follows it would take the pages again,
// 0.19 s of faults.
void build_reverse_index(PairList& L, size_t n, bool give_back) {
  if (L.force_block <= 0) L.force_block = force_block_size(static_cast<int64_t>(n));
  const auto ni = static_cast<int64_t>(n);
  const auto first_between = [&](int64_t i) {  // i's first slot beyond its block
    const int64_t end = L.block_end(i, ni);
    int64_t s = L.start[i + 1];
    while (s > L.start[i] && L.partner[s - 1] >= end) --s;
    return s;
  };
  L.reverse_start.assign(n + 1, 0);
  L.between_start.assign(n + 1, 0);
  for (int64_t i = 0; i < ni; ++i) {
    const int64_t first = first_between(i);
    L.between_start[i + 1] = L.between_start[i] + static_cast<uint32_t>(L.start[i + 1] - first);
    for (int64_t s = first; s < L.start[i + 1]; ++s) ++L.reverse_start[L.partner[s] + 1];
  }
  std::partial_sum(L.reverse_start.begin(), L.reverse_start.end(), L.reverse_start.begin());
  const auto between = static_cast<size_t>(L.reverse_start[n]);
  const auto fit = [&](auto& v, size_t count) {
    if (give_back)
      resize_for_rewrite(v, count);
    else
      resize_with_margin(v, count);
  };
  fit(L.reverse_slot, between);
  fit(L.between_position, between);
  fit(L.between_output, between);
  fit(L.between_rolling, L.rolling ? between : 0);
  std::fill(L.between_output.begin(), L.between_output.end(), PairForce{});
  std::fill(L.between_rolling.begin(), L.between_rolling.end(), Vec3{});
  std::vector<uint32_t> cursor(L.reverse_start.begin(), L.reverse_start.end() - 1);
  uint32_t k = 0;
  for (int64_t i = 0; i < ni; ++i)
    for (int64_t s = first_between(i); s < L.start[i + 1]; ++s) {
      const uint32_t q = cursor[L.partner[s]]++;
      L.reverse_slot[q] = static_cast<int32_t>(s);
      L.between_position[k++] = q;
    }
}

// The open contacts of the old list, by particle i in
// L.carry[carry_start[i] .. carry_start[i+1]), sorted by partner: partner
// and store entry (8 B each). The rebuild merges them into the new sorted
// partner lists; the store itself stays where it is until reorder_store.
void carry_open_contacts(const PairList& L, Workspace& w, int64_t n) {
  w.carry_start.assign(static_cast<size_t>(n) + 1, 0);
#pragma omp parallel for schedule(static) num_threads(threads_for(n))
  for (int64_t i = 0; i < n; ++i) {
    int64_t open = 0;
    for (int64_t s = L.start[i]; s < L.start[i + 1]; ++s) open += L.contact[s] != 0;
    w.carry_start[i + 1] = static_cast<uint32_t>(open);
  }
  std::partial_sum(w.carry_start.begin(), w.carry_start.end(), w.carry_start.begin());
  w.carry.resize(static_cast<size_t>(w.carry_start[n]));
#pragma omp parallel for schedule(static) num_threads(threads_for(n))
  for (int64_t i = 0; i < n; ++i) {
    int64_t o = w.carry_start[i];
    for (int64_t s = L.start[i]; s < L.start[i + 1]; ++s)
      if (L.contact[s] != 0) w.carry[o++] = {L.partner[s], L.contact[s]};
  }
}

// Moves each carried store entry k to its new entry moved_to[k] (0: not
// carried, a hole or a contact no longer listed), in place: each chain of
// moves ends at an entry whose own contact is not kept, or closes on
// itself. One pass, one copy per moved entry; then the store holds the
// empty contact and the open contacts in slot order, entries 1..open.
void reorder_store(PairList& L, std::vector<uint32_t>& to, size_t open) {
  PageVector<StoreEntry>& h = L.history;
  for (size_t k = 1; k < to.size(); ++k) {
    uint32_t d = to[k];
    if (d == 0 || d == k) continue;
    to[k] = 0;
    StoreEntry moving = h[k];
    for (;;) {
      const uint32_t next = to[d];  // where the entry now at d goes (0: nothing to keep there)
      if (next == 0) {
        h[d] = moving;
        break;
      }
      to[d] = 0;
      std::swap(moving, h[d]);
      d = next;
    }
  }
  h.resize(open + 1);
}

}  // namespace

std::vector<int32_t> cell_order(const Model& model, const Particles& p) {
  const size_t n = p.size();
  std::vector<int32_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (n < 2) return order;
  const CellGrid g = make_grid(model, p, 2.0 * max_radius(p) + model.skin);
  // Axes by cell count, most cells outermost: a cell's 26 neighbours then
  // lie within (count of the two other axes) cells of it in this order.
  std::array<int, 3> axes{0, 1, 2};
  std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) { return g.count[a] > g.count[b]; });
  const Domain& d = model.domain;
  const std::array<const std::vector<double>*, 3> pos{&p.x, &p.y, &p.z};
  const std::array<double, 3> lo{d.lower.x, d.lower.y, d.lower.z}, len{d.length().x, d.length().y, d.length().z};
  // Strips of about kStripPlane particles a plane across the middle axis
  // where a plane of the other two holds more than twice that (verlet.hpp).
  const int64_t n0 = g.count[axes[0]], n1 = g.count[axes[1]], n2 = g.count[axes[2]];
  const int64_t plane = static_cast<int64_t>(n) / n0;
  const int64_t strip = plane > 2 * kStripPlane ? std::clamp<int64_t>(n1 * kStripPlane / plane, 1, n1) : n1;
  std::vector<int64_t> key(n);
  for (size_t i = 0; i < n; ++i) {
    std::array<int64_t, 3> c{};  // outer, middle, inner
    for (int q = 0; q < 3; ++q) {
      const int a = axes[q];
      double v = (*pos[a])[i];
      if (d.periodic[a]) v -= len[a] * std::floor((v - lo[a]) / len[a]);  // as the build wraps it
      c[q] = g.coord(a, v);
    }
    key[i] = (((c[1] / strip) * n0 + c[0]) * strip + c[1] % strip) * n2 + c[2];
  }
  std::sort(order.begin(), order.end(),
            [&](int32_t a, int32_t b) { return key[a] < key[b] || (key[a] == key[b] && p.id[a] < p.id[b]); });
  return order;
}

void sort_particles_by_cell(const Model& model, Particles& p) {
  if (p.size() < 2) return;
  p.permute(cell_order(model, p));
}

void refresh_pair_index(PairList& L, size_t n) {
  build_reverse_index(L, n, false);
  L.set_reference_error();
  if (L.history.empty()) L.close_all();
}

void build_pair_list(const Model& model, Particles& p, PairList& L) {
  wrap_periodic(model, p);
  const int64_t n = static_cast<int64_t>(p.size());
  const double r_max = max_radius(p);
  // Pairs are listed within r_i + r_j + skin + the reach of adhesive
  // contacts beyond touching, so an open contact stays listed until its law
  // closes it, whatever the skin.
  const double margin = model.skin + beyond_contact_reach(model, r_max);
  const CellGrid g = make_grid(model, p, 2.0 * r_max + margin);
  Workspace w;
  bin_particles(g, p, w);
  const PeriodicImage image(model.domain.periodic,
                            {model.domain.length().x, model.domain.length().y, model.domain.length().z});
  const std::array<bool, 3> periodic = model.domain.periodic;
  const bool have_old =
      static_cast<int64_t>(L.start.size()) == n + 1 && L.contact.size() == L.partner.size() && !L.history.empty();

  if (have_old) carry_open_contacts(L, w, n);
  w.moved_to.assign(have_old ? L.history.size() : 0, 0u);

  // The new list is written over the old one: its open contacts are in
  // w.carry now, and nothing else of it is read again.
  // The old list's slots: each thread's share of them sizes its buffer.
  const auto listed = static_cast<int64_t>(L.partner.size());
  std::vector<int64_t>& next_start = L.start;
  next_start.assign(n + 1, 0);
  int64_t found_total = 0;  // pairs within reach; more than kMaxSlots cannot be indexed
  w.thread_partners.resize(2 * static_cast<size_t>(omp_get_max_threads()));
  w.thread_open.assign(static_cast<size_t>(omp_get_max_threads()) + 1, 0);

  int64_t open = 0;  // open contacts carried
  // One distance pass: each thread finds the partners of a contiguous range
  // of particles into its own buffer (sorted per particle), then, once the
  // offsets are known, copies them into place and carries the history.
#pragma omp parallel num_threads(threads_for(n))
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const int64_t lo = n * t / nt, hi = n * (t + 1) / nt;
    // Thread 0's partners go straight into place (its range starts at slot
    // 0); the others' wait in their own buffers until the offsets are known.
    std::vector<int32_t>& found = t == 0 ? L.partner : w.thread_partners[2 * t];
    std::vector<int32_t>& candidates = w.thread_partners[2 * t + 1];
    found.clear();
    const auto share = static_cast<size_t>(n > 0 ? listed * (hi - lo) / n : 0);
    if (found.capacity() < share) found.reserve(with_margin(share));
    std::array<CellRange, 18> ranges;
    int64_t stencil_of = -1;  // particles come mostly in cell order: reuse the stencil
    int m = 0;
    int64_t reach_total = 0;  // particles in the stencil's cells
    for (int64_t i = lo; i < hi; ++i) {
      const int64_t c = w.particle_cell[i];
      if (c != stencil_of) {
        const int ix = static_cast<int>(c % g.count[0]);
        const int iy = static_cast<int>((c / g.count[0]) % g.count[1]);
        const int iz = static_cast<int>(c / (int64_t(g.count[0]) * g.count[1]));
        m = stencil_ranges(g, periodic, ix, iy, iz, ranges);
        stencil_of = c;
        reach_total = 0;
        for (int k = 0; k < m; ++k) reach_total += w.cell_start[ranges[k].last] - w.cell_start[ranges[k].first];
        if (static_cast<int64_t>(candidates.size()) < reach_total) candidates.resize(2 * reach_total);
      }
      // Branch-free scan: every particle of the stencil is written, the
      // cursor advances only for partners (j > i, within reach).
      int32_t* out = candidates.data();
      int64_t count = 0;
      const double xi = p.x[i], yi = p.y[i], zi = p.z[i], ri = p.radius[i] + margin;
      for (int k = 0; k < m; ++k)
        for (int64_t s = w.cell_start[ranges[k].first], e = w.cell_start[ranges[k].last]; s < e; ++s) {
          const int32_t j = w.cell_particles[s];
          const double dx = image.fold(0, p.x[j] - xi), dy = image.fold(1, p.y[j] - yi),
                       dz = image.fold(2, p.z[j] - zi), reach = ri + p.radius[j];
          out[count] = j;
          count += (j > i) & (dx * dx + dy * dy + dz * dz < reach * reach);
        }
      std::sort(out, out + count);
      const size_t now = found.size() + static_cast<size_t>(count);
      if (now > found.capacity()) found.reserve(with_margin(now));
      found.insert(found.end(), out, out + count);
      next_start[i + 1] = count;
    }
#pragma omp barrier
#pragma omp single
    {
      std::partial_sum(next_start.begin(), next_start.end(), next_start.begin());
      found_total = next_start[n];
      if (found_total > kMaxSlots) {  // an empty list for the rest of the pass; the error after it
        std::fill(next_start.begin(), next_start.end(), int64_t{0});
        L.partner.clear();
      }
      resize_with_margin(L.partner, next_start[n]);  // thread 0's partners kept; the contacts rewritten in place
      resize_with_margin(L.contact, next_start[n]);
      trim_capacity(L.partner, L.partner.size());
      trim_capacity(L.contact, L.contact.size());
    }
    if (t != 0 && found_total <= kMaxSlots) std::copy(found.begin(), found.end(), L.partner.begin() + next_start[lo]);
    // Carry the contacts: merge each i's old open contacts (sorted by j)
    // into its new sorted partner list, first naming the old entries.
    int64_t carried = 0;
    for (int64_t i = lo; i < hi; ++i) {
      int64_t o = have_old ? w.carry_start[i] : 0;
      const int64_t o_end = have_old ? w.carry_start[i + 1] : 0;
      for (int64_t s = next_start[i]; s < next_start[i + 1]; ++s) {
        const int32_t j = L.partner[s];
        while (o < o_end && w.carry[o].partner < j) ++o;
        const bool kept = o < o_end && w.carry[o].partner == j;
        L.contact[s] = kept ? w.carry[o].contact : 0u;
        carried += kept;
      }
    }
    w.thread_open[t + 1] = carried;
#pragma omp barrier
#pragma omp single
    {
      std::partial_sum(w.thread_open.begin(), w.thread_open.begin() + nt + 1, w.thread_open.begin());
      open = w.thread_open[nt];
    }
    // Then their new entries, in slot order: this thread's from 1 + the
    // contacts the threads before it carried.
    uint32_t entry = static_cast<uint32_t>(w.thread_open[t]);
    for (int64_t s = next_start[lo]; s < next_start[hi]; ++s)
      if (L.contact[s] != 0) {
        w.moved_to[L.contact[s]] = ++entry;
        L.contact[s] = entry;
      }
  }
  if (found_total > kMaxSlots)
    throw Error(
        fmt::format("pair list: {} pairs of particles within reach, more than the {} its 32-bit slot "
                    "indices can number (about 4e8 particles of a dense bed)",
                    found_total, kMaxSlots));
  if (have_old) {
    const size_t peak = L.history.size();  // open contacts and holes: what the store held at most since the last build
    reorder_store(L, w.moved_to, static_cast<size_t>(open));
    trim_capacity(L.history, peak);
  } else {
    L.history.assign(1, StoreEntry{});
  }
  L.clear_holes();  // the store is compact
  // The steps' lists of opening and closing contacts are empty between
  // steps; after a step that opened many at once (a fresh bed's first
  // contacts: 34 B a particle on the 10^6-sphere drum) they give it back.
  for (auto& q : L.pending) trim_capacity(q, 0);
  for (auto& q : L.closed) trim_capacity(q, 0);
  L.rolling = has_rolling(model);
  build_reverse_index(L, static_cast<size_t>(n), true);

  L.x0.assign(p.x.begin(), p.x.end());
  L.y0.assign(p.y.begin(), p.y.end());
  L.z0.assign(p.z.begin(), p.z.end());
  L.set_reference_error();
  L.rebuild_workspace = w.bytes();
  ++L.builds;
}

}  // namespace drumdem
