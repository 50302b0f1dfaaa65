// The Verlet pair list and the contacts it carries (built by neighbor/). A
// half list in CSR form: particle i's candidate partners j > i are
// partner[start[i] .. start[i+1]), sorted by j. A slot whose pair is in
// contact (touching, or held beyond touching by an adhesive law) names its
// entry in the store of open contacts, contact[slot] > 0: the entry's
// history.
//
// Force blocks: the particles are cut into fixed blocks of force_block
// consecutive indices (force_block_size: from the particle count alone, never
// from the thread count). The pair loop adds a contact's force to both
// particles at once when both lie in one block; a contact between blocks
// adds it to its owner i at once and leaves it in between_output, which the
// partner j adds later: reverse_* lists, for each particle, the slots where
// it is the partner and the owner lies in an earlier block, and
// between_output holds their forces in that order, so the partner reads
// them in one run. One thread owns each block, so no sum is written by two
// threads (no atomics), and the order of every sum is fixed by the blocks
// (bit-identical for any thread count).
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "state/capacity.hpp"
#include "state/contact_history.hpp"
#include "state/page_vector.hpp"

namespace drumdem {

// Particles per force block for n particles: the largest power of two up to
// n / 32 (so a run of a few thousand particles still splits well between
// threads), at most kMaxForceBlock. A long drum's particles are numbered
// plane by plane of cells (neighbor/verlet.hpp, cell_order: a strip's
// plane of some 1,000 particles at 10^6 spheres, a cross-section's 6,500
// before the strips): blocks of 16,384 hold a pair across planes within one
// block far more often than blocks of 1,024 (whose every such pair was
// between blocks; with the strips, blocks of 4,096 ran 3-4 % slower), and
// the sums that are live at once (48 B a particle) stay within L2. Runs
// below 65,536 particles keep the blocks of 1,024 or fewer they had
// (docs/performance.md, "Partners fetched ahead").
inline constexpr int64_t kMaxForceBlock = 16384;
inline int64_t force_block_size(int64_t n) {
  int64_t b = 1;
  while (2 * b <= std::min(kMaxForceBlock, n / 32)) b *= 2;
  return b;
}

// An entry of the store of open contacts: a contact's history on two whole
// cache lines, one 128 B pair of them (120 B and 8 B unused), so two
// threads that write different entries never write one line or one pair
// the prefetcher fetches together (a hole can go to a contact that the
// other thread evaluates).
struct alignas(128) StoreEntry : ContactHistory {
  uint64_t unused = 0;  // zero: the checkpoint writes the entries' bytes
};
static_assert(sizeof(StoreEntry) == 128);

// Result of this step's force of an open contact (72 B).
struct PairOutput {
  Vec3 force;    // total contact force on particle i (the partner gets -force), N
  Vec3 moment;   // -n x T_total; torque on each particle is its radius times this, N
  Vec3 rolling;  // rolling resistance torque on particle i (the partner gets -rolling), N m
};

// What a contact between blocks leaves for its partner (48 B): force and
// moment; the rolling torque apart (PairList::between_rolling), kept only
// where some pair of the model resists rolling.
struct PairForce {
  Vec3 force;  // as PairOutput
  Vec3 moment;
};

// Layout, per slot: partner 4 B and contact 4 B (read for every slot every
// step); per slot between blocks, its reverse_slot and between_position 4 B
// each and its output 48 B (72 B where a pair resists rolling); a rebuild
// writes the new list over the old one. Per open contact: its history (128 B) in the store, and during a
// rebuild 8 B of carried index plus 4 B of the store's move (its workspace). A pair that is listed but
// not touching costs the step its partner index, its contact index and the
// partner's position and radius.
//
// The store: history[k] for k = contact[slot] > 0. Entry 0 is the empty
// contact (zero history) that every closed slot names. A rebuild puts the
// open contacts in slot order, entries 1..m; a contact that closes leaves
// its entry unnamed (a hole); one that opens between rebuilds gets a hole
// near its slot's neighbours, or the next entry at the end, at the end of
// the step's pair loop (open_pending: in slot order, the same entries for
// any thread count). Indices are 32-bit: up to 2^31 - 1 slots and open
// contacts (kMaxSlots), some 4e8 particles; a build that finds more stops
// with an error.
//
// between_output[q] is this step's force of the slot reverse_slot[q] while
// its contact is open, zero while it is apart (the pair loop zeroes it when
// the contact closes; a rebuild zeroes them all). Owner i's slots between
// blocks are the last of its slots (partners are sorted), numbered in slot
// order from between_start[i]; between_position gives each its q.
inline constexpr int64_t kMaxSlots = INT32_MAX;

struct PairList {
  std::vector<int64_t> start;             // size N+1
  std::vector<int32_t> partner;           // 4 B per slot
  std::vector<uint32_t> contact;          // 4 B per slot: entry in history, 0 while the pair is apart
  PageVector<StoreEntry> history;         // the store: entry 0 empty, then the open contacts (and holes)
  std::vector<int64_t> reverse_start;     // size N+1
  PageVector<int32_t> reverse_slot;       // the slots between blocks, by partner
  PageVector<PairForce> between_output;   // this step's force of each, in reverse-index order
  PageVector<Vec3> between_rolling;       // and its rolling torque (N m), where `rolling`; else empty
  bool rolling = false;                   // some pair of the model resists rolling (set with the reverse index)
  std::vector<uint32_t> between_start;    // size N+1: owner i's slots between blocks are numbered from here
  PageVector<uint32_t> between_position;  // the q of each slot between blocks, in slot order
  // Particles per force block the reverse index is built for (0: not yet
  // chosen, force_block_size).
  int64_t force_block = 0;
  // Positions at the last build, m, rounded to float (4 B each): the list
  // is stale once a particle is more than skin/2 - reference_error from
  // them, which bounds its distance from the true build position by skin/2.
  std::vector<float> x0, y0, z0;
  double reference_error = 0.0;  // m: bound on |(x0, y0, z0) - build position|, set with the reverse index
  // That bound for the current x0, y0, z0: float rounding to nearest moves
  // a value by at most 2^-24 of it (and a value rounded to zero by less
  // than 2^-149).
  void set_reference_error();
  int64_t builds = 0;
  // The pair loop's path for build path_build (sim/step.cpp: whether it
  // finds the slots that touch ahead of their laws, and whether it fetches
  // their partners' values ahead too). Derived, not saved.
  int64_t path_build = -1;
  bool look_ahead = false;
  bool fetch_partners = false;

