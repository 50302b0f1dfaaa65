#include "analysis/monitors.hpp"
#include "analysis/bed_surface.hpp"
#include "analysis/drum_numbers.hpp"
#include "sim/contact_forces.hpp"
#include "sim/step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_map>

namespace drumdem {

namespace {
// The bed: the particles without the drum's wall beads (Particles::fixed).
Particles bed_of(const Particles& all) {
  Particles p;
  for (size_t i = 0; i < all.size(); ++i) {
    if (all.fixed(i)) continue;
    p.add(all.position(i), all.velocity(i), all.spin(i), all.radius[i], 1.0, all.material[i]);
    p.mass.back() = all.mass[i];
    p.id.back() = all.id[i];
  }
  return p;
}
bool has_wall_layer(const Model& model) { return model.drum && model.drum->wall_layer.size() > 0; }
}  // namespace

Monitors measure_monitors(const Model& model, const State& s) {
  Monitors m;
  Particles bed;
  if (has_wall_layer(model)) bed = bed_of(s.particles);
  const Particles& p = has_wall_layer(model) ? bed : s.particles;
  {
    const ContactForces c = contact_forces(model, s);
    m.particle_contacts = static_cast<int64_t>(c.pairs.size());
    m.wall_contacts = static_cast<int64_t>(c.walls.size());
    m.drum_force = c.drum_force;
    m.drum_axial_torque = c.drum_axial_torque;
    m.slip = measure_wall_slip(model, s, c);
  }
  double mass = 0.0;
  Vec3 moment;
  for (size_t i = 0; i < p.size(); ++i) {
    const double v = norm(p.velocity(i));
    m.mean_speed += v;
    m.max_speed = std::max(m.max_speed, v);
    mass += p.mass[i];
    moment += p.mass[i] * p.position(i);
  }
  if (p.size() > 0) {
    m.mean_speed /= double(p.size());
    m.centre_of_mass = (1.0 / mass) * moment;
  }
  m.kinetic_energy = kinetic_energy(s);
  m.porosity = bed_porosity(model, p);
  return m;
}

WallSlip measure_wall_slip(const Model& model, const State& s, const ContactForces& c) {
  WallSlip w;
  if (!model.drum) return w;
  const Drum& drum = *model.drum;
  const Particles& p = s.particles;
  const double omega = drum.speed.speed_at(s.time - model.stage_start);
  double momentum = 0.0, inertia = 0.0;  // about the axis
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.fixed(i)) continue;  // a wall bead: the drum's
    const double dx = p.x[i] - drum.centre_x, dy = p.y[i] - drum.centre_y;
    momentum += p.mass[i] * (dx * p.vy[i] - dy * p.vx[i]);
    inertia += p.mass[i] * (dx * dx + dy * dy);
  }
  if (inertia > 0.0) w.bed_angular_velocity = momentum / inertia;
  const int32_t wall = drum_wall_index(model);
  std::vector<WallPoint> points;
  double orbit = 0.0, friction = 0.0;
  for (const WallContact& k : c.walls) {
    if (k.wall != wall) continue;
    const size_t i = static_cast<size_t>(k.particle);
    const double dx = p.x[i] - drum.centre_x, dy = p.y[i] - drum.centre_y;
    orbit += (dx * p.vy[i] - dy * p.vx[i]) / (dx * dx + dy * dy);
    friction += model.pair(p.material[i], drum.material).friction;
    points.push_back({k.point.x, k.point.y});
  }
  // On a rough wall the bed's wall shell is the particles touching its
  // beads (boundary/wall_layer.hpp), at the contact point.
  if (drum.wall_layer.size() > 0)
    for (const PairContact& k : c.pairs) {
      if (p.fixed(k.i) == p.fixed(k.j)) continue;
      const size_t i = static_cast<size_t>(p.fixed(k.i) ? k.j : k.i);
      const Vec3 to_bead = p.fixed(k.i) ? -1.0 * k.normal : k.normal;
      const double dx = p.x[i] - drum.centre_x, dy = p.y[i] - drum.centre_y;
      orbit += (dx * p.vy[i] - dy * p.vx[i]) / (dx * dx + dy * dy);
      friction += model.pair(p.material[k.i], p.material[k.j]).friction;
      const Vec3 point = p.position(i) + (p.radius[i] - 0.5 * k.overlap) * to_bead;
      points.push_back({point.x, point.y});
    }
  if (points.empty()) return w;
  const double n = double(points.size());
  if (omega != 0.0) w.wall_slip_ratio = orbit / n / omega;
  w.wall_friction = friction / n;
  // The gap that splits runs of wall contacts, as drumdem analyze's.
  double d_sum = 0.0, beds = 0.0;
  for (size_t i = 0; i < p.size(); ++i)
    if (!p.fixed(i)) d_sum += 2.0 * p.radius[i], beds += 1.0;
  const BedEnds e = bed_ends_of_points(points, drum.centre_x, drum.centre_y, omega,
                                       std::max(5.0 * std::numbers::pi / 180.0, 12.0 * (d_sum / beds) / drum.radius));
  if (!e.found) return w;
  const double eps = 0.5 * e.arc, theta = e.chord_repose_deg * std::numbers::pi / 180.0;
  w.filling_angle_deg = eps * 180.0 / std::numbers::pi;
  w.fill_fraction = fill_of_filling_angle(eps);
  w.repose_deg = e.chord_repose_deg;
  w.critical_wall_friction =
      critical_wall_friction(eps, theta, w.fill_fraction, froude_number(drum.radius, omega, norm(model.gravity)));
  return w;
}

