// Neighbour search: linked cells build a Verlet half list with a skin
// (thesis A.5; Allen & Tildesley). Cells are at least 2 R_max + skin wide,
// so a particle's partners lie in its own or the 26 adjacent cells; cost is
// linear in N. The list is rebuilt when any particle has moved more than
// half the skin since the last build; contact history is carried across.
#pragma once
#include <cstdint>
#include <vector>

#include "model/model.hpp"
#include "state/pair_list.hpp"
#include "state/particles.hpp"

namespace drumdem {

// Wrap positions into the box on periodic axes, rebuild the list and carry
// the open contacts of pairs present before and after (new pairs start
// apart): the store then holds them in slot order, without holes; the
// outputs between force blocks zero. One distance pass, in parallel; the
// rebuild's workspace is its own, freed when it ends.
void build_pair_list(const Model& model, Particles& particles, PairList& pairs);

// The cell order of the particles: new particle k is old particle order[k].
// Lexicographic in the coordinates of the cells of the list's grid (2 R_max
// + skin), the axis of most cells outermost, so the particles a cell's
// neighbours hold lie within a short index window (better cache use in the
// pair loop and the build); ties by id, so the order depends on the
// positions and ids alone. That window is a plane of the two other axes:
// where it holds more than 2 kStripPlane particles (a long drum, numbered
// cross-section by cross-section: 6,400 particles a plane at 10^6 spheres,
// some 3 MB of what a step touches, so an owner's partners one plane on
// have left L2 when they come), the middle axis is cut into strips of about
// kStripPlane particles a plane, each run through whole along the outer
// axis, one after the other; only the particles at a strip's side have
// partners far off (the next strip), whose values the pair loop fetches
// ahead (contact/pair_driver.hpp). Measured at 10^6 spheres: +6-10 %
// (docs/performance.md, "Long drums in strips of 1,024 particles a
// plane"). A bed of smaller planes keeps its order, bit for bit. A Morton
// curve instead (tried 2026-12-24) halved the pairs between force blocks
// but cost the bed on two threads 10 % and the build out of cache 2.7x.
inline constexpr int64_t kStripPlane = 1024;
std::vector<int32_t> cell_order(const Model& model, const Particles& particles);

// Reorder particles in cell order. Only before the first build: it
// invalidates the pair list (during a run, neighbor/resort.hpp renumbers the
// whole state). Ids are kept in particles.id.
void sort_particles_by_cell(const Model& model, Particles& particles);

// Rebuild what build_pair_list() derives from start/partner — the reverse
// index for pairs.force_block, with its outputs zero — (for a list restored
// from a checkpoint, or other blocks). advance() calls it when their sizes
// or blocks do not match the list.
void refresh_pair_index(PairList& pairs, size_t particles);

}  // namespace drumdem
