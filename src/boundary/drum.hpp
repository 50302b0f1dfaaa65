// Contact of a particle with the rotating drum: the cylindrical wall and,
// with DrumEnds::caps, the two flat end caps (thesis 3.2, Fig 3.1, B.2.2): an analytic
// surface through the same kernels as a particle pair.
//
// The wall is an analytic surface. For particle i at distance rho from the
// axis the contact point c is where the line from the axis through the
// particle centre meets the cylinder (c - axis = R n), and the wall is the
// plane tangent there (thesis 3.2: "the cylindrical drum wall is treated as a
// tangential plane wall"). So the contact is a particle-plane contact with
//   overlap          delta = rho + r - R
//   normal           n = radial unit vector (particle -> wall)
//   wall velocity    v_w = omega z_hat x (c - axis) = omega R (-n_y, n_x, 0)
//   R* = r, m* = m   (the wall has infinite radius and mass)
// and the same kernel (contact_force) as a particle pair. The end caps are the
// planes z = z_min (normal +z into the drum) and z = z_min + length (normal
// -z), of cap_material, turning with the drum: v_w = omega z_hat x (c - axis)
// at the contact point c = (x, y, z_cap).
#pragma once
#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/lanes.hpp"
#include "core/vec3.hpp"
#include "model/drum.hpp"
#include "model/model.hpp"
#include "state/contact_history.hpp"
#include "state/particles.hpp"
#include "state/state.hpp"

namespace drumdem {

// The load one particle puts on the drum (force and torque, for the power
// draw) is state/state.hpp's DrumLoad, stored per particle near the drum in
// State::drum_load (at its drum slot, sim/drum_slots.hpp): the reaction of the particle's wall and cap contacts,
// fx, fy, fz on the drum (N) and axial_torque on the drum about its axis
// (+z, N m). Particles dragged by a drum turning at omega resist it:
// axial_torque * omega < 0, and the motor supplies -axial_torque * omega (W).

// Index of each drum contact's history in those a particle has
// (drum_slots: 3, or 6 with a prism or lifters). A prism's facets share
// drum_wall, drum_facet_odd and drum_facet_last so that neighbours never
// share one (boundary/drum_shape.hpp: facet_slot).
enum DrumContact : int {
  drum_wall = 0,
  drum_lower_cap = 1,
  drum_upper_cap = 2,
  drum_facet_odd = 3,
  drum_lifter = 4,
  drum_facet_last = 5
};
inline constexpr int drum_contact_count = 3;  // a cylinder's
inline constexpr int max_drum_slots = 6;

// The surfaces a particle meets, in the step's order of summation: wall (or
// prism facets), caps, lifters. Returns how many of `slot` it filled.
inline int drum_slot_order(const Model& model, const Drum& drum, int slot[max_drum_slots]);

// Whether the drum has end caps in this model: DrumEnds::caps in 3D.
inline bool drum_has_caps(const Model& model, const Drum& drum) {
  return drum.ends == DrumEnds::caps && model.dimension == 3;
}

// Drum speed at state time t (the schedule runs on stage time), rad/s.
inline double drum_speed_at(const Model& model, const Drum& drum, double t) {
  return drum.speed.speed_at(t - model.stage_start);
}

// Angle the drum turns through between stage times t0 and t1 (rad): the exact
// integral of the piecewise-linear schedule, so the marker angle does not
// drift with the step size.
double drum_angle_increment(const SpeedSchedule& schedule, double t0, double t1);

// Contact of particle i with the drum wall and its caps at drum speed
// `drum_speed` (rad/s, counter-clockwise seen from +z). Histories h[0] wall,
// h[1] lower cap, h[2] upper cap (reset to {} when a contact opens; the cap
// histories are left alone when the drum has no caps); active[k] is 1 while
// h[k] holds a contact (State::drum_active). Adds the force and torque on the
// particle to f and torque, and writes the load this particle puts on the
// drum into `load`, which must be zero if no contact was live. No allocation.
// drum_angle: the state's (the prism's facets and the lifters turn with it).
// With a prism or lifters h and active hold drum_slots entries.
void drum_contacts(const Model& model, const Drum& drum, double drum_speed, double drum_angle, const Particles& p,
                   int64_t i, double dt, ContactHistory* h, uint8_t* active, Vec3& f, Vec3& torque, DrumLoad& load);

// The radius beyond which a centre has left the drum's cross-section. A
// prism: beyond its corners' circle (a loose test; the facets hold the bed).
inline double outside_drum_reach(const Drum& drum) {
  return drum.facets > 0 ? drum.radius / std::cos(std::numbers::pi / drum.facets) : drum.radius;
}
// Centre outside the drum: radially beyond reach (outside_drum_reach, which
// the step finds once), or (DrumEnds::caps) below z_min or above z_min +
// length; a non-finite position counts as outside. An escaped particle
// (B.2.1, thesis decision 15). (A 2D model has no caps: give such a drum
// DrumEnds::periodic.)
// D = double, or Lanes for kLanes particles at once (the step's integrate):
// then a mask.
template <class D>
[[gnu::always_inline]] inline auto outside_drum(const Drum& drum, double reach, D x, D y, D z) {
  const D dx = x - drum.centre_x, dy = y - drum.centre_y;
  const auto radial = dx * dx + dy * dy > reach * reach;
  const auto not_finite = lane_not(lane_finite(x + y + z));
  if (drum.ends != DrumEnds::caps) return radial | not_finite;
  return radial | (z < drum.z_min) | (z > drum.z_min + drum.length) | not_finite;
}
inline bool outside_drum(const Drum& drum, double x, double y, double z) {
  return outside_drum(drum, outside_drum_reach(drum), x, y, z);
}

inline int drum_slot_order(const Model& model, const Drum& drum, int slot[max_drum_slots]) {
  int n = 0;
  slot[n++] = drum_wall;
  if (drum.facets > 0) {
    slot[n++] = drum_facet_odd;
    if (drum.facets % 2 == 1) slot[n++] = drum_facet_last;
  }
  if (drum_has_caps(model, drum)) {
    slot[n++] = drum_lower_cap;
    slot[n++] = drum_upper_cap;
  }
  if (drum.lifters.count > 0) slot[n++] = drum_lifter;
  return n;
}

}  // namespace drumdem