namespace {

// Porosity over the interior cells of a grid of `cell` (m); NaN if none.
double porosity_in_cells(const Model& model, const Particles& p, double cell) {
  // 2D, or a periodic 3D slice: bin in x-y columns (through the whole period in z).
  const bool columns = model.dimension == 2 || model.domain.periodic[2];
  auto key = [&](double x, double y, double z) {
    const int64_t ix = static_cast<int64_t>(std::floor(x / cell)) + (1 << 20);
    const int64_t iy = static_cast<int64_t>(std::floor(y / cell)) + (1 << 20);
    const int64_t iz = columns ? 0 : static_cast<int64_t>(std::floor(z / cell)) + (1 << 20);
    return (ix << 42) | (iy << 21) | iz;
  };
  std::unordered_map<int64_t, double> solid;
  for (size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    const double v = model.dimension == 2 ? std::numbers::pi * r * r : 4.0 / 3.0 * std::numbers::pi * r * r * r;
    solid[key(p.x[i], p.y[i], p.z[i])] += v;
  }
  const int dz_range = columns ? 0 : 1;
  double total_solid = 0.0;
  int64_t interior = 0;
  for (const auto& [k, v] : solid) {
    bool inside = true;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -dz_range; dz <= dz_range; ++dz)
          inside = inside && solid.count(k + (int64_t(dx) << 42) + (int64_t(dy) << 21) + dz) > 0;
    if (inside) { total_solid += v; ++interior; }
  }
  if (interior == 0) return std::numeric_limits<double>::quiet_NaN();
  const double depth = model.dimension == 2 ? 1.0 : (columns ? model.domain.length().z : cell);
  const double cell_volume = cell * cell * depth;
  return 1.0 - total_solid / (double(interior) * cell_volume);
}

}  // namespace

// Cells of 3, then 2, then 1.5 largest diameters: a small bed has no interior
// cell of the largest. A bed with none even then gets the porosity of the
// box around its particles (a rough figure, but not 0).
double bed_porosity(const Model& model, const Particles& p) {
  if (p.size() == 0) return 0.0;
  const double d_max = 2.0 * *std::max_element(p.radius.begin(), p.radius.end());
  for (double factor : {3.0, 2.0, 1.5}) {
    const double phi = porosity_in_cells(model, p, factor * d_max);
    if (!std::isnan(phi)) return phi;
  }
  const bool flat = model.dimension == 2;
  Vec3 lo = p.position(0), hi = lo;
  double solid = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    lo = {std::min(lo.x, p.x[i] - r), std::min(lo.y, p.y[i] - r), std::min(lo.z, p.z[i] - r)};
    hi = {std::max(hi.x, p.x[i] + r), std::max(hi.y, p.y[i] + r), std::max(hi.z, p.z[i] + r)};
    solid += flat ? std::numbers::pi * r * r : 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  const double space = flat ? (hi.x - lo.x) * (hi.y - lo.y) : (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
  return space > 0.0 ? std::clamp(1.0 - solid / space, 0.0, 1.0) : 0.0;
}

}  // namespace drumdem
