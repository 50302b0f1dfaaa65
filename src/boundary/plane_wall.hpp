// Plane walls (model/wall.hpp): infinite radius and mass, moving at their
// velocity; a particle's contact with one goes through the same kernels as a
// pair (thesis A.3) with R* = r and m* = m, as the drum wall does
// (boundary/drum.hpp). The histories of wall w are State::wall_history and
// wall_active at [w * N + i] for particle i of N.
#pragma once
#include <cstdint>

#include "core/vec3.hpp"
#include "model/model.hpp"
#include "state/contact_history.hpp"
#include "state/particles.hpp"

namespace drumdem {

// The contacts of particle i with every plane wall of the model at time t
// (s), their forces added to f (N) and their torques to torque (N m), in
// wall order; history and active are the state's arrays of all walls (N
// particles a wall). Returns false if the particle's centre went behind a
// wall (an overlap beyond its radius: the step reports it).
bool plane_wall_contacts(const Model& model, const Particles& p, int64_t i, double t, ContactHistory* history,
                         uint8_t* active, Vec3& f, Vec3& torque);

}  // namespace drumdem
