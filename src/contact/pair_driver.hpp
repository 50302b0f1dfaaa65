// The pair driver: every listed pair of a thread's particles through its
// contact laws (thesis A.3), the Mindlin-Deresiewicz and no-slip contacts
// batched into vector lanes (MdBatch, contact/pair_force.hpp) and the others
// evaluated at once; each open contact's history in its entry of the pair
// list's store of open contacts (state/pair_list.hpp). Each force is added
// to the particles' sums as soon as it is known: to both when they share a
// force block, else to the owner, the partner's share left in the entry's
// output for the gather. The step (sim/step.cpp) calls it on each thread's
// range of whole blocks; the driver owns the distance test (found ahead of
// the laws where many slots are apart: separations_ahead), the contact
// frame, the batching, the dispatch on each pair's law ids
// (contact/law_registry.hpp) and the order of the sums.
//
// The order of the sums: every particle's force and torque start from zero
// with its block, then take its block's contacts in slot order (those open
// when the step began, then those opening), then (the gather) the contacts
// with earlier blocks in slot order. The lanes keep it: a batch is summed
// lane by lane, and a contact outside the lanes first sums the batch before
// it. sim/contact_forces.cpp reports the same sums.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "contact/pair_force.hpp"
#include "core/periodic.hpp"
#include "model/model.hpp"
#include "state/pair_list.hpp"
#include "state/particles.hpp"

