// Rough drum walls: a layer of beads fixed to the wall (issue 12), turning
// with the drum. The beads are particles of the state (so a bed particle's
// contact with one is an ordinary pair contact, with history, through the
// same kernels), but part of the drum: infinite mass and inertia
// (Particles::fixed), not integrated. Each step sets their centres from the
// drum angle (the site rotated by it: exact to rounding, no drift), their
// velocities to the drum's rigid rotation omega z x (x - axis) and their
// spins to omega z. The forces on them are loads on the drum.
#pragma once
#include <cmath>
#include <cstdint>
#include <string>

#include "model/drum.hpp"
#include "model/model.hpp"
#include "state/particles.hpp"

namespace drumdem {

// Sites of a regular layer: rings `spacing` apart along the axis (a whole
// number of rings over the length, so a periodic slice repeats), each of
// beads spaced evenly round the wall at least `spacing` apart along the arc
// of their centres (radius R - r). 2D: one ring at z = 0.
WallLayer regular_wall_layer(const Drum& drum, int dimension, double radius, double spacing);
// `count` sites placed one by one at uniform random angles (and axial
// positions in 3D), each redrawn while it overlaps one placed before
// (random sequential adsorption), from `seed`. Throws Error (no file:line)
// when a site finds no free place in 1000 draws.
WallLayer random_wall_layer(const Drum& drum, int dimension, double radius, int64_t count, uint64_t seed);
// The first two sites closer than a diameter (minimum image along a periodic
// axis), as "site a and site b are D m apart", or "" if none.
std::string wall_layer_overlap(const Drum& drum, int dimension, const WallLayer& layer);

// The beads' positions at drum angle `angle` (cos c, sin s) and their
// velocities and spins at drum speed omega. Site k is the particle with
// id layer.first_id + k.
struct WallBeadMotion {
  double x, y, z, vx, vy, vz, wz;
};
inline WallBeadMotion wall_bead_motion(const Drum& d, size_t site, double c, double s, double omega) {
  const WallLayer& L = d.wall_layer;
  const double rx = c * L.x[site] - s * L.y[site], ry = s * L.x[site] + c * L.y[site];
  return {d.centre_x + rx, d.centre_y + ry, L.z[site], -omega * ry, omega * rx, 0.0, omega};
}

// Puts particle i (a bead: p.fixed(i)) where the drum at angle (cos c,
// sin s) holds it, moving with it at `omega`.
inline void place_wall_bead(const Drum& d, Particles& p, size_t i, double c, double s, double omega) {
  const WallBeadMotion m = wall_bead_motion(d, static_cast<size_t>(p.id[i] - d.wall_layer.first_id), c, s, omega);
  p.x[i] = m.x;
  p.y[i] = m.y;
  p.z[i] = m.z;
  p.vx[i] = m.vx;
  p.vy[i] = m.vy;
  p.vz[i] = m.vz;
  p.wx[i] = 0.0;
  p.wy[i] = 0.0;
  p.wz[i] = m.wz;
}

// Every bead of the layer where the drum of `model` holds it at the state's
// angle and time (prepare, adopt and the start of advance).
void place_wall_layer(const Model& model, double drum_angle, double time, Particles& p);

}  // namespace drumdem
