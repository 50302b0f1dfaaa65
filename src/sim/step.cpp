#include "sim/step.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "boundary/drum.hpp"
#include "boundary/plane_wall.hpp"
#include "boundary/wall_layer.hpp"
#include "contact/pair_driver.hpp"
#include "core/threads.hpp"
#include "core/error.hpp"
#include "core/periodic.hpp"
#include "neighbor/resort.hpp"
#include "neighbor/verlet.hpp"
#include "sim/diagnosis.hpp"
#include "sim/drum_slots.hpp"

namespace drumdem {
namespace {

// Particles per block of the per-particle pass (gather, walls, motion): the
// block's arrays stay in L1/L2 from one sub-phase to the next.
constexpr int64_t kBlock = 256;
// Work of a particle in the pair loop, in list slots: its own slots plus this
// much for the particle itself (its loads, sums and the per-particle pass).
constexpr int64_t kParticleWeight = 2;

// Thread t's particles [first, last): contiguous ranges of whole force
// blocks (state/pair_list.hpp) of about equal work (slots + kParticleWeight
// per particle). Both loops of the step use the same ranges, so a thread
// owns the sums of its blocks and mostly reads the pair forces it wrote
// itself, and a slot's history stays with one core from step to step. The
// sums do not depend on the split.
struct ParticleRange {
  int64_t first, last;
};
ParticleRange thread_range(const PairList& L, int64_t n, int t, int nt) {
  const int64_t block = L.force_block, blocks = (n + block - 1) / block;
  const auto work = [&](int64_t b) {
    const int64_t i = std::min(n, b * block);
    return L.start[i] + kParticleWeight * i;
  };
  const auto boundary = [&](int k) {
    if (k == 0) return int64_t{0};
    if (k == nt) return n;
    const int64_t target = work(blocks) * k / nt;
    int64_t lo = 0, hi = blocks;  // first block b with work(b) >= target
    while (lo < hi) {
      const int64_t mid = (lo + hi) / 2;
      if (work(mid) < target)
        lo = mid + 1;
      else
        hi = mid;
    }
    return std::min(n, lo * block);
  };
  return {boundary(t), boundary(t + 1)};
}
// A fresh state at least this large is reordered along the cell grid by
// prepare(): below it the arrays fit in cache and the order is kept.
constexpr size_t kSortThreshold = 1024;

// The load wall bead i passes to the drum (boundary/wall_layer.hpp): minus
// the forces its contacts put on the bed particles, and about the axis minus
// their torques (the moments about their own centres included), so that the
// drum's load balances the bed's momentum and angular momentum exactly.
DrumLoad wall_bead_load(const Drum& d, const Particles& p, const PairList& L, int64_t i) {
  DrumLoad load;
  const auto on_partner = [&](int64_t j, Vec3 force, double moment_z) {
    const double dx = p.x[j] - d.centre_x, dy = p.y[j] - d.centre_y;
    load.fx -= force.x;
    load.fy -= force.y;
    load.fz -= force.z;
    load.axial_torque -= dx * force.y - dy * force.x + moment_z;
  };
  for (int64_t sl = L.start[i]; sl < L.start[i + 1]; ++sl) {  // i first: the partner gets -force
    const PairOutput o = L.output_of(i, sl);                  // zero for a pair apart
    const int64_t j = L.partner[sl];
    on_partner(j, -1.0 * o.force, p.radius[j] * o.moment.z - o.rolling.z);
  }
  for (int64_t q = L.reverse_start[i]; q < L.reverse_start[i + 1]; ++q) {
    const int64_t sl = L.reverse_slot[q];
    if (!L.open(sl)) continue;
    const PairOutput o = L.between_at(q);
    const auto it = std::upper_bound(L.start.begin(), L.start.end(), sl);  // the slot's owner
    const int64_t j = it - L.start.begin() - 1;
    on_partner(j, o.force, p.radius[j] * o.moment.z + o.rolling.z);
  }
  return load;
}

// The wall beads moved to the drum's new angle, at the speed of the next
// step; returns the largest squared move since the list was built.
double move_wall_layer(const Model& model, State& s) {
  Particles& p = s.particles;
  const PairList& L = s.pairs;
  const Drum& d = *model.drum;
  const double c = std::cos(s.drum_angle), sn = std::sin(s.drum_angle), omega = drum_speed_at(model, d, s.time);
  double move2 = 0.0;
  for (size_t i = 0; i < p.size(); ++i)
    if (p.fixed(i)) {  // placed and measured in one pass
      place_wall_bead(d, p, i, c, sn, omega);
      const double mx = p.x[i] - L.x0[i], my = p.y[i] - L.y0[i], mz = p.z[i] - L.z0[i];
      move2 = std::max(move2, mx * mx + my * my + mz * mz);
    }
  return move2;
}

// The wall and drum flags from their histories (after a restore or a resize).
void derive_wall_active(State& s) {
  s.wall_active.resize(s.wall_history.size());
  for (size_t k = 0; k < s.wall_history.size(); ++k) s.wall_active[k] = s.wall_history[k].max_overlap != 0.0;
  s.drum_active.resize(s.drum_history.size());
  for (size_t k = 0; k < s.drum_history.size(); ++k)
    s.drum_active[k] = s.drum_history[k].normal_force != 0.0 || s.drum_history[k].max_overlap != 0.0;
}

// The open contacts of a state from elsewhere (adopt), each made what its
// pair's laws keep now (contact/law_registry.hpp: carried_history).
void carry_histories(const Model& model, State& s) {
  const Particles& p = s.particles;
  PairList& L = s.pairs;
  const size_t n = p.size();
  const auto open = [](const ContactHistory& h) { return h.max_overlap != 0.0 || h.normal_force != 0.0; };
  for (size_t i = 0; i < n; ++i)
    for (int64_t sl = L.start[i]; sl < L.start[i + 1]; ++sl)
      if (L.open(sl)) carried_history(model.pair(p.material[i], p.material[L.partner[sl]]), L.history_of(sl));
  for (size_t w = 0; w < model.walls.size(); ++w)
    for (size_t i = 0; i < n; ++i)
      if (open(s.wall_history[w * n + i]))
        carried_history(model.pair(p.material[i], model.walls[w].material), s.wall_history[w * n + i]);
  if (!model.drum) return;
  for (size_t i = 0; i < n && i < s.drum_slot.size(); ++i) {
    if (s.drum_slot[i] < 0) continue;
    for (int k = 0; k < drum_contact_count; ++k) {
      ContactHistory& h = s.drum_history[drum_contact_count * static_cast<size_t>(s.drum_slot[i]) + k];
      if (open(h))
        carried_history(model.pair(p.material[i], k == drum_wall ? model.drum->material : model.drum->cap_material), h);
    }
  }
}

// What every step of one advance() call reads: the model's constants and the
// state's arrays, fixed for the call.
struct StepScene {
  const Model& model;
  State& s;
  Particles& p;
  PairList& L;
  int64_t n;
  double dt;  // s
  PeriodicImage image;
  Vec3 gravity;  // m/s^2
  bool planar;   // 2D: z, omega_x and omega_y held at zero
  size_t n_walls;
  const Drum* drum;  // null without a drum
  int64_t drum_slot_count;
  double drum_reach;   // m: a centre beyond it has left the drum (outside_drum_reach)
  bool rolling;        // some pair resists rolling: without, the sums have no rolling code
  bool no_slip_lanes;  // some pair has the no-slip spring: the pair loop batches it too
  bool layer;          // the drum has a wall layer of fixed beads (boundary/wall_layer.hpp)
  double half_skin;    // skin/2, m: a larger move since the build makes the list stale
};

// The scene of an advance() call, with the state's derived arrays made to fit
// it first: the wall beads placed for this stage's drum, the list's index
// (a list restored without it) and the wall, drum and slot flags (a restored
// or resized state).
StepScene step_scene(const Model& model, State& s) {
  Particles& p = s.particles;
  PairList& L = s.pairs;
  const Drum* drum = model.drum ? &*model.drum : nullptr;
  const StepScene k{
      model,
      s,
      p,
      L,
      static_cast<int64_t>(p.size()),
      model.time_step,
      PeriodicImage(model.domain.periodic, {model.domain.length().x, model.domain.length().y, model.domain.length().z}),
      model.gravity,
      model.dimension == 2,
      model.walls.size(),
      drum,
      drum ? drum_slots(*drum) : 0,
      drum ? outside_drum_reach(*drum) : 0.0,
      has_rolling(model),
      has_lane_kernel(model, LaneKernel::no_slip),
      drum && drum->wall_layer.size() > 0,
      0.5 * model.skin};
  if (k.layer) place_wall_layer(model, s.drum_angle, s.time, p);  // the beads as this stage's drum moves them
  const int64_t block = force_block_for(model, s);
  if (L.start.size() != p.size() + 1) {
    s.pair_list_stale = true;  // never built for these particles
    L.force_block = block;
  } else if (L.history.empty() || L.reverse_start.size() != p.size() + 1 || L.between_start.size() != p.size() + 1 ||
             L.force_block != block || L.rolling != k.rolling) {
    L.force_block = block;
    L.rolling = k.rolling;
    refresh_pair_index(L, p.size());  // a list restored without its derived arrays, or other blocks
  }
  if (s.wall_active.size() != s.wall_history.size() || s.drum_active.size() != s.drum_history.size())
    derive_wall_active(s);
  if (drum && s.drum_slot.size() != p.size()) assign_drum_slots(model, s);
  if (drum && s.drum_load.size() * static_cast<size_t>(k.drum_slot_count) != s.drum_history.size())
    s.drum_load.assign(s.drum_history.size() / static_cast<size_t>(k.drum_slot_count), DrumLoad{});  // a restored state
  return k;
}

// This step's coefficients, from the state's time at its start.
struct StepCoefficients {
  double stage_time;  // s since the stage began
  double keep;        // A.34 with semi-implicit global damping: v' = keep v + dt_eff a
  double dt_eff;      // s
  double drum_speed;  // rad/s (0 without a drum)
};

StepCoefficients step_coefficients(const StepScene& k) {
  const Model& model = k.model;
  const double dt = k.dt;
  StepCoefficients c;
  c.stage_time = k.s.time - model.stage_start;
  // The global damping is on only in its window of stage time.
  const double damping = (c.stage_time >= model.global_damping_start && c.stage_time < model.global_damping_end)
                             ? model.global_damping
                             : 0.0;
  c.keep = (1.0 / dt - 0.5 * damping) / (1.0 / dt + 0.5 * damping);
  c.dt_eff = 1.0 / (1.0 / dt + 0.5 * damping);
  c.drum_speed = k.drum ? drum_speed_at(model, *k.drum, k.s.time) : 0.0;
  return c;
}

// Rebuild: once a particle has moved more than skin/2 since the last build,
// the Verlet list is built again (neighbor/verlet.cpp: carrying the open
// contacts' histories) and the particles it finds near the drum get their
// drum-history slots (sim/drum_slots.hpp). Between builds the list holds
// every pair that can touch, and only particles with a slot can reach the drum.
void rebuild_if_stale(const Model& model, State& s) {
  if (!s.pair_list_stale) return;
  build_pair_list(model, s.particles, s.pairs);
  if (model.drum) assign_drum_slots(model, s);
}

// The pair loop's path: whether it finds the slots that touch ahead of
// their laws and whether it then fetches their partners' values ahead too.
// The model's choice, else look_ahead_pays and partners_out_of_cache for the
// list as built, decided once a build (a granulating run advances one step
// at a time).
struct PairLoopPath {
  bool look_ahead, fetch_partners;
};
PairLoopPath pair_loop_path(const Model& model, PairList& L) {
  if (L.path_build != L.builds) {
    L.look_ahead = look_ahead_pays(L);
    L.fetch_partners = L.look_ahead && partners_out_of_cache(L);
    L.path_build = L.builds;
  }
  switch (model.pair_path) {
    case Model::PairPath::look_ahead:
      return {true, false};
    case Model::PairPath::look_ahead_fetching:
      return {true, true};
    case Model::PairPath::direct:
      return {false, false};
    case Model::PairPath::automatic:
      break;
  }
  return {L.look_ahead, L.fetch_partners};
}

// f<Rolling, NoSlipLanes>() for the scene's pair loop: with rolling code
// only where some pair resists rolling, the no-slip spring in lanes only
// where some pair has it.
template <class F>
void with_pair_path(const StepScene& k, F&& f) {
  if (k.rolling)
    k.no_slip_lanes ? f.template operator()<true, true>() : f.template operator()<true, false>();
  else
    k.no_slip_lanes ? f.template operator()<false, true>() : f.template operator()<false, false>();
}

// Pair forces (every thread of the region): the thread's particles block by
// block, each open contact's force into its store entry and each particle's
// sum over its own slots into its accumulators (contact/pair_driver.hpp);
// the pairs that start touching wait for their entries (one thread gives
// them all, in slot order, once every thread is done), then each thread
// evaluates its own. No entry is written by two threads: no atomics.
void pair_forces(const StepScene& k, ParticleRange range, int64_t& deep, PairLoopPath path) {
  PairLoop loop{k.model, k.image, k.dt, k.p, k.L, k.layer, deep, omp_get_thread_num(), 0, {}, {}, {}};
  loop.fetch_partners = path.fetch_partners;
  std::vector<PairList::Pending>& opened = k.L.pending[omp_get_thread_num()];
  opened.clear();
  with_pair_path(k, [&]<bool Rolling, bool NoSlipLanes>() {
    pair_contacts<Rolling, NoSlipLanes>(loop, range.first, range.last, opened, path.look_ahead);
  });
#pragma omp barrier
#pragma omp single
  k.L.open_pending(omp_get_num_threads());
  if (opened.empty()) return;
  with_pair_path(k,
                 [&]<bool Rolling, bool NoSlipLanes>() { opened_pair_contacts<Rolling, NoSlipLanes>(loop, opened); });
}

// Gather, particles [lo, hi): the contacts where i is the partner and the
// owner lies in an earlier force block (through the reverse index), added in
// slot order to the sums of its block's contacts (add_to_partner,
// contact/pair_driver.hpp), so the total does not depend on which thread
// wrote which entry (bit-identical for any thread count).
template <bool Rolling>
void gather(const StepScene& k, int64_t lo, int64_t hi) {
  Particles& p = k.p;
  const PairList& L = k.L;
  for (int64_t i = lo; i < hi; ++i) {
    const int64_t q0 = L.reverse_start[i], q1 = L.reverse_start[i + 1];
    if (q0 == q1) continue;
    Vec3 f = p.force(i), t = p.torque(i);
    const double r = p.radius[i];
    for (int64_t q = q0; q < q1; ++q) {  // zero while apart
      const PairOutput o{L.between_output[q].force, L.between_output[q].moment,
                         Rolling ? L.between_rolling[q] : Vec3{}};
      add_to_partner<Rolling>(f, t, r, o);
    }
    p.set_force_torque(i, f, t);
  }
}

// Boundaries, the wall layer's part (all threads, after the pair forces):
// each wall bead's load on the drum from its pair contacts, read before any
// particle moves (the for's barrier keeps the moves after it).
void wall_layer_loads(const StepScene& k) {
#pragma omp for schedule(static)
  for (int64_t i = 0; i < k.n; ++i)
    if (k.p.fixed(i)) k.s.drum_load[k.s.drum_slot[i]] = wall_bead_load(*k.drum, k.p, k.L, i);  // a bead has a slot
}

// Boundaries, particles [lo, hi): plane walls and the drum (wall, caps,
// facets, lifters: boundary/drum.hpp) through the pair kernels, added to
// the gathered force and torque; a particle without a drum slot is not near
// the drum. `deep` gets a particle whose centre went behind a plane wall.
void boundaries(const StepScene& k, const StepCoefficients& c, int64_t lo, int64_t hi, int64_t& deep) {
  if (k.n_walls == 0 && !k.drum) return;
  const Model& model = k.model;
  State& s = k.s;
  Particles& p = k.p;
  for (int64_t i = lo; i < hi; ++i) {
    if (k.layer && p.fixed(i)) continue;                   // part of the drum: its load is set by wall_layer_loads
    const bool near_drum = k.drum && s.drum_slot[i] >= 0;  // sim/drum_slots.hpp
    // Nothing to add: the sums stay as they are (adding zeros to them would
    // change no bit, as a sum that starts at +0 is never -0).
    if (k.n_walls == 0 && !near_drum) continue;
    Vec3 f, m;
    if (k.n_walls > 0 && !plane_wall_contacts(model, p, i, s.time, s.wall_history.data(), s.wall_active.data(), f, m))
      deep = std::min(deep, i);
    if (near_drum) {
      const size_t h = k.drum_slot_count * static_cast<size_t>(s.drum_slot[i]);
      drum_contacts(model, *k.drum, c.drum_speed, s.drum_angle, p, i, k.dt, &s.drum_history[h], &s.drum_active[h], f, m,
                    s.drum_load[s.drum_slot[i]]);
    }
    p.add_force_torque(i, f, m);
  }
}

// Particle i's update, or that of particles [i, i + kLanes) for D = Lanes:
// the same operations in the same order either way, so the same bits. It
// returns where the update went bad; max_move2 gets the squared moves.
template <class D>
[[gnu::always_inline]] inline auto integrate_at(const StepScene& k, const StepCoefficients& c, int64_t i,
                                                D& max_move2) {
  Particles& p = k.p;
  const PairList& L = k.L;
  const Vec3 g = k.gravity;
  const double dt = k.dt, keep = c.keep, dt_eff = c.dt_eff;
  const D im = load_lanes<D>(&p.inv_mass[i]), ii = load_lanes<D>(&p.inv_inertia[i]);
  D vx = keep * load_lanes<D>(&p.vx[i]) + dt_eff * (load_lanes<D>(&p.fx[i]) * im + g.x);
  D vy = keep * load_lanes<D>(&p.vy[i]) + dt_eff * (load_lanes<D>(&p.fy[i]) * im + g.y);
  D vz = keep * load_lanes<D>(&p.vz[i]) + dt_eff * (load_lanes<D>(&p.fz[i]) * im + g.z);
  D wx = keep * load_lanes<D>(&p.wx[i]) + dt_eff * load_lanes<D>(&p.tx[i]) * ii;
  D wy = keep * load_lanes<D>(&p.wy[i]) + dt_eff * load_lanes<D>(&p.ty[i]) * ii;
  D wz = keep * load_lanes<D>(&p.wz[i]) + dt_eff * load_lanes<D>(&p.tz[i]) * ii;
  if (k.planar) {
    vz = D{};
    wx = D{};
    wy = D{};
  }
  store_lanes(&p.vx[i], vx);
  store_lanes(&p.vy[i], vy);
  store_lanes(&p.vz[i], vz);
  store_lanes(&p.wx[i], wx);
  store_lanes(&p.wy[i], wy);
  store_lanes(&p.wz[i], wz);
  const D x = load_lanes<D>(&p.x[i]) + vx * dt, y = load_lanes<D>(&p.y[i]) + vy * dt,
          z = load_lanes<D>(&p.z[i]) + vz * dt;
  store_lanes(&p.x[i], x);
  store_lanes(&p.y[i], y);
  store_lanes(&p.z[i], z);
  const D step2 = (vx * vx + vy * vy + vz * vz) * dt * dt;
  const D mx = x - load_lanes<D>(&L.x0[i]), my = y - load_lanes<D>(&L.y0[i]), mz = z - load_lanes<D>(&L.z0[i]);
  const D move2 = mx * mx + my * my + mz * mz;
  const D r = load_lanes<D>(&p.radius[i]);
  auto bad = lane_not(move2 < 1e300) | lane_not(lane_finite(wx + wy + wz)) | (step2 > r * r);
  if (k.drum) bad = bad | outside_drum(*k.drum, k.drum_reach, x, y, z);
  max_move2 = select(max_move2 < move2, move2, max_move2);  // std::max(max_move2, move2)
  return bad;
}

// Integrate, particles [lo, hi): the semi-implicit update (A.34, A.36-A.38)
// v' = keep v + dt_eff (F/m + g), omega' = keep omega + dt_eff T/I, then
// x' = x + v' dt; in 2D z, omega_x and omega_y stay zero. A wall bead is
// moved with the drum after the step (advance_clock). `max_move2` gets the
// largest squared move since the list was built (the staleness test);
// `bad` a particle whose update is not finite, jumps more than its radius
// in one step or leaves the drum (reported by check_step). kLanes particles
// at a time where no wall bead can be among them, then one at a time.
void integrate(const StepScene& k, const StepCoefficients& c, int64_t lo, int64_t hi, int64_t& bad, double& max_move2) {
  int64_t i = lo;
  if (!k.layer) {
    Lanes moves = lanes_of<Lanes>(max_move2);
    for (; i + kLanes <= hi; i += kLanes) {
      const LaneMask went_bad = integrate_at<Lanes>(k, c, i, moves);
      if (any_of(went_bad)) [[unlikely]] {
        for (int l = 0; l < kLanes; ++l)
          if (went_bad[l]) bad = std::min(bad, i + l);
      }
    }
    for (int l = 0; l < kLanes; ++l) max_move2 = std::max(max_move2, moves[l]);
  }
  for (; i < hi; ++i) {
    if (k.layer && k.p.inv_mass[i] == 0.0) continue;  // a wall bead: moved with the drum after the step
    if (integrate_at<double>(k, c, i, max_move2)) bad = std::min(bad, i);
  }
}

// Integrate, the step's end (one thread): the drum turns (its speed
// schedule integrated over the step), the clock moves on, the wall beads
// follow the drum, and the list is stale once anything moved more than
// skin/2 since its build (the next step's rebuild).
void advance_clock(const StepScene& k, const StepCoefficients& c, double max_move2) {
  State& s = k.s;
  if (k.drum) s.drum_angle += drum_angle_increment(k.drum->speed, c.stage_time, c.stage_time + k.dt);
  s.time += k.dt;
  if (k.layer) max_move2 = std::max(max_move2, move_wall_layer(k.model, s));
  ++s.step;
  // Measured from the float build positions: their rounding off the limit.
  const double limit = k.half_skin - s.pairs.reference_error;
  s.pair_list_stale = limit <= 0.0 || max_move2 > limit * limit;
}

// Check: stop before anything is written if a particle's update went bad
// (non-finite, a jump beyond its radius, out of the drum) or a contact
// overlaps beyond the smaller radius; name the particle and the likely cause
// (sim/diagnosis.cpp), from its velocity before this step (A.34 undone).
void check_step(const StepScene& k, const StepCoefficients& c, int64_t bad, int64_t deep) {
  const int64_t n = k.n;
  if (bad == n && deep == n) return;
  const Particles& p = k.p;
  const int64_t i = bad < n ? bad : deep;
  const Vec3 v0 = (1.0 / c.keep) * (p.velocity(i) - c.dt_eff * (p.inv_mass[i] * p.force(i) + k.gravity));
  const bool escaped = bad < n && k.drum && is_finite(p.position(i)) && outside_drum(*k.drum, p.x[i], p.y[i], p.z[i]);
  report_fault(k.model, k.s, i, bad < n ? (escaped ? Fault::escaped : Fault::jump) : Fault::deep_overlap, v0);
}

}  // namespace

int64_t force_block_for(const Model& model, const State& s) {
  // Blocks of one particle where every force must stay readable: the wall
  // layer's loads on the drum and granulation's bonds read each contact's
  // output and look its pairs up through the reverse index.
  const bool layer = model.drum && model.drum->wall_layer.size() > 0;
  if (layer || !model.sprays.empty() || !s.bonds.empty()) return 1;
  return force_block_size(static_cast<int64_t>(s.particles.size()));
}

void prepare(const Model& model, State& s) {
  Particles& p = s.particles;
  for (size_t i = 0; i < p.size(); ++i) {
    if (!is_finite(p.position(i)) || !is_finite(p.velocity(i)) || !is_finite(p.spin(i)))
      throw Error(fmt::format("particle {}: non-finite position, velocity or spin", p.id[i]));
    if (!(p.radius[i] > 0.0)) throw Error(fmt::format("particle {}: radius must be > 0", p.id[i]));
  }
  // A fresh state (no list built yet) is put in cell order for cache use;
  // particles.id keeps each particle's number.
  if (s.pairs.start.empty() && p.size() >= kSortThreshold) sort_particles_by_cell(model, p);
  place_wall_layer(model, s.drum_angle, s.time, p);
  s.wall_history.assign(model.walls.size() * p.size(), ContactHistory{});
  s.wall_active.assign(s.wall_history.size(), 0);
  s.drum_slot.clear();
  s.drum_history.clear();
  s.drum_active.clear();
  s.pairs.force_block = force_block_for(model, s);
  build_pair_list(model, p, s.pairs);
  assign_drum_slots(model, s);
  s.pair_list_stale = false;
}

void adopt(const Model& model, State& s) {
  const size_t n = s.particles.size();
  place_wall_layer(model, s.drum_angle, s.time, s.particles);
  if (s.wall_history.size() != model.walls.size() * n) s.wall_history.assign(model.walls.size() * n, ContactHistory{});
  if (!model.drum || (s.drum_slot.size() != n && s.drum_history.size() != size_t(drum_slots(*model.drum)) * n)) {
    s.drum_slot.clear();  // none, or not this state's: fresh drum contacts
    s.drum_history.clear();
  }
  derive_wall_active(s);
  s.pairs.force_block = force_block_for(model, s);
  build_pair_list(model, s.particles, s.pairs);  // carries the pair history
  assign_drum_slots(model, s);                   // carries the drum history
  s.pair_list_stale = false;
  carry_histories(model, s);
}

// One step is: rebuild (if stale) -> pair forces -> gather -> boundaries ->
// integrate -> check. The pair forces and the per-particle pass (gather,
// boundaries, integrate, block by block: each touches only particle i's
// values, so a block runs all three without waiting and its arrays stay in
// L1/L2) run in one OpenMP region, each thread on the same range of
// particles in both (thread_range).
void advance(const Model& model, State& s, int64_t steps) {
  const StepScene k = step_scene(model, s);
  const int64_t n = k.n;
  const int threads = threads_for(n);
  if (s.pairs.pending.size() < static_cast<size_t>(threads)) s.pairs.pending.resize(threads);
  if (s.pairs.closed.size() < static_cast<size_t>(threads)) s.pairs.closed.resize(threads);
  for (int64_t step = 0; step < steps; ++step) {
    const StepCoefficients c = step_coefficients(k);
    const double t0 = omp_get_wtime();
    rebuild_if_stale(model, s);
    const PairLoopPath path = pair_loop_path(model, s.pairs);
    const double t1 = omp_get_wtime();
    s.timing.neighbours += t1 - t0;
    double max_move2 = 0.0;
    int64_t bad = n;   // first particle whose update is not finite, jumps too far or leaves the drum
    int64_t deep = n;  // first particle with a contact overlapping beyond its radius

    double t_pairs_done = t1, t_gather = 0.0, t_walls = 0.0;

#pragma omp parallel num_threads(threads) reduction(max : max_move2) reduction(min : bad, deep)
    {
      const ParticleRange range = thread_range(k.L, n, omp_get_thread_num(), omp_get_num_threads());
      pair_forces(k, range, deep, path);
#pragma omp barrier
      if (k.layer) wall_layer_loads(k);
#pragma omp master
      t_pairs_done = omp_get_wtime();
      double my_gather = 0.0, my_walls = 0.0;
      for (int64_t lo = range.first; lo < range.last; lo += kBlock) {
        const int64_t hi = std::min(range.last, lo + kBlock);
        const double ta = omp_get_wtime();
        if (k.rolling)
          gather<true>(k, lo, hi);
        else
          gather<false>(k, lo, hi);
        const double tb = omp_get_wtime();
        boundaries(k, c, lo, hi, deep);
        my_gather += tb - ta;
        my_walls += omp_get_wtime() - tb;
        integrate(k, c, lo, hi, bad, max_move2);
      }
#pragma omp master
      {
        t_gather = my_gather;  // the master thread's share stands for the phase
        t_walls = my_walls;
      }
    }
    const double t2 = omp_get_wtime();
    // Phases: the pair loop (wall-clock to its barrier) plus the gather are
    // contacts; walls and the rest of the per-particle pass as the master
    // thread saw them, so the four add up to the step.
    s.timing.contacts += (t_pairs_done - t1) + t_gather;
    s.timing.walls += t_walls;
    s.timing.integration += (t2 - t_pairs_done) - t_gather - t_walls;
    advance_clock(k, c, max_move2);
    check_step(k, c, bad, deep);
    resort_if_due(model, s);  // a stale list: renumber in cell order before every sort_interval-th build
  }
}

double kinetic_energy(const State& s) {
  const Particles& p = s.particles;
  double e = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.fixed(i)) continue;  // a wall bead: the drum's
    e += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
    e += 0.5 * p.inertia(i) * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
  }
  return e;
}

}  // namespace drumdem
