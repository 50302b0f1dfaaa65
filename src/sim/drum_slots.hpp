// Drum contact histories only for the particles near the drum. A particle
// can touch the drum wall or a cap before the next pair-list build only if
// it lies within the Verlet skin of it now (no particle moves more than
// skin/2 between builds), so the histories are kept, three per particle
// (wall, lower cap, upper cap; six with a prism or lifters, and near means
// within the skin of the lifters' tips), for those particles and for any particle
// whose drum contact is open (an adhesive contact held beyond touching):
// State::drum_slot[i] is the place of particle i's three in drum_history and
// drum_active, and of its load in drum_load, or -1. A particle apart from the
// drum costs 4 B (and 4 B of scratch) instead of 3 x 97 + 32 B.
#pragma once
#include "model/model.hpp"
#include "state/state.hpp"

namespace drumdem {

// Reassign the slots from the particles' positions, carrying every kept
// particle's histories in place (in particle order: the same slots for any
// thread count), the loads zero. Called after each pair-list build. A drum_history of 3 entries a
// particle without drum_slot (the per-particle layout) is read as slot i = i.
// Without a drum it empties the drum arrays. No allocation once warm.
void assign_drum_slots(const Model& model, State& state);

// Histories of particle i's drum contacts (3: wall, lower cap, upper cap),
// or nullptr if none are kept (the particle is away from the drum).
// `slots` per particle: model/drum.hpp's drum_slots (6 with a prism or lifters).
inline const ContactHistory* drum_histories(const State& s, size_t i, int slots = 3) {
  if (i >= s.drum_slot.size() || s.drum_slot[i] < 0) return nullptr;
  return &s.drum_history[static_cast<size_t>(slots) * static_cast<size_t>(s.drum_slot[i])];
}

// This step's load of particle i on the drum, or nullptr if it is away from
// the drum (no load).
inline const DrumLoad* drum_load_of(const State& s, size_t i) {
  if (i >= s.drum_slot.size() || s.drum_slot[i] < 0) return nullptr;
  return &s.drum_load[static_cast<size_t>(s.drum_slot[i])];
}

}  // namespace drumdem
