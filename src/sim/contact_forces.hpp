// The contact forces of a state at its own instant, for the outputs (frames,
// CSV time series, monitors), without advancing it.
//
// One definition for every recorded contact quantity: at state time t the
// overlap, normal and contact point come from the positions at t, and the
// forces are the total forces (elastic + dashpot, capped by friction) that
// the contact laws give for the positions, velocities and spins at t and
// the contact history as it stands at t. These are exactly the forces the
// step from t to t + dt applies (tests/sim/test_contact_forces.cpp checks
// it bit for bit). The forces the last step applied belong to the positions
// before it, so they are not what is reported.
//
// The histories are read, never written: recording changes nothing.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "core/vec3.hpp"
#include "model/model.hpp"
#include "state/state.hpp"

namespace drumdem {

struct PairContact {
  int32_t i = 0, j = 0;       // particle indices in state order, i < j
  Vec3 normal;                // unit normal from i to j (minimum image), -
  double distance = 0.0;      // centre distance (minimum image), m
  double overlap = 0.0;       // R_i + R_j - distance, m (> 0)
  double normal_force = 0.0;  // total normal force (> 0 repulsive, dashpot included), N
  Vec3 tangential;            // total tangential force on particle i (j gets the opposite), N
  bool crosses_box = false;   // the minimum image differs from the plain separation
};

// Surfaces a particle can touch besides particles: plane walls 0 .. walls-1,
// then the drum wall (every facet of a prism), its lower and its upper end
// cap, and the lifters.
inline int32_t drum_wall_index(const Model& m) { return static_cast<int32_t>(m.walls.size()); }
// Surface number after drum_wall_index of drum history slot k (boundary/drum.hpp).
inline int32_t drum_surface_number(int k) { return k == 1 || k == 2 ? k : k == 4 ? 3 : 0; }

struct WallContact {
  int32_t particle = 0;       // index in state order
  int32_t wall = 0;           // index into Model::walls; walls.size() + 0/1/2/3: drum wall, lower, upper cap, lifters
  Vec3 normal;                // unit normal from the particle to the surface, -
  double overlap = 0.0;       // m (> 0; <= 0 for an adhesive contact held beyond touching)
  double normal_force = 0.0;  // total normal force (> 0 repulsive, dashpot included), N
  Vec3 tangential;            // total tangential force on the particle, N
  Vec3 point;                 // contact point on the surface: centre + (radius - overlap) normal, m
};

struct ContactForces {
  std::vector<PairContact> pairs;  // touching pairs, by i then j
  std::vector<WallContact> walls;  // touching surfaces, by particle then surface
  // Per particle: the sum of its contact forces and torques (pairs, walls,
  // drum), in the step's order of summation, N and N m (no gravity).
  std::vector<Vec3> force, torque;
  // Load of the bed on the drum (wall and caps): force, N, and torque about
  // its axis (+z), N m.
  Vec3 drum_force;
  double drum_axial_torque = 0.0;
};

// Evaluates the contacts of one state. When the state's pair list is stale
// (the next step rebuilds it first) the evaluator builds the list that step
// will build, on a copy of the particles; otherwise it reads the state's.
class ContactEvaluator {
 public:
  ContactEvaluator(const Model& model, const State& state);
  ~ContactEvaluator();
  ContactEvaluator(const ContactEvaluator&) = delete;
  ContactEvaluator& operator=(const ContactEvaluator&) = delete;

  // Every contact. Cost: about one step's pair loop.
  ContactForces all() const;
  // One pair (indices in state order, either order): forces zero and
  // overlap <= 0 when it does not touch; the tangential force is on a.
  PairContact pair(int32_t a, int32_t b) const;
  // Particle i against surface `wall` (numbered as WallContact::wall):
  // forces zero and overlap <= 0 when it does not touch.
  WallContact wall(int32_t i, int32_t wall) const;
  // Contact force and torque on particle i (ContactForces::force, torque).
  void particle(int32_t i, Vec3& force, Vec3& torque) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

inline ContactForces contact_forces(const Model& model, const State& state) {
  return ContactEvaluator(model, state).all();
}

}  // namespace drumdem
