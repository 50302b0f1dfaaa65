// The Verlet pair list and the contact history it carries (built by
// neighbor/). A half list in CSR form: particle i's candidate partners j > i
// are partner[start[i] .. start[i+1]), sorted by j. Each slot has the contact
// history and, each step, the pair force. reverse_* lists, for each particle,
// the slots where it is the partner, so forces are summed per particle
// without atomics and in a fixed order (bit-identical for any thread count).
#pragma once
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "state/contact_history.hpp"

namespace drumdem {

// Per-slot result of this step's pair force (48 B).
struct PairOutput {
  Vec3 force;   // total contact force on particle i (the partner gets -force), N
  Vec3 moment;  // -n x T_total; torque on each particle is its radius times this, N
  Vec3 rolling;  // rolling resistance torque on particle i (the partner gets -rolling), N m
};

// Layout, per slot: partner 4 B + active 1 B (read for every slot every
// step), history 120 B + output 72 B (touched only while the pair touches, or
// once when it separates), reverse_slot 4 B (read by the gather), and the
// rebuild's next_partner 4 B. Per open contact: its carried history (128 B,
// scratch of the rebuild). A pair that is in the list but not touching costs
// the step its partner index, its flag and the partner's position and radius.
// Slot indices are 32-bit in the per-slot arrays (partner, reverse_slot):
// up to 2^31 slots, some 4e8 particles.
struct PairList {
  std::vector<int64_t> start;              // size N+1
  std::vector<int32_t> partner;            // 4 B per slot
  std::vector<ContactHistory> history;     // 96 B per slot; zero while the pair does not touch
  std::vector<PairOutput> output;          // 48 B per slot; zero while the pair does not touch
  // 1 B per slot: 1 while history/output hold a contact (the pair touched at
  // its last evaluation), so the step reads neither for pairs that stay
  // apart. Derived: build_pair_list() and refresh_pair_index() set it from
  // history (max_overlap != 0).
  std::vector<uint8_t> active;
  std::vector<int64_t> reverse_start;      // size N+1
  std::vector<int32_t> reverse_slot;       // 4 B per slot
  std::vector<double> x0, y0, z0;          // positions at the last build, m
  int64_t builds = 0;

  // Scratch kept between rebuilds so a rebuild does not allocate once warm.
  std::vector<int64_t> next_start;
  std::vector<int32_t> next_partner;
  // The old list's open contacts during a rebuild, by particle (carry_start,
  // size N+1): partner and history (neighbor/verlet.cpp).
  struct Carried {
    int32_t partner;
    ContactHistory history;
  };
  std::vector<int64_t> carry_start;
  std::vector<Carried> carry;
  // Per OpenMP thread t: [2t] the partners it found this build, [2t+1] its
  // candidate buffer.
  std::vector<std::vector<int32_t>> thread_partners;
  std::vector<int64_t> cell_start;
  std::vector<int32_t> cell_particles;
  std::vector<int32_t> particle_cell;

  size_t slots() const { return partner.size(); }
  // Slot of the pair (i, j), or -1 if it is not in the list.
  int64_t find(int32_t i, int32_t j) const;
  size_t bytes() const;
};

}  // namespace drumdem
