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

void Particles::permute(const std::vector<int32_t>& order) {
  auto apply = [&](auto& v) {
    auto old = v;
    for (size_t k = 0; k < order.size(); ++k) v[k] = old[order[k]];
  };
  apply(x); apply(y); apply(z); apply(vx); apply(vy); apply(vz); apply(wx); apply(wy); apply(wz);
  apply(fx); apply(fy); apply(fz); apply(tx); apply(ty); apply(tz);
  apply(radius); apply(mass); apply(inv_mass); apply(inv_inertia); apply(wet_surface_energy); apply(material); apply(id);
}

void Particles::shrink_to_fit() {
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &radius, &mass, &inv_mass,
                  &inv_inertia, &wet_surface_energy})
    v->shrink_to_fit();
  material.shrink_to_fit();
  id.shrink_to_fit();
}

size_t Particles::bytes() const {
  size_t b = 0;
  for (const auto* v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &radius, &mass,
                        &inv_mass, &inv_inertia, &wet_surface_energy})
    b += capacity_bytes(*v);
  return b + capacity_bytes(material) + capacity_bytes(id);
}

}  // namespace drumdem
