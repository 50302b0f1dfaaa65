// Re-sorting the particles during a run (neighbor/resort.hpp). A state
// renumbered by a shuffled order is the same state particle by particle
// (by id): arrays, open contacts with their histories (mirrored where the
// pair's order turns round), wall and drum histories, wetting and bonds;
// and it still goes through a checkpoint. A run re-sorted at every list
// build follows the run without re-sorting to round-off (the sums run in
// another order); it is bit-identical on one and two threads and across a
// checkpoint taken right after a re-sort; and a run directory's frames
// agree with the unsorted run's, particle by particle and contact by
// contact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <random>

#include <fmt/format.h>

#include "granulation/granulation.hpp"
#include "io/checkpoint.hpp"
#include "io/run_reader.hpp"
#include "neighbor/resort.hpp"
#include "run/runner.hpp"
#include "sim/contact_forces.hpp"
#include "sim/drum_slots.hpp"
#include "sim/step.hpp"
#include "support/beds.hpp"
#include "support/scenario_texts.hpp"
#include "support/scenes.hpp"

namespace drumdem::test {
namespace {

namespace fs = std::filesystem;

bool same_bytes(const void* a, const void* b, size_t n) { return std::memcmp(a, b, n) == 0; }
template <class T>
bool same_bytes(const T& a, const T& b) {
  return same_bytes(&a, &b, sizeof(T));
}

std::vector<int32_t> index_of_id(const Particles& p) {
  std::vector<int32_t> at(p.size(), -1);
  for (size_t i = 0; i < p.size(); ++i) at[p.id[i]] = static_cast<int32_t>(i);
  return at;
}

// The wet periodic slice after its beads have fallen through the spray and
// bonded: pair histories (Thornton's adhesive law, JKR energies), drum
// slots, wetting and bonds all live.
Scenario bonded_slice() {
  Scenario sc = parse_scenario(wet_periodic_slice(), "wet.toml");
  prepare(sc.model(), sc.state);
  advance_granulation(sc.model(), sc.state, 10000, nullptr);
  return sc;
}

// Everything of `a` is in `b` under b's numbering (b = a permuted).
void expect_same_state_by_id(const State& a, const State& b) {
  const Particles &p = a.particles, &q = b.particles;
  ASSERT_EQ(p.size(), q.size());
  const size_t n = p.size();
  const std::vector<int32_t> at = index_of_id(q);
  for (size_t i = 0; i < n; ++i) {
    const int32_t k = at[p.id[i]];
    ASSERT_GE(k, 0);
    for (auto f : {&Particles::x,    &Particles::y,        &Particles::z,           &Particles::vx,
                   &Particles::vy,   &Particles::vz,       &Particles::wx,          &Particles::wy,
                   &Particles::wz,   &Particles::fx,       &Particles::fy,          &Particles::fz,
                   &Particles::tx,   &Particles::ty,       &Particles::tz,          &Particles::radius,
                   &Particles::mass, &Particles::inv_mass, &Particles::inv_inertia, &Particles::wet_surface_energy})
      ASSERT_TRUE(same_bytes((p.*f)[i], (q.*f)[k])) << "particle id " << p.id[i];
    ASSERT_EQ(p.material[i], q.material[k]);
  }
  // Open contacts: each in b's list, under its smaller new index, with its
  // history and output as seen from that body; nothing else open.
  const PairList &L = a.pairs, &M = b.pairs;
  int64_t open = 0;
  for (size_t i = 0; i < n; ++i)
    for (int64_t sl = L.start[i]; sl < L.start[i + 1]; ++sl) {
      if (!L.open(sl)) continue;
      ++open;
      const int32_t u = at[p.id[i]], v = at[p.id[L.partner[sl]]];
      const int64_t t = M.find(u, v);
      ASSERT_GE(t, 0) << "open contact of ids " << p.id[i] << ", " << p.id[L.partner[sl]] << " lost";
      const bool turned = u > v;
      ASSERT_TRUE(M.open(t));
      EXPECT_TRUE(same_bytes(turned ? mirrored(L.history_of(sl)) : L.history_of(sl), M.history_of(t)));
      const int32_t owner = std::min(u, v);  // kept outputs follow (all of them with blocks of one)
      if (L.between_index(static_cast<int64_t>(i), sl) >= 0 && M.between_index(owner, t) >= 0) {
        const PairOutput o = turned ? mirrored(L.output_of(i, sl)) : L.output_of(i, sl), m = M.output_of(owner, t);
        EXPECT_TRUE(same_bytes(o.force, m.force) && same_bytes(o.moment, m.moment));
        EXPECT_EQ(L.rolling, M.rolling);
        if (L.rolling) {
          EXPECT_TRUE(same_bytes(o.rolling, m.rolling));  // kept only where a pair resists rolling
        }
      }
    }
  EXPECT_EQ(open, static_cast<int64_t>(M.open_contacts()));
  ASSERT_EQ(M.reverse_slot.size(), M.partner.size());
  // Walls, drum, loads, wetting, bonds: per id.
  ASSERT_EQ(a.wall_history.size(), b.wall_history.size());
  for (size_t w = 0; n > 0 && w < a.wall_history.size() / n; ++w)
    for (size_t i = 0; i < n; ++i)
      EXPECT_TRUE(same_bytes(a.wall_history[w * n + i], b.wall_history[w * n + at[p.id[i]]]));
  ASSERT_EQ(a.drum_history.size(), b.drum_history.size());
  for (size_t i = 0; i < n; ++i) {
    const ContactHistory *h = drum_histories(a, i), *g = drum_histories(b, at[p.id[i]]);
    ASSERT_EQ(h == nullptr, g == nullptr);
    if (h) {
      EXPECT_TRUE(same_bytes(h, g, 3 * sizeof(ContactHistory)));
    }
    const DrumLoad *l = drum_load_of(a, i), *k = drum_load_of(b, at[p.id[i]]);
    ASSERT_EQ(l == nullptr, k == nullptr);
    if (l) {
      EXPECT_TRUE(same_bytes(*l, *k));
    }
  }
  const Wetting &w = a.wetting, &x = b.wetting;
  ASSERT_EQ(w.residence.size(), x.residence.size());
  for (size_t i = 0; i < n && !w.empty(); ++i) {
    const size_t k = static_cast<size_t>(at[p.id[i]]);
    EXPECT_TRUE(same_bytes(w.spray_time[i], x.spray_time[k]) && same_bytes(w.dry_time[i], x.dry_time[k]) &&
                same_bytes(w.zone_energy[i], x.zone_energy[k]));
    EXPECT_EQ(w.spray[i], x.spray[k]);
    EXPECT_EQ(w.inside[i], x.inside[k]);
    for (size_t s = 0; s < w.residence.size() / n; ++s) {
      EXPECT_TRUE(same_bytes(w.residence[s * n + i], x.residence[s * n + k]));
      EXPECT_EQ(w.passes[s * n + i], x.passes[s * n + k]);
    }
  }
  ASSERT_EQ(a.bonds.size(), b.bonds.size());
  for (const Bond& d : a.bonds) {
    const int32_t u = at[p.id[d.i]], v = at[p.id[d.j]];
    Bond e = d;
    e.i = std::min(u, v);
    e.j = std::max(u, v);
    const auto it =
        std::find_if(b.bonds.begin(), b.bonds.end(), [&](const Bond& c) { return c.i == e.i && c.j == e.j; });
    ASSERT_NE(it, b.bonds.end());
    EXPECT_TRUE(same_bytes(e, *it));
  }
  EXPECT_TRUE(std::is_sorted(b.bonds.begin(), b.bonds.end(),
                             [](const Bond& c, const Bond& d) { return c.i < d.i || (c.i == d.i && c.j < d.j); }));
}

std::vector<int32_t> shuffled(size_t n, uint64_t seed) {
  std::vector<int32_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  return order;
}

// [simulation] sort_interval: an integer >= 0; by default 0 below 1024
// particles (the slice has 200) and kSortInterval from there.
TEST(Resort, ScenarioKeyIsChecked) {
  const auto with = [](const std::string& value) {
    return edited(periodic_slice, "gravity = [0.0, -9.81, 0.0]\n",
                  "gravity = [0.0, -9.81, 0.0]\nsort_interval = " + value + "\n");
  };
  for (const std::string& bad : {std::string("-1"), std::string("2.5"), std::string("\"often\"")}) {
    const std::string text = with(bad);
    expect_scenario_error(text, "bad.toml",
                          {fmt::format("bad.toml:{}: key 'simulation.sort_interval'", line_of(text, "sort_interval"))});
  }
  EXPECT_EQ(parse_scenario(with("7"), "ok.toml").model().sort_interval, 7);
  EXPECT_EQ(parse_scenario(periodic_slice, "ok.toml").model().sort_interval, 0);
  const std::string large = edited(periodic_slice, "sizes = [[0.0008, 120], [0.0010, 80]]", "sizes = [[0.0002, 1100]]");
  EXPECT_EQ(parse_scenario(large, "ok.toml").model().sort_interval, kSortInterval);
}

TEST(Resort, MirroringTwiceGivesTheContactBack) {
  ContactHistory h;
  h.normal_force = 1.5;
  h.max_overlap = 2e-6;
  h.tangential[0] = 0.25;
  h.tangential[2] = -0.5;
  h.direction[1] = 1.0;
  h.turn_unload = 0.3;
  h.path = 2;
  h.rolling[2] = 1e-6;
  const ContactHistory m = mirrored(h);
  EXPECT_EQ(m.tangential[0], -0.25);
  EXPECT_EQ(m.direction[1], -1.0);
  EXPECT_EQ(m.rolling[2], -1e-6);
  EXPECT_EQ(m.turn_unload, 0.3);  // signed along the direction, which turned too
  EXPECT_EQ(m.normal_force, 1.5);
  EXPECT_TRUE(same_bytes(mirrored(m), h));
}

TEST(Resort, ShuffledStateIsTheSameStateById) {
  ThreadLimit one_thread(1);
  {  // plane wall (the floor), periodic axes, Mindlin-Deresiewicz histories
    Bed bed = periodic_gas();
    advance(bed.model, bed.state, 600);
    State b = bed.state;
    permute_state(b, shuffled(b.particles.size(), 3));
    expect_same_state_by_id(bed.state, b);
  }
  {  // drum slots, wetting, bonds; then a checkpoint of the shuffled state
    Scenario sc = bonded_slice();
    ASSERT_GT(sc.state.bonds.size(), 0u);
    State b = sc.state;
    permute_state(b, shuffled(b.particles.size(), 5));
    expect_same_state_by_id(sc.state, b);
    b.pair_list_stale = true;  // as after a re-sort: the next step rebuilds
    const std::string file = ::testing::TempDir() + "shuffled_state.bin";
    write_checkpoint(file, b);
    State c;
    read_checkpoint(file, c);  // its consistency checks pass (drum slots in particle order, bonds sorted)
    EXPECT_EQ(state_hash(c), state_hash(b));
  }
}

// Largest difference of particle quantities between two states, by id:
// positions against `length`, velocities against the largest speed, spins
// against the largest spin.
struct Agreement {
  double position = 0.0, velocity = 0.0, spin = 0.0;
};
Agreement compare_by_id(const Particles& p, const Particles& q, double length) {
  const std::vector<int32_t> at = index_of_id(q);
  double v_max = 0.0, w_max = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    v_max = std::max(v_max, norm(p.velocity(i)));
    w_max = std::max(w_max, norm(p.spin(i)));
  }
  Agreement a;
  for (size_t i = 0; i < p.size(); ++i) {
    const size_t k = static_cast<size_t>(at[p.id[i]]);
    a.position = std::max(a.position, norm(p.position(i) - q.position(k)) / length);
    a.velocity = std::max(a.velocity, norm(p.velocity(i) - q.velocity(k)) / v_max);
    a.spin = std::max(a.spin, norm(p.spin(i) - q.spin(k)) / w_max);
  }
  return a;
}

// A step of a state renumbered in cell order against the same step of the
// state as it was: a particle's contact forces are summed in another order,
// so they agree to a few units in the last place, relative to the largest.
constexpr double kOneStep = 1e-13;

// Before every rebuild of a run (where a re-sort comes), the state and a
// copy renumbered in cell order, each one step on: the same particles and
// forces, by id, to round-off; the contacts' histories carry over.
TEST(Resort, RenumberedStateStepsAsTheStateDoes) {
  ThreadLimit one_thread(1);
  const auto check_before_rebuilds = [](const Model& m, State& s, int steps, bool wet) {
    int checked = 0;
    double worst = 0.0;
    for (int k = 0; k < steps; ++k) {
      if (s.pair_list_stale) {
        State r = s;
        permute_state(r, cell_order(m, r.particles));
        State t = s;
        if (wet) {
          advance_granulation(m, t, 1, nullptr);
          advance_granulation(m, r, 1, nullptr);
        } else {
          advance(m, t, 1);
          advance(m, r, 1);
        }
        const Particles &p = t.particles, &q = r.particles;
        const std::vector<int32_t> at = index_of_id(q);
        double f_max = 0.0;
        for (size_t i = 0; i < p.size(); ++i) f_max = std::max(f_max, norm(p.force(i)));
        const Agreement a = compare_by_id(p, q, 1e-3);
        double force = 0.0;
        for (size_t i = 0; i < p.size(); ++i) force = std::max(force, norm(p.force(i) - q.force(at[p.id[i]])) / f_max);
        worst = std::max({worst, a.position, a.velocity, a.spin, force});
        ASSERT_EQ(t.bonds.size(), r.bonds.size());
        ++checked;
      }
      if (wet)
        advance_granulation(m, s, 1, nullptr);
      else
        advance(m, s, 1);
    }
    std::printf("%d rebuilds checked: largest difference %.2e of the largest value\n", checked, worst);
    EXPECT_GE(checked, 5);
    EXPECT_LT(worst, kOneStep);
  };
  Bed drum = drum_bed(3.0, 7, true);  // 3D, end caps: drum slots
  check_before_rebuilds(drum.model, drum.state, 1500, false);
  Bed gas = periodic_gas();  // floor wall, periodic axes
  check_before_rebuilds(gas.model, gas.state, 1500, false);
  Scenario wet = bonded_slice();  // wetting, bonds
  check_before_rebuilds(wet.model(), wet.state, 1500, true);
}

// Over a whole run the sums' order shows: a granular bed amplifies a
// difference in the last bits, as it does a 1-ulp change of one velocity.
// The 2D drum over 2000 steps (35 re-sorts) stays within this.
constexpr double kRoundOff = 1e-9;

TEST(Resort, AtEveryBuildA2dDrumFollowsTheUnsortedRunToRoundOff) {
  ThreadLimit one_thread(1);
  Bed plain = drum_bed(3.0, 7, false);
  Bed sorted = plain;
  sorted.model.sort_interval = 1;
  const std::vector<int32_t> first = sorted.state.particles.id;
  advance(plain.model, plain.state, 2000);
  advance(sorted.model, sorted.state, 2000);
  EXPECT_GT(sorted.state.pairs.builds, 5);
  EXPECT_EQ(sorted.state.pairs.builds, plain.state.pairs.builds);
  EXPECT_NE(sorted.state.particles.id, first) << "never re-sorted";
  const Agreement a = compare_by_id(plain.state.particles, sorted.state.particles, 1e-3);
  std::printf("positions %.2e mm, velocities %.2e, spins %.2e of the largest\n", a.position, a.velocity, a.spin);
  EXPECT_LT(a.position, kRoundOff);
  EXPECT_LT(a.velocity, kRoundOff);
  EXPECT_LT(a.spin, kRoundOff);
}

TEST(Resort, SameBitsOnOneAndTwoThreadsAndAcrossACheckpointAfterAResort) {
  Bed start = drum_bed(3.0, 7, true);
  start.model.sort_interval = 1;
  std::vector<uint64_t> hashes;
  for (int threads : {1, 2}) {
    ThreadLimit limit(threads);
    State s = start.state;
    advance(start.model, s, 1500);
    hashes.push_back(state_hash(s));
  }
  EXPECT_EQ(hashes[0], hashes[1]);
  // Step until a re-sort has just happened (ids renumbered, list stale),
  // save, restore and step on in lockstep.
  ThreadLimit one_thread(1);
  State a = start.state;
  std::vector<int32_t> ids = a.particles.id;
  int k = 0;
  for (; k < 3000; ++k) {
    advance(start.model, a, 1);
    if (a.particles.id != ids) break;
  }
  ASSERT_LT(k, 3000) << "no re-sort";
  ASSERT_TRUE(a.pair_list_stale);
  const std::string file = ::testing::TempDir() + "after_resort.bin";
  write_checkpoint(file, a);
  State b;
  read_checkpoint(file, b);
  // The contacts a frame would report now are those the next step applies.
  const ContactForces reported = contact_forces(start.model, a);
  for (int chunk = 0; chunk < 5; ++chunk) {
    advance(start.model, a, 200);
    advance(start.model, b, 200);
    ASSERT_EQ(state_hash(a), state_hash(b)) << "diverged in chunk " << chunk;
  }
  State c = b;
  read_checkpoint(file, c);
  advance(start.model, c, 1);
  const Particles& p = c.particles;
  ASSERT_EQ(reported.force.size(), p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    ASSERT_TRUE(same_bytes(reported.force[i], p.force(i))) << "particle " << i;
    ASSERT_TRUE(same_bytes(reported.torque[i], p.torque(i))) << "particle " << i;
  }
}

// Two runs of the periodic slice (settle, then turning), one re-sorted at
// every build: their trajectory.h5 frames agree particle by particle and
// contact by contact (matched by ids).
constexpr double kFrames = 1e-6;
TEST(Resort, RunDirectoriesGiveTheSameFramesToRoundOff) {
  const fs::path dir = fs::path(::testing::TempDir()) / "resort_runs";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<fs::path> runs;
  for (const int interval : {0, 1}) {
    std::string text = edited(periodic_slice, "gravity = [0.0, -9.81, 0.0]\n",
                              fmt::format("gravity = [0.0, -9.81, 0.0]\nsort_interval = {}\n", interval));
    text = edited(text, "duration = 0.05", "duration = 0.02");  // a short settle, then turning
    text = edited(text, "duration = 0.01", "duration = 0.005") + "\n[output]\nframe_interval = 0.0025\n";
    const fs::path file = dir / fmt::format("slice-{}.toml", interval);
    std::ofstream(file) << text;
    RunnerOptions o;
    o.out = (dir / fmt::format("run-{}", interval)).string();
    o.threads = 1;
    o.quiet = true;
    run_scenario(file.string(), o);
    runs.push_back(o.out);
  }
  const FrameFile a(runs[0] / "trajectory.h5"), b(runs[1] / "trajectory.h5");
  ASSERT_EQ(a.count(), b.count());
  ASSERT_GE(a.count(), 6);
  bool reordered = false;  // the rows of a frame are in the run's order of the moment
  for (int64_t f = 0; f < a.count(); ++f) {
    const Frame fa = a.read(f), fb = b.read(f);
    ASSERT_EQ(fa.step, fb.step);
    reordered = reordered || fa.particles.id != fb.particles.id;
    const Agreement d = compare_by_id(fa.particles, fb.particles, 1e-3);
    EXPECT_LT(d.position, kFrames) << "frame " << f;
    EXPECT_LT(d.velocity, kFrames) << "frame " << f;
    EXPECT_LT(d.spin, kFrames) << "frame " << f;
    std::map<std::pair<int32_t, int32_t>, const Frame::Pair*> contacts;
    double force_max = 0.0;
    for (const Frame::Pair& c : fa.pairs) {
      contacts[std::minmax(c.a, c.b)] = &c;
      force_max = std::max(force_max, std::fabs(c.normal_force));
    }
    ASSERT_EQ(fa.pairs.size(), fb.pairs.size()) << "frame " << f;
    double worst = 0.0;
    for (const Frame::Pair& c : fb.pairs) {
      const auto it = contacts.find(std::minmax(c.a, c.b));
      ASSERT_NE(it, contacts.end()) << "frame " << f << ": contact " << c.a << "-" << c.b << " not in the plain run";
      const double sign = it->second->a == c.a ? 1.0 : -1.0;  // tangential force on the first named
      worst = std::max({worst, std::fabs(c.normal_force - it->second->normal_force) / force_max,
                        norm(c.tangential - sign * it->second->tangential) / force_max});
    }
    EXPECT_LT(worst, kFrames) << "frame " << f;
    std::printf("frame %lld (t = %.4f s): positions %.1e, velocities %.1e, spins %.1e, contact forces %.1e\n",
                static_cast<long long>(f), fa.time, d.position, d.velocity, d.spin, worst);
  }
  EXPECT_TRUE(reordered) << "the run never re-sorted";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace drumdem::test
