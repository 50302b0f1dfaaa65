#include "state/particles.hpp"

#include <numbers>

#include "state/capacity.hpp"

namespace drumdem {

void Particles::add(Vec3 p, Vec3 v, Vec3 w, double r, double density, int mat) {
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  id.push_back(static_cast<int32_t>(x.size()));
  x.push_back(p.x); y.push_back(p.y); z.push_back(p.z);
  vx.push_back(v.x); vy.push_back(v.y); vz.push_back(v.z);
  wx.push_back(w.x); wy.push_back(w.y); wz.push_back(w.z);
  fx.push_back(0); fy.push_back(0); fz.push_back(0);
  tx.push_back(0); ty.push_back(0); tz.push_back(0);
  radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * r * r));
  wet_surface_energy.push_back(0.0);
  material.push_back(mat);
}

namespace {
// f(v) for each of the particles' arrays: the one list that permute,
// shrink_to_fit and bytes share (the checkpoint keeps its own, named).
template <class P, class F>
void each_particle_array(P& p, F&& f) {
  f(p.x); f(p.y); f(p.z); f(p.vx); f(p.vy); f(p.vz); f(p.wx); f(p.wy); f(p.wz);
  f(p.fx); f(p.fy); f(p.fz); f(p.tx); f(p.ty); f(p.tz);
  f(p.radius); f(p.mass); f(p.inv_mass); f(p.inv_inertia); f(p.wet_surface_energy); f(p.material); f(p.id);
}
}  // namespace

void Particles::permute(const std::vector<int32_t>& order) {
  each_particle_array(*this, [&](auto& v) {
    auto old = v;
    for (size_t k = 0; k < order.size(); ++k) v[k] = old[order[k]];
  });
}

void Particles::shrink_to_fit() {
  each_particle_array(*this, [](auto& v) { v.shrink_to_fit(); });
}

size_t Particles::bytes() const {
  size_t b = 0;
  each_particle_array(*this, [&](const auto& v) { b += capacity_bytes(v); });
  return b;
}

}  // namespace drumdem