namespace drumdem {

// What a contact adds to its owner i's sums (radius r_i): the force on i and
// the torque r_i (-n x T) plus the rolling torque; and to its partner j's:
// minus the force, r_j (-n x T) minus the rolling torque. One definition for
// the step and the reported forces, so both round alike.
template <bool Rolling>
[[gnu::always_inline]] inline void add_to_owner(Vec3& force, Vec3& torque, double radius, const PairOutput& o) {
  force += o.force;
  if constexpr (Rolling)
    torque += radius * o.moment + o.rolling;
  else
    torque += radius * o.moment;
}
template <bool Rolling>
[[gnu::always_inline]] inline void add_to_partner(Vec3& force, Vec3& torque, double radius, const PairOutput& o) {
  force -= o.force;
  if constexpr (Rolling)
    torque += radius * o.moment - o.rolling;
  else
    torque += radius * o.moment;
}

// A pair contact that closes (by thread t): its slot names the empty
// contact again (its store entry a hole, PairList::close_contact) and,
// between blocks, its output is zero (q: its place in between_output, or -1
// within a block).
inline void close_pair_contact(PairList& L, int t, int64_t sl, int64_t q) {
  L.close_contact(static_cast<size_t>(sl), t);
  if (q >= 0) L.keep_between(q, PairOutput{});
}

// A pair contact whose laws do not run in lanes, through contact_force, its
// force into `out`; false once it has closed (its history reset). Out of
// line, so that the lanes' path stays small.
[[gnu::noinline]] bool other_pair_contact(const PairParams& pp, const ContactGeometry& geo, double dt,
                                          ContactHistory& h, PairOutput& out);

// Particle i's values that the pair loop reads for each of its slots.
struct PairOwner {
  int64_t i;
  double x, y, z, radius, mass;
  bool fixed;
  Vec3 velocity, spin;
  int32_t material;
  int64_t slots_end;     // start[i + 1]
  uint32_t between_end;  // between_start[i + 1]: i's slots between blocks are numbered up to here
};
inline PairOwner pair_owner(const Particles& p, const PairList& L, int64_t i, bool layer) {
  PairOwner o;
  o.i = i;
  o.slots_end = L.start[i + 1];
  o.between_end = L.between_start[i + 1];
  o.x = p.x[i];
  o.y = p.y[i];
  o.z = p.z[i];
  o.radius = p.radius[i];
  o.mass = p.mass[i];
  o.fixed = layer && p.fixed(i);
  o.velocity = p.velocity(i);
  o.spin = p.spin(i);
  o.material = p.material[i];
  return o;
}

// What the pair loop shares between its slots.
struct PairLoop {
  const Model& model;
  const PeriodicImage& image;
  double dt;
  Particles& p;
  PairList& L;
  bool layer;             // the drum has a wall layer (boundary/wall_layer.hpp)
  int64_t& deep;          // smallest i of a contact overlapping beyond the smaller radius
  int thread;             // this thread's number (its list of closed contacts)
  int64_t block_end = 0;  // first particle after the current owner's force block
  MdBatch batch;
  // Per lane of the batch: the pair, and whether the partner shares the
  // owner's block; if not, the place its force is kept for the partner
  // (between_output). Each lane's force is first in `local`.
  struct Ends {
    int32_t i, j;
    bool local;
    int64_t between;
  };
  Ends ends[kLanes];
  PairOutput local[kLanes];
  // The slots of [.., ahead_end) that touch or hold an open contact,
  // kept[cursor .. kept_count), with their separations, computed ahead of
  // their laws (separations_ahead).
  static constexpr int kAhead = 64;
  int64_t ahead_end = 0;
  int cursor = 0, kept_count = 0;
  int64_t kept[kAhead] = {};
  double sep_x[kAhead] = {}, sep_y[kAhead] = {}, sep_z[kAhead] = {}, sep_d2[kAhead] = {};
  double sep_d[kAhead] = {}, sep_inv_d[kAhead] = {};
  bool fetch_partners = false;  // looking ahead, fetch the partners' values too (partners_out_of_cache)
  // The model's pair table and its side, read once (Model::pair would find
  // the side from the materials' vector for every slot).
  const PairParams* pairs = model.pair_params.data();
  size_t materials = model.materials.size();
  const PairParams& pair(int32_t material_a, int32_t material_b) const {
    return pairs[static_cast<size_t>(material_a) * materials + static_cast<size_t>(material_b)];
  }
};

// The separation of a slot's pair, j - i folded to the nearest image, and
// its square.
struct Separation {
  double dx, dy, dz, d2, d, inv_d;  // and d = |j - i|, 1/d
};
// Folds: bit a set where axis a may be periodic. On an open axis fold() is
// d - 0 x 0, the identity but for the sign of a zero difference (-0 turns
// +0), which squares away and adds nothing: leaving it out changes no
// output bit.
template <bool Distance = true, int Folds = 7>
[[gnu::always_inline]] inline Separation separation(const PeriodicImage& image, const Particles& p, double x, double y,
                                                    double z, int32_t j) {
  Separation s{};
  s.dx = p.x[j] - x;
  s.dy = p.y[j] - y;
  s.dz = p.z[j] - z;
  if constexpr ((Folds & 1) != 0) s.dx = image.fold(0, s.dx);
  if constexpr ((Folds & 2) != 0) s.dy = image.fold(1, s.dy);
  if constexpr ((Folds & 4) != 0) s.dz = image.fold(2, s.dz);
  s.d2 = s.dx * s.dx + s.dy * s.dy + s.dz * s.dz;
  if constexpr (Distance) {
    s.d = std::sqrt(s.d2);
    s.inv_d = 1.0 / s.d;
  }
  return s;
}

// A slot's store entry, named through contact[], is an address the
// processor's prefetchers cannot guess: where the pair loop looks ahead
// (separations_ahead) it asks for the entry of the slot kEntryAhead on (the
// list's last at most) as it passes each slot, both of the entry's cache
// lines, so that the entry is in cache when the laws read and write it
// (docs/performance.md, "Store entries fetched ahead"; the 2D beds' direct
// path gained nothing from it).
inline constexpr int64_t kEntryAhead = 64;
// The slot kEntryAhead on from slot sl, the list's last at most.
[[gnu::always_inline]] inline int64_t slot_ahead(const PairList& L, int64_t sl) {
  const int64_t last = static_cast<int64_t>(L.contact.size()) - 1;  // sl is a slot: the list has one
  return std::min(sl + kEntryAhead, last);
}
[[gnu::always_inline]] inline void fetch_entry_ahead(const PairList& L, int64_t ahead) {
  const char* entry = reinterpret_cast<const char*>(&L.history[L.contact[ahead]]);
  __builtin_prefetch(entry);
  __builtin_prefetch(entry + 64);
}

// Where a list's pairs reach far in memory (partners_out_of_cache), the
// pair loop also asks, as it passes each slot, for the values of the
// partner of the slot kEntryAhead on that its laws read: position and
// radius (the distance test), velocity, spin, mass and material (the
// contact frame and the pair's laws). The owner's, read in order, the
// prefetchers find themselves.
[[gnu::always_inline]] inline void fetch_partner_ahead(const PairList& L, const Particles& p, int64_t ahead) {
  const int32_t j = L.partner[ahead];
  for (const double* v : {&p.x[j], &p.y[j], &p.z[j], &p.radius[j], &p.vx[j], &p.vy[j], &p.vz[j], &p.wx[j], &p.wy[j],
                          &p.wz[j], &p.mass[j]})
    __builtin_prefetch(v);
  __builtin_prefetch(&p.material[j]);
}

// Whether the partners' values are out of cache when their slots come:
// where an owner's farthest partner lies, on average, more than
// kPartnerReachInCache particles on. A particle's values are read as a
// partner about that many owners before they are read as an owner's, and
// the step touches some 500 B a particle between the two, so beyond a few
// thousand particles they have left L2: a long drum, numbered cross-section
// by cross-section, reaches 8,675 particles at 10^6 spheres, its slice of
// 5x10^4 386. In cache the fetches only cost (3 % on the slice;
// docs/performance.md, "Partners fetched ahead"). Cut into strips
// (neighbor/verlet.hpp, cell_order), the long drum still reaches 8,500 on
// average, from the strips' sides: the fetches still pay there (without
// them 11.0-11.3 M particle-steps/s against 12.4-12.6 M).
inline constexpr int64_t kPartnerReachInCache = 2048;
inline int64_t mean_partner_reach(const PairList& L) {
  const auto n = static_cast<int64_t>(L.start.size()) - 1;
  int64_t owners = 0, reach = 0;
  for (int64_t i = 0; i < n; ++i) {
    if (L.start[i + 1] == L.start[i]) continue;
    ++owners;
    reach += L.partner[L.start[i + 1] - 1] - i;  // partners are sorted: the last is the farthest
  }
  return owners > 0 ? reach / owners : 0;
}
inline bool partners_out_of_cache(const PairList& L) { return mean_partner_reach(L) > kPartnerReachInCache; }

// The slots of [sl, end) (owner i's first, then the next owners') that
// the laws must see, those that touch or hold an open contact, with their
// separations, in one short loop without branches ahead of the laws: a
// slot's own chain (its partner's position, the distance test, then the
// laws) is too long for the processor to overlap one slot's with the
// next's, and a third of the slots are apart, a branch it cannot predict.
// The same operations as separation(), so the same bits.
// FetchPartners: loop.fetch_partners, a loop of its own (a test inside
// cost the slice 2.5 %).
// Folds: the box's periodic axes (separation()), for the common boxes.
template <bool FetchPartners, int Folds>
[[gnu::always_inline]] inline int kept_separations(PairLoop& loop, int64_t i, int64_t sl, int64_t end) {
  const PairList& L = loop.L;
  const Particles& p = loop.p;
  int k = 0;
  for (; sl < end; ++sl) {
    // The owner moves on without a branch; a loop only past owners
    // without slots.
    i += static_cast<int64_t>(L.start[i + 1] <= sl);
    while (L.start[i + 1] <= sl) ++i;
    const int32_t j = L.partner[sl];
    const int64_t ahead = slot_ahead(L, sl);
    fetch_entry_ahead(L, ahead);
    if constexpr (FetchPartners) fetch_partner_ahead(L, p, ahead);
    const Separation s = separation<false, Folds>(loop.image, p, p.x[i], p.y[i], p.z[i], j);
    const double rsum = p.radius[i] + p.radius[j];
    loop.kept[k] = sl;
    loop.sep_x[k] = s.dx;
    loop.sep_y[k] = s.dy;
    loop.sep_z[k] = s.dz;
    loop.sep_d2[k] = s.d2;
    k += static_cast<int>((s.d2 < rsum * rsum) | (L.contact[sl] != 0));
  }
  return k;
}
inline void separations_ahead(PairLoop& loop, int64_t i, int64_t sl, int64_t end) {
  loop.ahead_end = end;
  // The loop without the folds of open axes, for a box periodic along z
  // only (a drum's slice or a long drum) or along none.
  const auto kept = [&]<bool FetchPartners>() {
    switch (loop.image.folds()) {
      case 0: return kept_separations<FetchPartners, 0>(loop, i, sl, end);
      case 4: return kept_separations<FetchPartners, 4>(loop, i, sl, end);
      default: return kept_separations<FetchPartners, 7>(loop, i, sl, end);
    }
  };
  const int k = loop.fetch_partners ? kept.template operator()<true>() : kept.template operator()<false>();
  // The kept slots' distances in a loop of their own, which the compiler
  // evaluates kLanes at a time.
  for (int q = 0; q < k; ++q) {
    loop.sep_d[q] = std::sqrt(loop.sep_d2[q]);
    loop.sep_inv_d[q] = 1.0 / loop.sep_d[q];
  }
  loop.cursor = 0;
  loop.kept_count = k;
}

// The contact of pair (i, j) with force o, into the particles' sums: the
// owner's, and the partner's when it shares the block (add_to_owner,
// add_to_partner).
template <bool Rolling>
[[gnu::always_inline]] inline void sum_pair_contact(Particles& p, int32_t i, int32_t j, bool local,
                                                    const PairOutput& o) {
  Vec3 f = p.force(i), t = p.torque(i);
  add_to_owner<Rolling>(f, t, p.radius[i], o);
  p.set_force_torque(i, f, t);
  if (!local) return;
  f = p.force(j);
  t = p.torque(j);
  add_to_partner<Rolling>(f, t, p.radius[j], o);
  p.set_force_torque(j, f, t);
}

// Lane k's contact, force o, into the sums (and kept for its partner in a
// later block).
template <bool Rolling>
[[gnu::always_inline]] inline void sum_lane(PairLoop& loop, int k, const PairOutput& o) {
  const PairLoop::Ends& e = loop.ends[k];
  sum_pair_contact<Rolling>(loop.p, e.i, e.j, e.local, o);
  if (!e.local) loop.L.keep_between(e.between, o);
}

// The batch's first `count` lanes into the sums, lane by lane (slot order).
template <bool Rolling>
[[gnu::always_inline]] inline void sum_batch(PairLoop& loop, int count) {
  for (int k = 0; k < count; ++k) sum_lane<Rolling>(loop, k, loop.local[k]);
}

// The contacts left in the batch, one lane at a time (the same bits), then
// their sums.
template <bool Rolling>
void finish_batch(PairLoop& loop) {
  for (int k = 0; k < loop.batch.count; ++k) {
    md_contact_lane(loop.batch, k, loop.dt);
    if constexpr (Rolling) rolling_contact_lane(loop.batch, k, loop.dt);
  }
  sum_batch<Rolling>(loop, loop.batch.count);
  loop.batch.count = 0;
  loop.batch.rolling_lanes = 0;  // as rolling_contact_batch leaves a batch
  loop.batch.roll[MdBatch::rolling_law] = Lanes{};
}

// Slot sl = (i, j) of owner o. A slot whose contact is open (touching, or
// held beyond touching by an adhesive law) has its history in its store
// entry and its force summed into both particles (sum_pair_contact; a
// partner in a later block through between_output); one apart and not
// open is skipped after the distance test (its contact closes once, when
// it separates). A pair that touches while its
// slot names no contact joins `pending` (given: the first pass), and is
// evaluated once open_pending has given it an entry. The laws are
// dispatched on the pair's ids (contact/law_registry.hpp); those that run
// in lanes (Mindlin-Deresiewicz, the no-slip spring) are queued and
// evaluated kLanes at a time (contact/pair_force.hpp), the others at once.
// Rolling: some pair of the model resists rolling (without, the loop has no
// rolling code at all). NoSlipLanes: some pair has the no-slip spring, whose
// contacts then run in lanes too; without, the loop has no code that checks
// a batch's kernel (that check alone made the 2D step 12 % slower).
// sep: the pair's separation (separation(), or separations_ahead()).
template <bool Rolling, bool NoSlipLanes>
[[gnu::always_inline]] inline void pair_slot(PairLoop& loop, const PairOwner& o, int64_t sl, const Separation& sep,
                                             std::vector<PairList::Pending>* pending) {
  Particles& p = loop.p;
  PairList& L = loop.L;
  const int32_t j = L.partner[sl];
  const double dx = sep.dx, dy = sep.dy, dz = sep.dz;
  const double d2 = sep.d2, ri = o.radius, rj = p.radius[j], rsum = ri + rj;
  const uint32_t c = L.contact[sl];
  const bool local = j < loop.block_end;  // j's sums are this block's: added at once
  // Where a contact between blocks leaves its force for the partner.
  const auto between = [&]() -> int64_t {
    if (local) return -1;
    return L.between_position[o.between_end - static_cast<uint32_t>(o.slots_end - sl)];
  };
  if (d2 >= rsum * rsum) {
    // Apart. An open contact closes here unless its law holds it beyond
    // touching (adhesion), which the law then decides below.
    if (c == 0) return;
    if (!loop.pair(o.material, p.material[j]).beyond_contact) {
      close_pair_contact(L, loop.thread, sl, between());
      return;
    }
  }
  const double d = sep.d, inv_d = sep.inv_d;
  if (d < (ri > rj ? ri : rj)) loop.deep = std::min(loop.deep, o.i);  // overlap beyond the smaller radius
  // A bead of the wall layer is part of the drum; two beads are one rigid body.
  const bool bead = loop.layer && (o.fixed || p.fixed(j));
  if (bead && o.fixed && p.fixed(j)) return;
  if (c == 0) {  // opens this step: an entry first (open_pending), then the laws
    // (The second pass, opened_pair_contacts, passes no list: its slots all
    // have entries by then.)
    if (pending != nullptr) pending->push_back({static_cast<int32_t>(o.i), static_cast<uint32_t>(sl)});
    return;
  }
  const Vec3 nrm{dx * inv_d, dy * inv_d, dz * inv_d};
  ContactGeometry geo;
  geo.normal = nrm;
  geo.overlap = rsum - d;
  geo.relative_velocity = o.velocity - p.velocity(j) + cross(ri * o.spin + rj * p.spin(j), nrm);
  geo.effective_radius = ri * rj / rsum;
  geo.effective_mass = o.mass * p.mass[j] / (o.mass + p.mass[j]);
  const PairParams& pp = loop.pair(o.material, p.material[j]);
  if (Rolling && pp.laws.rolling != 0) {
    geo.relative_spin = o.spin - p.spin(j);
    geo.rolling_inertia = pair_rolling_inertia(o.mass, ri, p.inv_inertia[o.i], p.mass[j], rj, p.inv_inertia[j]);
  }
  if (bead) [[unlikely]] {
    // m* and I_r of the free particle alone, as on a wall.
    const int64_t f = o.fixed ? j : o.i;
    geo.effective_mass = p.mass[f];
    geo.rolling_inertia = wall_rolling_inertia(p.mass[f], p.radius[f], p.inv_inertia[f]);
  }
  ContactHistory& h = L.history[c];
  MdBatch& batch = loop.batch;
  // Laws evaluated in lanes are queued after their normal step; the
  // others take the generic path, out of line, after the batch before them.
  with_law<TangentialLaws>(
      pp.laws.tangential, [&]<class TL>() __attribute__((always_inline)) {
        constexpr bool lanes = TL::lane_kernel == LaneKernel::mindlin_deresiewicz ||
                               (NoSlipLanes && TL::lane_kernel == LaneKernel::no_slip);
        if constexpr (lanes) {
          // A batch holds one kernel's lanes: another's are evaluated first
          // (the sums stay in slot order).
          if constexpr (NoSlipLanes) {
            if (batch.kernel != TL::lane_kernel) {
              if (batch.count > 0) finish_batch<Rolling>(loop);
              batch.kernel = TL::lane_kernel;
            }
          }
          with_law<NormalLaws>(
              pp.laws.normal, [&]<class NL>() __attribute__((always_inline)) {
                if (!contact_holds<NL>(pp, geo, h)) {
                  close_pair_contact(L, loop.thread, sl, between());
                  return;
                }
                const NormalStep ns = NL::step(pp, geo, h);
                const int k = batch.count;
                loop.ends[k] = {static_cast<int32_t>(o.i), j, local, between()};
                PairOutput& out = loop.local[k];
                if constexpr (Rolling) out.rolling = Vec3{};  // a lane without rolling adds zero
                batch.add(pp, h, out, nrm, geo.relative_velocity, geo.effective_mass, ns);
                if (Rolling && pp.laws.rolling != 0) batch.add_rolling(pp, geo, h);  // in the same lanes
                if (batch.count == kLanes) {
                  if constexpr (Rolling) {
                    md_contact_batch(batch, loop.dt);
                    rolling_contact_batch(batch, loop.dt);
                    sum_batch<Rolling>(loop, kLanes);
                  } else {
                    // Each lane's force straight into the sums, in lane order
                    // (sum_batch's order), not through its output.
                    md_contact_batch(batch, loop.dt, [&loop](int lane, Vec3 force, Vec3 moment) {
                      sum_lane<false>(loop, lane, PairOutput{force, moment, Vec3{}});
                    });
                  }
                  batch.count = 0;
                }
              });
        } else {
          if (batch.count > 0) finish_batch<Rolling>(loop);  // the sums stay in slot order
          PairOutput out;
          if (!other_pair_contact(pp, geo, loop.dt, h, out)) {
            close_pair_contact(L, loop.thread, sl, between());
            return;
          }
          if (!local) L.keep_between(between(), out);
          sum_pair_contact<Rolling>(p, static_cast<int32_t>(o.i), j, local, out);
        }
      });
}

// A new force block at owner i (the first of [lo, ..) or past the last
// block's end): its sums from zero.
inline void start_block(PairLoop& loop, int64_t i, int64_t lo) {
  if (i < loop.block_end && i != lo) return;
  loop.block_end = loop.L.block_end(i, static_cast<int64_t>(loop.p.size()));
  for (int64_t k = i; k < loop.block_end; ++k) loop.p.set_force_torque(k, Vec3{}, Vec3{});
}

// pair_contacts with the separations found ahead (separations_ahead): only
// the slots that touch or hold an open contact reach pair_slot.
template <bool Rolling, bool NoSlipLanes>
[[gnu::noinline]] void pair_contacts_ahead(PairLoop& loop, int64_t lo, int64_t hi,
                                           std::vector<PairList::Pending>& pending) {
  const PairList& L = loop.L;
  const int64_t slots_end = L.start[hi];
  loop.ahead_end = L.start[lo];
  loop.cursor = loop.kept_count = 0;
  for (int64_t i = lo; i < hi; ++i) {
    start_block(loop, i, lo);
    const PairOwner o = pair_owner(loop.p, L, i, loop.layer);
    for (;;) {  // i's slots that touch or hold an open contact
      if (loop.cursor == loop.kept_count) {
        if (loop.ahead_end >= o.slots_end) break;
        separations_ahead(loop, i, loop.ahead_end, std::min(loop.ahead_end + PairLoop::kAhead, slots_end));
        continue;
      }
      const int k = loop.cursor;
      const int64_t sl = loop.kept[k];
      if (sl >= o.slots_end) break;
      ++loop.cursor;
      const Separation sep{loop.sep_x[k],  loop.sep_y[k], loop.sep_z[k],
                           loop.sep_d2[k], loop.sep_d[k], loop.sep_inv_d[k]};
      pair_slot<Rolling, NoSlipLanes>(loop, o, sl, sep, &pending);
    }
  }
  finish_batch<Rolling>(loop);
}

// pair_contacts with each slot's separation found as it comes.
template <bool Rolling, bool NoSlipLanes>
[[gnu::noinline]] void pair_contacts_direct(PairLoop& loop, int64_t lo, int64_t hi,
                                            std::vector<PairList::Pending>& pending) {
  const PairList& L = loop.L;
  for (int64_t i = lo; i < hi; ++i) {
    start_block(loop, i, lo);
    const PairOwner o = pair_owner(loop.p, L, i, loop.layer);
    for (int64_t sl = L.start[i]; sl < o.slots_end; ++sl)
      pair_slot<Rolling, NoSlipLanes>(loop, o, sl, separation(loop.image, loop.p, o.x, o.y, o.z, L.partner[sl]),
                                      &pending);
  }
  finish_batch<Rolling>(loop);
}

// The pair contacts of particles [lo, hi), whole force blocks: each block's
// sums from zero, then every slot (i, j) of their half lists in slot order
// (contacts that open join `pending`). Looking ahead (look_ahead_pays) or
// not, the same operations in the same order: the same bits.
template <bool Rolling, bool NoSlipLanes>
void pair_contacts(PairLoop& loop, int64_t lo, int64_t hi, std::vector<PairList::Pending>& pending, bool look_ahead) {
  if (look_ahead)
    pair_contacts_ahead<Rolling, NoSlipLanes>(loop, lo, hi, pending);
  else
    pair_contacts_direct<Rolling, NoSlipLanes>(loop, lo, hi, pending);
}

// Whether the pair loop should find the separations ahead: where a quarter
// or more of the list's slots are apart. Their distance test is then a
// branch the processor mispredicts often, and finding them ahead, without
// a branch, pays for its second pass (a turning 3D bed, a third apart);
// in a denser list (a 2D bed, a sixth apart) the second pass costs more
// than it saves (docs/performance.md, "Slots apart found ahead").
inline bool look_ahead_pays(const PairList& L) {
  const size_t slots = L.partner.size();
  return 4 * (slots - L.open_contacts()) >= slots;
}

// The contacts that opened this step, now in the store (PairList::
// open_pending), evaluated as every open one, into the sums after the
// block's others.
template <bool Rolling, bool NoSlipLanes>
void opened_pair_contacts(PairLoop& loop, const std::vector<PairList::Pending>& opened) {
  const auto n = static_cast<int64_t>(loop.p.size());
  for (const PairList::Pending& e : opened) {
    loop.block_end = loop.L.block_end(e.particle, n);
    const PairOwner o = pair_owner(loop.p, loop.L, e.particle, loop.layer);
    const Separation sep = separation(loop.image, loop.p, o.x, o.y, o.z, loop.L.partner[e.slot]);
    pair_slot<Rolling, NoSlipLanes>(loop, o, e.slot, sep, nullptr);
  }
  finish_batch<Rolling>(loop);
}

}  // namespace drumdem
