// Small granular beds shared by the tests of recorded quantities and the
// analyses: a periodic gas over a floor and a 2D drum bed, each with live
// contacts (Mindlin-Deresiewicz history, dashpots) after a few hundred steps.
#pragma once
#include <cmath>
#include <random>

#include "boundary/drum_shape.hpp"
#include "contact/law_registry.hpp"
#include "model/model.hpp"
#include "model/time_step.hpp"
#include "sim/step.hpp"
#include "state/state.hpp"

namespace drumdem::test {

struct Bed {
  Model model;
  State state;
};

// ~200 spheres (R = 0.9-1.1 mm) on a jittered lattice with random velocities
// and spins, periodic in x and y, a floor at z = 0, gravity.
inline Bed periodic_gas(int particles = 200, uint64_t seed = 12345) {
  Bed b;
  Model& m = b.model;
  const Material soft{"soft-glass", 1e7, 0.3, 2500};  // Pa, -, kg/m^3
  m.materials = {soft};
  m.set_pair(0, 0, make_pair_params(soft, soft, laws_of<Hertz, MindlinDeresiewicz>, 0.5,
                                    damping_ratio_from_restitution(0.8), 0.0));
  m.walls.push_back({{0, 0, 0}, {0, 0, 1}, {0, 0, 0}, 0});
  const int k = 6;
  const double a = 2.4e-3;  // lattice spacing, m
  m.domain.periodic = {true, true, false};
  m.domain.lower = {0, 0, 0};
  m.domain.upper = {k * a, k * a, 0.05};
  m.gravity = {0, 0, -9.81};
  m.time_step = 0.2 * rayleigh_time_step(soft, 0.9e-3);
  m.skin = 0.2e-3;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int iz = 0; iz < 2 * k && static_cast<int>(b.state.particles.size()) < particles; ++iz)
    for (int iy = 0; iy < k; ++iy)
      for (int ix = 0; ix < k && static_cast<int>(b.state.particles.size()) < particles; ++ix) {
        const Vec3 x{(ix + 0.5) * a + 5e-5 * u(rng), (iy + 0.5) * a + 5e-5 * u(rng),
                     1.3e-3 + iz * a + 5e-5 * u(rng)};
        const Vec3 v{0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng) - 0.2};
        const Vec3 w{50 * u(rng), 50 * u(rng), 50 * u(rng)};
        b.state.particles.add(x, v, w, 1e-3 + 1e-4 * u(rng), soft.density, 0);
      }
  prepare(m, b.state);
  return b;
}

// A boulder (R = 10 mm) in a shell of 300 grains (R = 1 mm, on a Fibonacci
// sphere, each overlapping it by 3 um and moving slowly), no gravity: one
// particle with far more pair-list slots than the pair loop looks ahead
// at once (contact/pair_driver.hpp).
inline Bed boulder_in_grains() {
  Bed b;
  Model& m = b.model;
  const Material soft{"soft-glass", 1e7, 0.3, 2500};
  m.materials = {soft};
  m.set_pair(
      0, 0,
      make_pair_params(soft, soft, laws_of<Hertz, MindlinDeresiewicz>, 0.5, damping_ratio_from_restitution(0.8), 0.0));
  m.domain.lower = {0, 0, 0};
  m.domain.upper = {0.03, 0.03, 0.03};
  m.time_step = 0.2 * rayleigh_time_step(soft, 1e-3);
  m.skin = 0.2e-3;
  const Vec3 c{0.015, 0.015, 0.015};
  const double big = 10e-3, small = 1e-3, reach = big + small - 3e-6;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  b.state.particles.add(c, {}, {}, big, soft.density, 0);
  const int grains = 300;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < grains; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / grains, rho = std::sqrt(1.0 - z * z), phi = golden * k;
    const Vec3 n{rho * std::cos(phi), rho * std::sin(phi), z};
    b.state.particles.add(c + reach * n, {0.01 * u(rng), 0.01 * u(rng), 0.01 * u(rng)},
                          {10 * u(rng), 10 * u(rng), 10 * u(rng)}, small, soft.density, 0);
  }
  prepare(m, b.state);
  return b;
}