  // Bytes of the last rebuild's workspace (cells, carried contacts, the
  // store's moves, thread buffers: neighbor/verlet.cpp), held only while it
  // runs: what a rebuild adds to bytes() at its peak.
  size_t rebuild_workspace = 0;
  // Per OpenMP thread: the slots whose contact opens this step, in slot
  // order, until open_pending() gives them store entries.
  struct Pending {
    int32_t particle;  // the slot's owner i
    uint32_t slot;
  };
  std::vector<std::vector<Pending>> pending;
  // The store's holes, entries no slot names (a contact closed there since
  // the last rebuild), ascending: open_pending gives them to the contacts
  // that open, each near its slot's neighbours' entries, so the store holds
  // about as many entries as contacts were open at once since the rebuild,
  // not one for every contact since then, and stays near slot order. Which
  // entries are holes follows from the slots alone, so the reuse is the
  // same for any thread count and after a resume (holes_known false, as in
  // a restored state: the next open_pending derives them from the slots).
  // Per thread, the entries its contacts left this step (close_contact),
  // merged in by open_pending.
  std::vector<uint32_t> holes;
  std::vector<std::vector<uint32_t>> closed;
  bool holes_known = false;

  size_t slots() const { return partner.size(); }
  bool open(size_t slot) const { return contact[slot] != 0; }
  // History of the contact in `slot` (the empty contact while it is apart).
  const ContactHistory& history_of(size_t slot) const { return history[contact[slot]]; }
  ContactHistory& history_of(size_t slot) { return history[contact[slot]]; }
  // First particle after the force block of particle i (of n).
  int64_t block_end(int64_t i, int64_t n) const { return std::min(n, (i / force_block + 1) * force_block); }
  // Place in between_output of owner i's slot sl, or -1 for a slot within
  // i's block (its force is not kept).
  int64_t between_index(int64_t i, int64_t sl) const {
    const int64_t from_end = start[i + 1] - sl, between = between_start[i + 1] - between_start[i];
    if (from_end > between) return -1;
    return between_position[between_start[i + 1] - from_end];
  }
  // This step's force of the contact in owner i's slot sl: zero for a pair
  // apart; kept only for a slot between blocks (blocks of one particle keep
  // every slot's: sim/step.hpp, force_block_for).
  PairOutput output_of(int64_t i, int64_t sl) const {
    const int64_t q = between_index(i, sl);
    return q >= 0 ? between_at(q) : PairOutput{};
  }
  // The output kept at place q of between_output, and keeping one there.
  PairOutput between_at(int64_t q) const {
    return {between_output[q].force, between_output[q].moment, rolling ? between_rolling[q] : Vec3{}};
  }
  [[gnu::always_inline]] void keep_between(int64_t q, const PairOutput& o) {
    between_output[q] = {o.force, o.moment};
    if (rolling) between_rolling[q] = o.rolling;
  }
  // Open contacts (slots that name a store entry).
  size_t open_contacts() const;
  // Slot of the pair (i, j), or -1 if it is not in the list.
  int64_t find(int32_t i, int32_t j) const;
  // The contact of `slot` closes (by thread t): the slot names the empty
  // contact, its entry becomes a hole.
  void close_contact(size_t slot, int t) {
    closed[t].push_back(contact[slot]);
    contact[slot] = 0;
  }
  // Forget the holes and what each thread closed (a rebuild compacts the store).
  void clear_holes();
  // Open the contact of `slot` (apart) with history h at a new store entry,
  // outside the step (tests, restored scenes); returns its history.
  ContactHistory& open_contact(size_t slot, const ContactHistory& h);
  // Close every contact: the store holds the empty contact only.
  void close_all();
  // Called by one thread once every thread's pending list is complete:
  // gives them store entries, thread by thread (threads take consecutive
  // particle ranges, so this is slot order): a hole near the entry of the
  // open slot before each, then new entries at the end; each a zero
  // history. No allocation once the store's capacity has grown.
  void open_pending(int threads);
  // Each array's name and capacity in bytes, f(name, bytes); bytes() is
  // their sum.
  template <class F>
  void each_array(F&& f) const;
  size_t bytes() const;
};

template <class F>
void PairList::each_array(F&& f) const {
  const auto b = [](const auto& v) { return capacity_bytes(v); };
  f("pairs.start", b(start));
  f("pairs.partner", b(partner));
  f("pairs.contact", b(contact));
  f("pairs.history", b(history));
  f("pairs.reverse_start", b(reverse_start));
  f("pairs.reverse_slot", b(reverse_slot));
  f("pairs.between_output", b(between_output) + b(between_rolling));
  f("pairs.between_start", b(between_start));
  f("pairs.between_position", b(between_position));
  f("pairs.x0 y0 z0", b(x0) + b(y0) + b(z0));
  size_t opened = b(pending);
  for (const auto& t : pending) opened += b(t);
  f("pairs.pending", opened);
  size_t left = b(holes) + b(closed);
  for (const auto& t : closed) left += b(t);
  f("pairs.holes", left);
}

}  // namespace drumdem
