// Re-sorting the particles along the cell grid during a run, as LAMMPS's
// atom_modify sort does: a turning drum carries its particles away from
// the memory order they were put in, and the pair loop, the gather and the
// list build then read positions, velocities and forces from scattered
// cache lines. Every model.sort_interval-th list build is preceded by a
// renumbering of the particles in cell order (cell_order,
// neighbor/verlet.hpp), which everything indexed by particle follows; ids keep each
// particle's number.
//
// The renumbering happens at the end of the step whose moves made the list
// stale, so the state between steps is always whole: a stale list in the
// new numbering (its open contacts only), which the next step's rebuild
// carries as any other, which a checkpoint saves as any other, and from
// which sim/contact_forces.hpp builds the same list the next step builds
// (its forces stay those of the next step, bit for bit).
//
// The physics is unchanged, the arithmetic is not: a particle's contact
// forces are summed in the order of its partners' numbers, which the
// renumbering changes, so a run with re-sorting agrees with one without to
// round-off, not bit for bit (tests/neighbor/test_resort.cpp). It is
// deterministic: the builds are counted in the state (PairList::builds,
// checkpointed), so any thread count and a resumed run sort at the same steps.
#pragma once
#include <cstdint>
#include <vector>

#include "model/model.hpp"
#include "neighbor/verlet.hpp"
#include "state/state.hpp"

namespace drumdem {

// The scenario loader's default ([simulation] sort_interval): a bed of at
// least kSortParticles particles (below, its arrays stay in cache, as
// prepare()'s first sort assumes) re-sorts before every kSortInterval-th
// list build (measured on the turning cascading-3d slice, docs/performance.md).
inline constexpr size_t kSortParticles = 1024;
inline constexpr int64_t kSortInterval = 10;

// Renumber every particle-indexed part of the state: new particle k is old
// particle order[k] (a permutation). Particles (ids travel with them), the
// pair list (permute_pair_list), the plane walls' histories, the drum's
// slots (renumbered in the new particle order) with their histories and
// loads, the wetting arrays and the bonds (their pairs renamed, i < j, and
// sorted again).
void permute_state(State& state, const std::vector<int32_t>& order);

// The pair list in the new numbering (inverse[old] = new): its open contacts
// (the slots that name a store entry, state/pair_list.hpp), each pair (i, j)
// renamed, put under its smaller new index with the partners sorted, each
// slot naming its entry as before; a pair whose order the renaming reverses
// gets its history and output as seen from the other body (mirrored). The
// pairs apart are dropped (the list is stale: the next build finds them
// again and puts the store in slot order). The reverse index is rebuilt;
// the outputs it keeps (state/pair_list.hpp) follow their contacts;
// x0/y0/z0 follow the particles. 16 B of scratch per open contact.
void permute_pair_list(PairList& pairs, const std::vector<int32_t>& order, const std::vector<int32_t>& inverse);

// The contact as the other body sees it: the tangential force on the second
// body, the Mindlin-Deresiewicz reference direction and the rolling spring
// torque on the first body change sign; the normal part, the turning points
// (signed along the direction) and the path do not.
ContactHistory mirrored(const ContactHistory& h);
PairOutput mirrored(const PairOutput& o);

// After a step (sim/step.cpp): if the list is stale and the build it awaits
// is a re-sorting one (pairs.builds a multiple of model.sort_interval > 0),
// renumber the state in cell order. Returns whether it did.
bool resort_if_due(const Model& model, State& state);

}  // namespace drumdem