// A 2D drum (R = 20 mm, centre (0.03, 0.03) m) turning at `speed` rad/s with
// ~120 discs (R = 0.8-1.2 mm) dropped into its lower half; Thornton normal
// law, Mindlin-Deresiewicz, dashpots. Particle and wall materials differ.
// With caps = true: a 3D drum 2.2 mm long with end caps, so the larger
// spheres touch a cap as well.
inline Bed drum_bed(double speed = 3.0, uint64_t seed = 7, bool caps = false) {
  Bed b;
  Model& m = b.model;
  m.dimension = caps ? 3 : 2;
  const Material soft{"soft-glass", 1e7, 0.3, 2500}, wall{"soft-steel", 3e7, 0.29, 7800};
  m.materials = {soft, wall};
  m.set_pair(0, 0, make_pair_params(soft, soft, laws_of<Thornton1997, MindlinDeresiewicz>, 0.35, 0.1,
                                    2e5));
  m.set_pair(0, 1, make_pair_params(soft, wall, laws_of<Thornton1997, MindlinDeresiewicz>, 0.5, 0.1,
                                    2e5));
  m.set_pair(1, 1, make_pair_params(wall, wall, laws_of<Hertz, NoTangential>, 0.0, 0.0, 0.0));
  Drum d;
  d.centre_x = d.centre_y = 0.03;
  d.radius = 0.02;
  d.material = 1;
  d.cap_material = 1;
  d.speed.points = {{0.0, speed}};
  if (caps) {
    d.ends = DrumEnds::caps;
    d.z_min = -1.1e-3;
    d.length = 2.2e-3;
  }
  m.drum = d;
  m.domain.lower = {0, 0, -0.01};
  m.domain.upper = {0.06, 0.06, 0.01};
  m.gravity = {0, -9.81, 0};
  m.time_step = 0.2 * rayleigh_time_step(soft, 0.8e-3);
  m.skin = 0.15e-3;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double a = 2.5e-3;  // lattice spacing, m
  for (int iy = 0; iy < 8; ++iy)
    for (int ix = -7; ix <= 7; ++ix) {
      const double x = ix * a + 3e-4 * u(rng), y = -0.0175 + iy * a + 3e-4 * u(rng);
      if (std::hypot(x, y) > 0.0175) continue;
      b.state.particles.add({d.centre_x + x, d.centre_y + y, 0.0}, {0.05 * u(rng), 0.05 * u(rng), caps ? 0.01 * u(rng) : 0.0}, {}, 1e-3 + 2e-4 * u(rng),
                            soft.density, 0);
    }
  prepare(m, b.state);
  return b;
}

// drum_bed's discs in a drum made a prism of `facets` sides (0: the
// cylinder) with `lifters`, less the discs that would overlap a lifter at
// the start.
inline Bed shaped_drum_bed(int facets, const Lifters& lifters, double speed = 3.0, uint64_t seed = 7) {
  Bed b = drum_bed(speed, seed);
  Drum& d = *b.model.drum;
  d.facets = facets;
  d.lifters = lifters;
  Particles kept;
  const Particles& p = b.state.particles;
  for (size_t i = 0; i < p.size(); ++i) {
    const double dx = p.x[i] - d.centre_x, dy = p.y[i] - d.centre_y;
    if (lifters.count > 0 && lifter_contact(d, 0.0, dx, dy, p.radius[i]).overlap > -1e-5) continue;
    kept.add(p.position(i), p.velocity(i), {}, p.radius[i], 2500, p.material[i]);
  }
  b.state = State{};
  b.state.particles = kept;
  prepare(b.model, b.state);
  return b;
}

}  // namespace drumdem::test
