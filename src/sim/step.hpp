// The time-step pipeline, in named stages (sim/step.cpp): rebuild (if
// stale) -> pair forces -> gather -> boundaries -> integrate -> check
// (thesis A.3: forces from the current positions and velocities, then the
// semi-implicit velocity update A.34, then positions A.38).
#pragma once
#include <cstdint>

#include "model/model.hpp"
#include "state/state.hpp"

namespace drumdem {

// Check the state against the model (no initial overlaps, finite values),
// size the wall history and build the pair list. Throws Error.
void prepare(const Model& model, State& state);

// Take over a state made elsewhere (a checkpoint of another scenario): size
// the wall and drum histories to this model (kept where they fit) and rebuild
// the pair list, keeping the pair history.
void adopt(const Model& model, State& state);

// Advance by `steps` time steps. Throws Error, naming particle, position,
// step and time, if a value becomes non-finite or a particle jumps more than
// its radius in one step.
void advance(const Model& model, State& state, int64_t steps);

// Particles per force block of the pair loop (state/pair_list.hpp) for
// this model and state: force_block_size, or 1 where every contact's force
// is read after the step (a drum wall layer, granulation).
int64_t force_block_for(const Model& model, const State& state);

// Kinetic energy (translational + rotational), J.
double kinetic_energy(const State& state);

}  // namespace drumdem
