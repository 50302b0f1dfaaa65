// The Verlet half list against an O(N^2) brute-force search; open contacts
// carried across rebuilds (the store put back in slot order, holes dropped); no contact missed by the step;
// bit-identical results on 1 and 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "contact/law_registry.hpp"
#include "core/periodic.hpp"
#include "model/model.hpp"
#include "model/time_step.hpp"
#include "neighbor/verlet.hpp"
#include "sim/step.hpp"
#include "state/capacity.hpp"
#include "state/state.hpp"

namespace drumdem {
namespace {

using PairSet = std::set<std::pair<int32_t, int32_t>>;

Model make_model(std::array<bool, 3> periodic, std::array<double, 3> box, double skin) {
  Model m;
  m.materials.push_back(Material{"glass", 3.0e9, 0.3, 2440.0});
  m.set_pair(0, 0,
             make_pair_params(m.materials[0], m.materials[0], laws_of<Hertz, MindlinDeresiewicz>, 0.35, 0.1, 0.0));
  m.domain.periodic = periodic;
  m.domain.lower = {0.0, 0.0, 0.0};
  m.domain.upper = {box[0], box[1], box[2]};
  m.skin = skin;
  m.time_step = 1e-7;
  return m;
}

// Radii uniform in [r_min, ratio r_min]; positions uniform in the box
// (overlaps allowed: only the geometry of the list is under test).
Particles random_particles(int n, double r_min, double ratio, std::array<double, 3> box, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles p;
  for (int i = 0; i < n; ++i)
    p.add({u(rng) * box[0], u(rng) * box[1], u(rng) * box[2]}, {0, 0, 0}, {0, 0, 0},
          r_min * (1.0 + (ratio - 1.0) * u(rng)), 2440.0, 0);
  return p;
}

PeriodicImage image_of(const Model& m) {
  return PeriodicImage(m.domain.periodic, {m.domain.length().x, m.domain.length().y, m.domain.length().z});
}

// All pairs i < j with minimum-image centre distance < r_i + r_j + extra.
PairSet brute_force(const Model& m, const Particles& p, double extra) {
  const PeriodicImage image = image_of(m);
  PairSet pairs;
  const int32_t n = static_cast<int32_t>(p.size());
  for (int32_t i = 0; i < n; ++i)
    for (int32_t j = i + 1; j < n; ++j) {
      const double dx = image.fold(0, p.x[j] - p.x[i]), dy = image.fold(1, p.y[j] - p.y[i]),
                   dz = image.fold(2, p.z[j] - p.z[i]), reach = p.radius[i] + p.radius[j] + extra;
      if (dx * dx + dy * dy + dz * dz < reach * reach) pairs.insert({i, j});
    }
  return pairs;
}

// The list's pairs; checks the CSR shape, the sort order and the reverse index.
PairSet listed(const PairList& L, size_t n) {
  PairSet pairs;
  EXPECT_EQ(L.start.size(), n + 1);
  EXPECT_EQ(L.contact.size(), L.partner.size());
  EXPECT_EQ(L.between_output.size(), static_cast<size_t>(L.reverse_start.back()));
  // The store after a build: the empty contact, then the open contacts in slot order.
  uint32_t entry = 0;
  for (uint32_t c : L.contact) {
    if (c != 0) {
      EXPECT_EQ(c, ++entry) << "store not in slot order";
    }
  }
  EXPECT_EQ(L.history.size(), entry + 1u);
  std::vector<int64_t> seen(L.partner.size(), 0);
  for (size_t i = 0; i < n; ++i) {
    for (int64_t s = L.start[i]; s < L.start[i + 1]; ++s) {
      EXPECT_GT(L.partner[s], static_cast<int32_t>(i));
      if (s > L.start[i]) {
        EXPECT_LT(L.partner[s - 1], L.partner[s]) << "partners of " << i << " not sorted";
      }
      pairs.insert({static_cast<int32_t>(i), L.partner[s]});
      EXPECT_EQ(L.find(static_cast<int32_t>(i), L.partner[s]), s);
    }
    for (int64_t q = L.reverse_start[i]; q < L.reverse_start[i + 1]; ++q) {
      const int64_t s = L.reverse_slot[q];
      EXPECT_EQ(L.partner[s], static_cast<int32_t>(i));
      ++seen[s];
    }
  }
  // The reverse index holds exactly the slots between force blocks.
  EXPECT_GT(L.force_block, 0);
  for (size_t i = 0; i < n && L.force_block > 0; ++i)
    for (int64_t s = L.start[i]; s < L.start[i + 1]; ++s) {
      const bool between = L.partner[s] / L.force_block != static_cast<int64_t>(i) / L.force_block;
      EXPECT_EQ(seen[s], between ? 1 : 0) << "slot " << s << " in the reverse index";
    }
  return pairs;
}

struct ListCase {
  int periodic_mask;    // bit a: axis a periodic
  double radius_ratio;  // largest / smallest radius
  double cutoffs;       // box edge in units of the cell size 2 R_max + skin
  std::string name() const {
    std::string s = "p";
    for (int a = 0; a < 3; ++a) s += (periodic_mask >> a & 1) ? "1" : "0";
    s += radius_ratio > 2.0 ? "_ratio3" : "_ratio1_5";
    s += "_box" + std::to_string(static_cast<int>(cutoffs * 10));
    return s;
  }
};

void PrintTo(const ListCase& c, std::ostream* os) { *os << c.name(); }

class ListMatchesBruteForce : public ::testing::TestWithParam<ListCase> {};

TEST_P(ListMatchesBruteForce, AcrossRebuildsWithHistoryCarried) {
  const ListCase c = GetParam();
  const double r_min = 1e-4, r_max = c.radius_ratio * r_min, skin = 0.2 * r_min;
  const double cell = 2.0 * r_max + skin;
  const std::array<double, 3> box{c.cutoffs * cell, c.cutoffs * cell * 0.9, c.cutoffs * cell * 1.1};
  const std::array<bool, 3> periodic{(c.periodic_mask & 1) != 0, (c.periodic_mask & 2) != 0,
                                     (c.periodic_mask & 4) != 0};
  const Model m = make_model(periodic, box, skin);
  std::mt19937_64 rng(1234 + c.periodic_mask * 7 + static_cast<int>(c.cutoffs * 10));
  // ~0.3 solid fraction of mean spheres: dense enough for many pairs.
  const double r_mean = 0.5 * (r_min + r_max);
  const double volume = box[0] * box[1] * box[2];
  const int n = std::clamp(static_cast<int>(0.3 * volume / (4.18879 * r_mean * r_mean * r_mean)), 40, 3000);
  Particles p = random_particles(n, r_min, c.radius_ratio, box, rng);
  PairList L;
  build_pair_list(m, p, L);
  ASSERT_EQ(listed(L, p.size()), brute_force(m, p, skin));
  ASSERT_GT(L.slots(), 0u);

  std::normal_distribution<double> step(0.0, 0.15 * r_min);
  int64_t carried = 0, fresh = 0;
  for (int round = 0; round < 6; ++round) {
    // Open a contact in every other slot (the rest stay apart), its history
    // marked with its pair's identity; the store then is out of slot order
    // (a kept contact of the last build, then the new ones).
    for (int32_t i = 0; i < n; ++i)
      for (int64_t s = L.start[i]; s < L.start[i + 1]; ++s) {
        if ((i + L.partner[s]) % 2 != round % 2) continue;
        ContactHistory& h = L.open(s) ? L.history_of(s) : L.open_contact(s, ContactHistory{});
        h.normal_force = i * 100000.0 + L.partner[s];
        h.max_overlap = 1.0 + i;
        h.tangential[2] = -1.0 * L.partner[s];
        h.path = 2;
        h.sliding = 1;
      }
    // Close some (their entries become holes the rebuild drops).
    for (int32_t i = 0; i < n; ++i)
      for (int64_t s = L.start[i]; s < L.start[i + 1]; ++s)
        if ((7 * i + L.partner[s]) % 5 == 0) L.contact[s] = 0;
    PairSet before;
    for (int32_t i = 0; i < n; ++i)
      for (int64_t s = L.start[i]; s < L.start[i + 1]; ++s)
        if (L.open(s)) before.insert({i, L.partner[s]});
    // Random walk; open axes drift freely, periodic ones are wrapped by the build.
    for (int32_t i = 0; i < n; ++i) {
      p.x[i] += step(rng);
      p.y[i] += step(rng);
      p.z[i] += step(rng);
    }
    build_pair_list(m, p, L);
    const PairSet after = listed(L, p.size());
    ASSERT_EQ(after, brute_force(m, p, skin)) << "round " << round;
    for (int32_t i = 0; i < n; ++i) {
      if (periodic[0]) {
        EXPECT_GE(p.x[i], 0.0);
        EXPECT_LT(p.x[i], box[0]);
      }
      if (periodic[1]) {
        EXPECT_GE(p.y[i], 0.0);
        EXPECT_LT(p.y[i], box[1]);
      }
      if (periodic[2]) {
        EXPECT_GE(p.z[i], 0.0);
        EXPECT_LT(p.z[i], box[2]);
      }
    }
    for (int32_t i = 0; i < n; ++i)
      for (int64_t s = L.start[i]; s < L.start[i + 1]; ++s) {
        const int32_t j = L.partner[s];
        const ContactHistory& h = L.history_of(s);
        if (before.count({i, j})) {
          ++carried;
          EXPECT_EQ(h.normal_force, i * 100000.0 + j);
          EXPECT_EQ(h.max_overlap, 1.0 + i);
          EXPECT_EQ(h.tangential[2], -1.0 * j);
          EXPECT_EQ(h.path, 2);
          EXPECT_EQ(h.sliding, 1);
        } else {
          ++fresh;
          EXPECT_FALSE(L.open(s));
          const ContactHistory zero{};
          EXPECT_EQ(std::memcmp(&h, &zero, sizeof h), 0) << "new pair " << i << "," << j << " not zeroed";
        }
      }
  }
  EXPECT_GT(carried, 0);
  EXPECT_GT(fresh, 0) << "the walk should have made new pairs";
}

std::vector<ListCase> list_cases() {
  std::vector<ListCase> cases;
  for (int mask = 0; mask < 8; ++mask)
    for (double ratio : {3.0, 1.5})
      for (double cutoffs : {8.0, 3.2, 2.5}) cases.push_back({mask, ratio, cutoffs});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(PeriodicAxesRadiiBoxes, ListMatchesBruteForce, ::testing::ValuesIn(list_cases()),
                         [](const ::testing::TestParamInfo<ListCase>& info) { return info.param.name(); });

TEST(PairList, SortByCellKeepsIdsAndListStaysExact) {
  std::mt19937_64 rng(99);
  const std::array<double, 3> box{4e-3, 3e-3, 2e-3};
  const Model m = make_model({true, false, true}, box, 2e-5);
  Particles p = random_particles(1500, 1e-4, 1.5, box, rng);
  const std::vector<double> x_by_id = p.x;
  sort_particles_by_cell(m, p);
  std::vector<int32_t> ids = p.id;
  std::sort(ids.begin(), ids.end());
  for (int32_t k = 0; k < 1500; ++k) ASSERT_EQ(ids[k], k);
  for (size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p.x[i], x_by_id[p.id[i]]);
  PairList L;
  build_pair_list(m, p, L);
  EXPECT_EQ(listed(L, p.size()), brute_force(m, p, m.skin));
}

// A simple cubic lattice of sites.x x sites.y x sites.z particles of radius
// 1e-4 m in a periodic box, spaced so that the cell order's grid (cells of
// 2 r + skin = 5e-4 m with make_model's skin of 3e-4 m) holds exactly 8 a
// cell, and each particle lists its 26 lattice neighbours (axes, face and
// body diagonals: 2.5e-4 to 4.3e-4 m, within 2 r + skin) and no more.
struct Lattice {
  Model model;
  Particles particles;
  double spacing;  // m
};
Lattice lattice(std::array<int, 3> sites) {
  const double r = 1e-4, skin = 3e-4, s = 0.5 * (2.0 * r + skin) * (1.0 + 1e-3);
  Lattice l{make_model({true, true, true}, {sites[0] * s, sites[1] * s, sites[2] * s}, skin), {}, s};
  for (int k = 0; k < sites[2]; ++k)
    for (int j = 0; j < sites[1]; ++j)
      for (int i = 0; i < sites[0]; ++i)
        l.particles.add({(i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * s}, {0, 0, 0}, {0, 0, 0}, r, 2440.0, 0);
  return l;
}

// The fraction of listed pairs whose partner lies more than `reach` particles on.
double far_fraction(const PairList& L, int64_t reach) {
  int64_t far = 0;
  for (size_t i = 0; i + 1 < L.start.size(); ++i)
    for (int64_t sl = L.start[i]; sl < L.start[i + 1]; ++sl) far += L.partner[sl] - static_cast<int64_t>(i) > reach;
  return static_cast<double>(far) / static_cast<double>(L.partner.size());
}

// Below 2 kStripPlane particles a plane of cells (here 12 x 12 cells of 8)
// the order is lexicographic in the cells, the axis of most cells (z)
// outermost, then x, then y (ties of count keep the axes' order), ties by
// id: the order every smaller bed has had.
TEST(CellOrder, RowsWhereAPlaneIsInCache) {
  Lattice l = lattice({24, 24, 40});  // cells 12 x 12 x 20: 1,152 particles a z-plane
  const std::vector<int32_t> order = cell_order(l.model, l.particles);
  const auto cell = [&](double v) { return static_cast<int>(v / (2.0 * l.spacing)); };
  const auto key = [&](int32_t i) {
    const Particles& p = l.particles;
    return std::array<int, 4>{cell(p.z[i]), cell(p.x[i]), cell(p.y[i]), p.id[i]};
  };
  ASSERT_EQ(order.size(), l.particles.size());
  for (size_t k = 1; k < order.size(); ++k) ASSERT_LT(key(order[k - 1]), key(order[k])) << k;
}

// Where a plane holds more (a long box of 18 x 18 cells of 8, 2,592 a
// plane), the middle axis (x) is cut into strips of 7 cells (about
// kStripPlane particles a plane): an owner's partners one plane on lie
// about 1,000 particles on, not 2,600, and only the pairs across a strip's
// side (3 of the 36 lattice layers of x, 9 of their 13 pairs listed) and
// across the periodic ends (1 of 48 layers of z) reach far. In rows, 9 of
// 13 pairs of every second z-layer (35 %) reach a plane on.
TEST(CellOrder, StripsWhereAPlaneIsNot) {
  Lattice l = lattice({36, 36, 48});
  Particles rows = l.particles;
  std::vector<int32_t> row_order(rows.size());
  std::iota(row_order.begin(), row_order.end(), 0);
  const auto cell = [&](double v) { return static_cast<int>(v / (2.0 * l.spacing)); };
  std::stable_sort(row_order.begin(), row_order.end(), [&](int32_t a, int32_t b) {
    return std::array<int, 3>{cell(rows.z[a]), cell(rows.x[a]), cell(rows.y[a])} <
           std::array<int, 3>{cell(rows.z[b]), cell(rows.x[b]), cell(rows.y[b])};
  });
  rows.permute(row_order);
  sort_particles_by_cell(l.model, l.particles);
  std::vector<int32_t> ids = l.particles.id;
  std::sort(ids.begin(), ids.end());
  for (size_t k = 0; k < ids.size(); ++k) ASSERT_EQ(ids[k], static_cast<int32_t>(k));

  PairList in_strips, in_rows;
  build_pair_list(l.model, l.particles, in_strips);
  build_pair_list(l.model, rows, in_rows);
  ASSERT_EQ(in_strips.partner.size(), 13 * l.particles.size());  // 26 neighbours each, listed once
  ASSERT_EQ(in_rows.partner.size(), in_strips.partner.size());
  const double strips = far_fraction(in_strips, 2 * kStripPlane), plain = far_fraction(in_rows, 2 * kStripPlane);
  EXPECT_NEAR(strips, 3.0 / 36 * 9 / 13 + 1.0 / 48 * 9 / 13, 0.01);
  EXPECT_NEAR(plain, 0.5 * 9 / 13 + 0.5 / 48 * 9 / 13, 0.01);
}

// The store's holes: a contact that opens takes the first hole at or after
// the entry of the open slot before it (so the store stays near slot
// order), else the highest hole below, else a new entry at the end; reused
// entries are zeroed. A list whose holes are not known (a restored state)
// derives them from the slots and gives the same entries.
TEST(PairList, OpeningContactsTakeHolesNearTheirSlots) {
  std::mt19937_64 rng(5);
  const std::array<double, 3> box{2e-3, 2e-3, 2e-3};
  const Model m = make_model({true, true, true}, box, 5e-5);
  Particles p = random_particles(400, 1e-4, 1.5, box, rng);
  PairList L;
  build_pair_list(m, p, L);
  ASSERT_GE(L.slots(), 12u);
  L.pending.resize(2);
  L.closed.resize(2);
  const auto owner = [&](uint32_t slot) {
    return static_cast<int32_t>(std::upper_bound(L.start.begin(), L.start.end(), int64_t(slot)) - L.start.begin() - 1);
  };
  const auto open = [&](PairList& list, std::vector<uint32_t> slots) {
    for (size_t k = 0; k < slots.size(); ++k)  // the first half on thread 0, the rest on thread 1
      list.pending[2 * k < slots.size() ? 0 : 1].push_back({owner(slots[k]), slots[k]});
    list.open_pending(2);
    for (auto& t : list.pending) t.clear();
  };
  open(L, {0, 1, 2, 3, 4, 5});
  for (uint32_t s = 0; s < 6; ++s) ASSERT_EQ(L.contact[s], s + 1);
  L.history_of(1).normal_force = 1.0;  // entry 2
  L.history_of(4).normal_force = 4.0;  // entry 5
  L.close_contact(4, 0);
  L.close_contact(1, 1);
  PairList restored = L;  // as read back from a checkpoint: its holes not yet known
  restored.holes.clear();
  for (auto& t : restored.closed) t.clear();
  restored.holes_known = false;
  for (PairList* list : {&L, &restored}) {
    EXPECT_FALSE(list->open(1) || list->open(4));
    open(*list, {1, 4, 6});
    EXPECT_EQ(list->contact[1], 2u);  // back in their own entries: the first hole after slot 0's (1), slot 3's (4)
    EXPECT_EQ(list->contact[4], 5u);
    EXPECT_EQ(list->contact[6], 7u);  // no hole left: the end
    EXPECT_EQ(list->history.size(), 8u);
    EXPECT_EQ(list->history_of(1).normal_force, 0.0);  // reused entries zeroed
    EXPECT_EQ(list->history_of(4).normal_force, 0.0);
    list->close_contact(0, 1);  // entry 1
    list->close_contact(2, 0);  // entry 3
    open(*list, {8, 9});
    EXPECT_EQ(list->contact[8], 3u);  // no hole after slot 6's entry (7): the highest below
    EXPECT_EQ(list->contact[9], 1u);
    EXPECT_EQ(list->history.size(), 8u);
  }
  EXPECT_EQ(L.contact, restored.contact);
  // A rebuild compacts the store and forgets the holes.
  L.close_contact(3, 0);
  build_pair_list(m, p, L);
  EXPECT_TRUE(L.holes.empty() && L.closed[0].empty() && L.holes_known);
  EXPECT_EQ(L.history.size(), L.open_contacts() + 1);
}

// The build positions are floats: each within reference_error of the
// position it rounds (3D), and that bound small beside any skin, here for
// coordinates up to 2 m (a long drum of a few million spheres).
TEST(PairList, FloatBuildPositionsAreWithinTheirBound) {
  std::mt19937_64 rng(17);
  const std::array<double, 3> box{2.0, 0.02, 0.02};
  const Model m = make_model({false, false, false}, box, 2e-5);
  Particles p = random_particles(3000, 1e-3, 1.5, box, rng);
  p.x[0] = -1.75;  // negative, and a value rounded to zero
  p.y[1] = 1e-50;
  PairList L;
  build_pair_list(m, p, L);
  ASSERT_EQ(L.x0.size(), p.size());
  double worst = 0.0;
  for (size_t i = 0; i < p.size(); ++i)
    worst = std::max(worst, std::hypot(L.x0[i] - p.x[i], L.y0[i] - p.y[i], L.z0[i] - p.z[i]));
  EXPECT_GT(worst, 0.0);
  EXPECT_LE(worst, L.reference_error);
  EXPECT_LT(L.reference_error, 2.5e-7);  // 2^-24 of 2 m and a little
  EXPECT_GT(L.reference_error, 0.5 * worst);
}

// A gas of non-overlapping spheres with random velocities, gravity and a floor.
State random_gas(const Model& m, int n, std::array<double, 3> box, double speed, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const PeriodicImage image = image_of(m);
  State s;
  Particles& p = s.particles;
  int tries = 0;
  while (static_cast<int>(p.size()) < n && tries++ < 200 * n) {
    const double r = 1e-4 * (1.0 + 0.5 * u(rng));
    const Vec3 x{u(rng) * box[0], r + u(rng) * (box[1] - 2 * r), u(rng) * box[2]};
    bool free = true;
    for (size_t j = 0; j < p.size() && free; ++j) {
      const double dx = image.fold(0, p.x[j] - x.x), dy = image.fold(1, p.y[j] - x.y), dz = image.fold(2, p.z[j] - x.z),
                   reach = p.radius[j] + r;
      free = dx * dx + dy * dy + dz * dz >= reach * reach;
    }
    if (!free) continue;
    p.add(x, {speed * (2 * u(rng) - 1), speed * (2 * u(rng) - 1), speed * (2 * u(rng) - 1)},
          {1e3 * (2 * u(rng) - 1), 1e3 * (2 * u(rng) - 1), 1e3 * (2 * u(rng) - 1)}, r, 2440.0, 0);
  }
  return s;
}

Model gas_model(std::array<double, 3> box) {
  Model m = make_model({true, false, true}, box, 2e-5);
  m.walls.push_back(PlaneWall{{0, 0, 0}, {0, 1, 0}, {0, 0, 0}, 0});
  m.gravity = {0, -9.81e3, 0};  // strong, so the gas piles on the floor within the test
  m.time_step = 0.4 * critical_time_step(m.materials, {1e-4});
  return m;
}

TEST(Step, NoTouchingPairMissedByTheStep) {
  const std::array<double, 3> box{3e-3, 3e-3, 3e-3};
  const Model m = gas_model(box);
  State s = random_gas(m, 700, box, 2.0, 7);
  ASSERT_EQ(s.particles.size(), 700u);
  // One thread: this test is about the list, and a step per call is cheap
  // without a team to synchronise (the thread count is covered below).
  const int threads_before = omp_get_max_threads();
  omp_set_num_threads(1);
  prepare(m, s);
  int64_t touching_checked = 0;
  const int64_t builds_at_start = s.pairs.builds;
  for (int k = 0; k < 400; ++k) {
    // The list after advance(1) is the one that step used (a rebuild happens
    // only at its start, from these positions): every pair touching at these
    // positions must be in it.
    const Particles before = s.particles;
    advance(m, s, 1);
    if (k % 8 != 0) continue;
    const PairSet touching = brute_force(m, before, 0.0);
    for (const auto& [i, j] : touching) {
      ASSERT_GE(s.pairs.find(i, j), 0) << "pair " << i << "," << j << " touching at step " << k << " not listed";
      ++touching_checked;
    }
  }
  omp_set_num_threads(threads_before);
  EXPECT_GT(s.pairs.builds - builds_at_start, 5) << "the gas should move enough to rebuild";
  EXPECT_GT(touching_checked, 100);
}

// Between rebuilds the store holds no more entries than contacts were open
// at once (closed contacts' entries are reused), not one for every contact
// since the last rebuild. The gas's laws hold no contact beyond touching,
// so none closes after open_pending within a step.
TEST(Step, StoreHoldsAsManyEntriesAsContactsOpenAtOnce) {
  const std::array<double, 3> box{3e-3, 3e-3, 3e-3};
  Model m = gas_model(box);
  m.skin = 2e-4;  // few rebuilds: many contacts open and close between them
  State s = random_gas(m, 700, box, 2.0, 3);
  const int threads_before = omp_get_max_threads();
  omp_set_num_threads(1);
  prepare(m, s);
  int64_t builds = -1, most_open = 0, reused = 0, steps_checked = 0;
  size_t opened_since = 0;
  for (int k = 0; k < 600; ++k) {
    const PairList before = s.pairs;
    advance(m, s, 1);
    const auto open = static_cast<int64_t>(s.pairs.open_contacts());
    if (s.pairs.builds != builds) {  // rebuilt at this step's start: the store compact, then this step's openings
      builds = s.pairs.builds;
      most_open = open;
      opened_since = 0;
      continue;
    }
    most_open = std::max(most_open, open);
    ++steps_checked;
    for (size_t sl = 0; sl < s.pairs.slots(); ++sl)
      if (!before.open(sl) && s.pairs.open(sl)) {
        ++opened_since;
        reused += s.pairs.contact[sl] < before.history.size();
      }
    ASSERT_LE(static_cast<int64_t>(s.pairs.history.size()) - 1, most_open) << "step " << k;
  }
  omp_set_num_threads(threads_before);
  EXPECT_GT(steps_checked, 300);
  EXPECT_GT(reused, 50) << "contacts should have opened in entries that closed ones left";
  EXPECT_GT(opened_since, 0u);
}

// The list goes stale by the time a particle is skin/2 from its (exact)
// build position, measured from the float one, and not well before.
TEST(Step, ListStaleOnceAParticleMovedHalfTheSkin) {
  const std::array<double, 3> box{3e-3, 3e-3, 3e-3};
  Model m = gas_model(box);
  m.gravity = {0, 0, 0};
  m.walls.clear();
  State s;
  s.particles.add({1.2345678e-3, 1.5e-3, 1.5e-3}, {3.0, 0.0, 0.0}, {}, 1e-4, 2440.0, 0);
  s.particles.add({1.2345678e-3, 1.5e-3, 0.4e-3}, {0.0, 0.0, 0.0}, {}, 1e-4, 2440.0, 0);
  prepare(m, s);
  const double half = 0.5 * m.skin;
  int64_t builds = -1, stale_steps = 0;
  double built_at = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double x_before = s.particles.x[0];
    advance(m, s, 1);
    if (s.pairs.builds != builds) {  // built at this step's start, from the position before it
      builds = s.pairs.builds;
      built_at = x_before;
    }
    const double moved = std::abs(s.particles.x[0] - built_at);
    if (moved > half) {
      EXPECT_TRUE(s.pair_list_stale) << "step " << k;
    }
    if (moved < half - 2.0 * s.pairs.reference_error) {
      EXPECT_FALSE(s.pair_list_stale) << "step " << k;
    }
    stale_steps += s.pair_list_stale;
  }
  EXPECT_GT(stale_steps, 3);
}

// Also with EPSD rolling resistance on every pair (its torques summed in
// the gather, contact/rolling_law.hpp).
TEST(Step, BitIdenticalOnOneAndTwoThreads) {
  for (const bool rolling : {false, true}) {
    const std::array<double, 3> box{4e-3, 3e-3, 3e-3};
    Model m = gas_model(box);
    if (rolling)
      for (PairParams& p : m.pair_params) {
        p.laws.rolling = law_id<EpsdRolling>;
        p.rolling_friction = 0.1;
        p.rolling_stiffness = 2.25;
        p.rolling_damping = 0.3;
      }
    const State initial = random_gas(m, 900, box, 1.0, 11);
    const int threads_before = omp_get_max_threads();
    std::vector<State> results;
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      State s = initial;
      prepare(m, s);
      advance(m, s, 300);
      results.push_back(std::move(s));
    }
    omp_set_num_threads(threads_before);
    const Particles &a = results[0].particles, &b = results[1].particles;
    ASSERT_EQ(a.size(), b.size());
    EXPECT_GT(results[0].pairs.builds, 1);
    EXPECT_GT(results[0].pairs.force_block, 1);           // sums within blocks
    EXPECT_GT(results[0].pairs.reverse_start.back(), 0);  // and between them
    // The gather adds every output between blocks: zero for a pair apart.
    const PairList& L = results[0].pairs;
    int64_t open = 0;
    for (int64_t q = 0; q < L.reverse_start.back(); ++q) {
      const PairOutput o = L.between_at(q);
      if (L.open(L.reverse_slot[q]))
        ++open;
      else
        EXPECT_TRUE(o.force.x == 0.0 && o.force.y == 0.0 && o.force.z == 0.0 && o.moment.x == 0.0 &&
                    o.moment.y == 0.0 && o.moment.z == 0.0)
            << "output " << q << " of a pair apart";
    }
    EXPECT_GT(open, 0);
    auto same = [](const std::vector<double>& u, const std::vector<double>& v) {
      return u.size() == v.size() && std::memcmp(u.data(), v.data(), u.size() * sizeof(double)) == 0;
    };
    // The store too: the same entries (holes reused alike) and histories.
    const PairList& L2 = results[1].pairs;
    EXPECT_EQ(L.contact, L2.contact);
    ASSERT_EQ(L.history.size(), L2.history.size());
    EXPECT_EQ(std::memcmp(L.history.data(), L2.history.data(), L.history.size() * sizeof(StoreEntry)), 0);
    EXPECT_TRUE(same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z));
    EXPECT_TRUE(same(a.vx, b.vx) && same(a.vy, b.vy) && same(a.vz, b.vz));
    EXPECT_TRUE(same(a.wx, b.wx) && same(a.wy, b.wy) && same(a.wz, b.wz)) << (rolling ? "with rolling" : "");
    EXPECT_EQ(a.id, b.id);
  }
}

// The store's vector: contents kept through growth, shrinking and copies;
// new elements zero; shrinking in place (the same address), to whole pages.
TEST(Capacity, PageVectorKeepsItsContentsAndShrinksInPlace) {
  PageVector<StoreEntry> v;
  EXPECT_EQ(v.capacity(), 0u);
  v.resize(3);
  EXPECT_EQ(v.capacity(), 32u);  // one 4096-B page of 128-B entries
  for (size_t k = 0; k < 3; ++k) EXPECT_EQ(v[k].normal_force, 0.0);
  for (size_t k = 0; k < 3; ++k) v[k].normal_force = double(k) + 0.5;
  resize_with_margin(v, 100000);  // growth by remapping: the first three kept, the rest zero
  EXPECT_EQ(v.size(), 100000u);
  EXPECT_GE(v.capacity(), 106250u);
  EXPECT_EQ(v[2].normal_force, 2.5);
  EXPECT_EQ(v[99999].normal_force, 0.0);
  v[99999].max_overlap = 1e-6;
  const PageVector<StoreEntry> copy = v;  // a copy of its own
  v[2].normal_force = -1.0;
  EXPECT_EQ(copy[2].normal_force, 2.5);
  EXPECT_EQ(copy[99999].max_overlap, 1e-6);
  EXPECT_EQ(copy.size(), 100000u);
  v[1000].normal_force = 7.0;
  v.resize(1000);
  const StoreEntry* first = v.data();
  trim_capacity(v, 1000);  // far beyond 1/8: shrunk to 1000 + 1/16 (whole pages), in place
  EXPECT_EQ(v.data(), first);
  EXPECT_EQ(v.capacity(), 1088u);  // 1062 entries need 34 pages of 32
  EXPECT_EQ(v[2].normal_force, -1.0);
  trim_capacity(v, 1000);  // within the margin: unchanged
  EXPECT_EQ(v.capacity(), 1088u);
  v.resize(1001);  // an element taken again within the capacity is zero, whatever the pages held
  EXPECT_EQ(v[1000].normal_force, 0.0);
  v.assign(1, StoreEntry{});
  v.shrink_to(0);  // never below the size
  EXPECT_EQ(v.capacity(), 32u);
  v.clear();
  v.shrink_to(0);
  EXPECT_EQ(v.capacity(), 0u);
  EXPECT_EQ(v.data(), nullptr);
}

// The arrays a rebuild rewrites whole (the reverse index's PageVectors)
// take their need plus 1/16 from the first time, so a count that drifts by
// a little from one build to the next does not grow them again (a
// 10^6-sphere rebuild spent 0.19 s of 0.5 s on that), and give memory back
// beyond 1/8, in place; capacities are whole pages.
TEST(Capacity, ResizeForRewriteOfAPageVectorShrinksInPlace) {
  PageVector<double> v;  // 512 a page
  resize_for_rewrite(v, 16000);
  EXPECT_EQ(v.size(), 16000u);
  EXPECT_EQ(v.capacity(), 17408u);  // 17,000 rounded up to 34 pages
  const double* first = v.data();
  resize_for_rewrite(v, 16900);
  EXPECT_EQ(v.capacity(), 17408u);
  resize_for_rewrite(v, 15500);  // 17408 is within 15500 + 1/8 + 64 = 17501: kept
  EXPECT_EQ(v.capacity(), 17408u);
  resize_for_rewrite(v, 14000);  // beyond it: shrunk to 14,875 rounded up (15,360), in place
  EXPECT_EQ(v.size(), 14000u);
  EXPECT_EQ(v.capacity(), 15360u);
  EXPECT_EQ(v.data(), first);
  resize_for_rewrite(v, 20000);  // grown with the margin: 21,250 rounded up
  EXPECT_EQ(v.capacity(), 21504u);
  resize_for_rewrite(v, 0);
  EXPECT_EQ(v.size(), 0u);
}

}  // namespace
}  // namespace drumdem
