#include "analysis/series.hpp"

#include <algorithm>
#include <cmath>

namespace drumdem {

FrameSeries frame_series(const FrameView& v) {
  const Frame& f = v.frame;
  const Particles& p = f.particles;
  FrameSeries s;
  s.time = f.time;
  s.stage = f.stage;
  s.drum_angle = f.drum_angle;
  s.drum_speed = f.drum_speed;
  s.pair_contacts = static_cast<int64_t>(f.pairs.size());
  s.wall_contacts = static_cast<int64_t>(f.walls.size());
  double mass = 0.0, r_max = 0.0;
  for (size_t i = 0; i < p.size(); ++i) r_max = std::max(r_max, p.radius[i]);
  const double shell = v.radius - 3.0 * r_max;
  s.ends = bed_ends(v);
  // The bed's surface line (the fit to its top particles), for "in flight".
  const FreeSurface surface = free_surface(v, s.ends);
  const bool line = std::isfinite(surface.angle_deg) && surface.x.size() >= 3;
  const Line fit = line ? fit_line(surface.x, surface.y) : Line{};
  const double clear = 3.0 * mean_diameter(p);  // in flight: this far above the surface line
  const auto above_surface = [&](size_t i) {
    return (p.y[i] - (fit.slope * p.x[i] + fit.intercept)) / std::sqrt(1.0 + fit.slope * fit.slope);
  };
  int64_t airborne = 0, bound = 0, bound_above = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const double speed = v.speed(i), m = p.mass[i];
    s.mean_speed += speed;
    s.max_speed = std::max(s.max_speed, speed);
    mass += m;
    s.com_x += m * p.x[i];
    s.com_y += m * p.y[i];
    s.com_z += m * p.z[i];
    const double w2 = p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i];
    s.kinetic_energy += 0.5 * m * speed * speed + 0.5 * 0.4 * m * p.radius[i] * p.radius[i] * w2;
    if (v.contacts[i] == 0 && (line ? above_surface(i) > clear : speed > 0.5 * v.wall_speed())) ++airborne;
    if (v.omega != 0.0 && v.rho(i) > shell && std::fabs(v.orbit_rate(i) / v.omega - 1.0) < 0.1) {
      ++bound;
      bound_above += v.dy(i) > 0.0;
    }
  }
  if (p.size() > 0) {
    s.mean_speed /= double(p.size());
    s.com_x /= mass;
    s.com_y /= mass;
    s.com_z /= mass;
    s.airborne_fraction = double(airborne) / double(p.size());
    s.wall_bound_fraction = double(bound) / double(p.size());
    s.above_axis_wall_fraction = double(bound_above) / double(p.size());
  }
  // Torque of the bed on the drum about its axis: the reaction -T of each
  // drum-wall and cap contact's tangential force T (on the particle) at its
  // contact point; the normal forces are radial or axial (no moment), but
  // not on a lifter's faces or a wall bead (its normal, particle to contact
  // point, is not radial): there the whole reaction's moment.
  double torque = 0.0;
  const int32_t drum0 = v.model.drum_wall();
  for (const Frame::Wall& c : f.walls) {
    if (c.wall < drum0) continue;
    Vec3 on_drum = -1.0 * c.tangential;
    if (c.wall == drum0 + 3 || c.bead) {
      const int32_t i = v.index(c.particle);
      Vec3 n = c.point - p.position(i);
      const double len = norm(n);
      if (len > 0.0) on_drum += (c.normal_force / len) * n;
    }
    torque += (c.point.x - v.cx) * on_drum.y - (c.point.y - v.cy) * on_drum.x;
  }
  s.drive_torque = -torque;
  s.drive_power = -torque * v.omega;
  s.surface_repose_deg = surface.angle_deg;
  s.surface_sagitta_ratio = surface.sagitta_ratio;
  if (!surface.index.empty()) {
    double u = 0.0;
    for (int32_t i : surface.index) {
      const double rx = p.vx[i] + v.omega * v.dy(i), ry = p.vy[i] - v.omega * v.dx(i);  // v - omega z x r
      u += std::hypot(rx, ry);
    }
    s.surface_flow_speed = u / double(surface.index.size());
  }
  return s;
}

}  // namespace drumdem
