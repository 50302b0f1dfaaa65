// Particle state as structure of arrays.
// Hot, read every step: position, velocity, spin, radius, inverse mass and
// inertia (8 bytes each). Force and torque accumulators are rewritten each
// step. Cold: material index and id. Wet surface energy (granulation). 20 doubles + 2 ints = 168 B/particle.
#pragma once
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace drumdem {

struct Particles {
  std::vector<double> x, y, z;             // position, m
  std::vector<double> vx, vy, vz;          // velocity, m/s
  std::vector<double> wx, wy, wz;          // angular velocity, rad/s
  std::vector<double> fx, fy, fz;          // contact force sum this step, N
  std::vector<double> tx, ty, tz;          // contact torque sum this step, N m
  std::vector<double> radius;              // m
  std::vector<double> mass;                // kg
  std::vector<double> inv_mass;            // 1/kg
  std::vector<double> inv_inertia;         // 1/(kg m^2); sphere: I = (2/5) m R^2 (also in 2D, thesis decision 16)
  std::vector<double> wet_surface_energy;  // gamma_w, J/m^2: binder picked up in spray zones (thesis 6.2); 0 dry
  std::vector<int32_t> material;           // index into Model::materials
  std::vector<int32_t> id;                 // user-facing particle number (input order)

  size_t size() const { return x.size(); }
  Vec3 position(size_t i) const { return {x[i], y[i], z[i]}; }
  Vec3 velocity(size_t i) const { return {vx[i], vy[i], vz[i]}; }
  Vec3 spin(size_t i) const { return {wx[i], wy[i], wz[i]}; }
  Vec3 force(size_t i) const { return {fx[i], fy[i], fz[i]}; }
  Vec3 torque(size_t i) const { return {tx[i], ty[i], tz[i]}; }
  void set_force_torque(size_t i, Vec3 f, Vec3 t) {
    fx[i] = f.x;
    fy[i] = f.y;
    fz[i] = f.z;
    tx[i] = t.x;
    ty[i] = t.y;
    tz[i] = t.z;
  }
  void add_force_torque(size_t i, Vec3 f, Vec3 t) {
    fx[i] += f.x;
    fy[i] += f.y;
    fz[i] += f.z;
    tx[i] += t.x;
    ty[i] += t.y;
    tz[i] += t.z;
  }
  double inertia(size_t i) const { return 1.0 / inv_inertia[i]; }
  // A bead of the drum's wall layer (model/drum.hpp: WallLayer): infinite
  // mass and inertia (it is part of the drum), moved with the drum, not
  // integrated; left out of the bed's statistics.
  bool fixed(size_t i) const { return inv_mass[i] == 0.0; }

  // Append a solid sphere of the given density.
  void add(Vec3 position, Vec3 velocity, Vec3 spin, double radius, double density, int material);
  // Reorder: new particle k is old particle order[k].
  void permute(const std::vector<int32_t>& order);
  // Give back the capacity beyond the size (a fill appends one particle at
  // a time, and std::vector's doubling can leave up to twice the arrays).
  void shrink_to_fit();
  size_t bytes() const;
};

// 1 for each wall bead, 0 for the bed: the frames' "wall_layer" field.
inline std::vector<int32_t> wall_layer_flags(const Particles& p) {
  std::vector<int32_t> f(p.size(), 0);
  for (size_t i = 0; i < p.size(); ++i) f[i] = p.fixed(i) ? 1 : 0;
  return f;
}

}  // namespace drumdem
