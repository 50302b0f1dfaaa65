#include "boundary/drum.hpp"

#include <algorithm>

#include "boundary/drum_shape.hpp"
#include "contact/pair_force.hpp"

namespace drumdem {
namespace {

// A contact that has just opened: clear its history. The flag keeps the
// (common) no-contact path to one byte, without loads of the history.
[[maybe_unused]] inline void open_contact(ContactHistory& h, uint8_t& active) {
  if (active) {
    h = ContactHistory{};
    active = 0;
  }
}

// An open contact (active) now apart from the surface: whether it must still
// be evaluated, because its law holds it beyond touching (adhesion);
// otherwise it opens here.
inline bool held_apart(const PairParams& pp, ContactHistory& h, uint8_t& active) {
  if (pp.beyond_contact) return true;
  h = ContactHistory{};
  active = 0;
  return false;
}

// Particle against a locally plane drum surface: n from the particle to the
// surface (unit), arm = contact point - axis (x-y only), v_wall the surface
// velocity there. Same kernel as a particle pair with R* = r, m* = m.
inline void surface_contact(const PairParams& pp, Vec3 n, double overlap, Vec3 arm, Vec3 v_wall, double r, double m,
                            Vec3 v, Vec3 w, double dt, ContactHistory& h, uint8_t& active, Vec3& f, Vec3& torque,
                            DrumLoad& load, double drum_speed, double inv_inertia, bool normal_moment = false) {
  ContactGeometry g;
  g.normal = n;
  g.overlap = overlap;
  g.relative_velocity = v + r * cross(w, n) - v_wall;
  g.effective_radius = r;
  g.effective_mass = m;
  if (pp.laws.rolling != 0) {  // the drum turns at drum_speed about z
    g.relative_spin = w - Vec3{0.0, 0.0, drum_speed};
    g.rolling_inertia = wall_rolling_inertia(m, r, inv_inertia);
  }
  const ContactForce c = contact_force(pp, g, dt, h);
  active = c.open;
  f += c.force;
  // The rolling torque joins the contact's own before the sum (the report's order).
  Vec3 moment = -r * cross(n, c.tangential);
  if (pp.laws.rolling != 0) moment += c.rolling;
  torque += moment;
  load.fx -= c.force.x;
  load.fy -= c.force.y;
  load.fz -= c.force.z;
  // Torque about the axis of the reaction -c.force at the contact point. The
  // normal part is radial (wall) or axial (caps) and has no moment, so only
  // the tangential force on the drum (c.tangential) contributes.
  // On a facet or a lifter the normal force has a moment too: the whole
  // reaction -c.force at the contact point. The drum takes the opposite of
  // the rolling torque.
  double axial =
      normal_moment ? -(arm.x * c.force.y - arm.y * c.force.x) : arm.x * c.tangential.y - arm.y * c.tangential.x;
  if (pp.laws.rolling != 0) axial -= c.rolling.z;
  load.axial_torque += axial;
}

// A facet or lifter contact (boundary/drum_shape.hpp), evaluated while
// touching or while its law holds it open; a slot with no surface near opens.
inline void shape_contact(const PairParams& pp, const ShapeContact& g, double drum_speed, double r, double m, Vec3 v,
                          Vec3 w, double dt, ContactHistory& h, uint8_t& active, Vec3& f, Vec3& torque, DrumLoad& load,
                          double inv_inertia) {
  if (!g.candidate) {  // no surface of this slot near: the contact has opened
    if (active) h = ContactHistory{}, active = 0;
    return;
  }
  if (!(g.overlap > 0.0 || (active && held_apart(pp, h, active)))) return;
  const Vec3 v_wall{-drum_speed * g.arm.y, drum_speed * g.arm.x, 0.0};
  surface_contact(pp, g.normal, g.overlap, g.arm, v_wall, r, m, v, w, dt, h, active, f, torque, load, drum_speed,
                  inv_inertia, true);
}

}  // namespace

double drum_angle_increment(const SpeedSchedule& schedule, double t0, double t1) {
  if (t1 < t0) return -drum_angle_increment(schedule, t1, t0);
  const auto& pts = schedule.points;
  // The speed is linear between breakpoints (constant outside), so over each
  // piece of [t0, t1] cut at the breakpoints the midpoint rule is exact (and,
  // unlike the end points, the midpoint is never on a step).
  double angle = 0.0, a = t0;
  for (size_t k = 0; k <= pts.size() && a < t1; ++k) {
    const double b = k < pts.size() ? std::min(t1, std::max(a, pts[k].time)) : t1;
    if (b > a) angle += schedule.speed_at(0.5 * (a + b)) * (b - a);
    a = b;
  }
  return angle;
}

void drum_contacts(const Model& model, const Drum& drum, double drum_speed, double drum_angle, const Particles& p,
                   int64_t i, double dt, ContactHistory* h, uint8_t* active, Vec3& f, Vec3& torque, DrumLoad& load) {
  const bool shaped = drum_slots(drum) > drum_contact_count;
  // The load is zero already unless a contact was live at the last step.
  if (active[drum_wall] | active[drum_lower_cap] | active[drum_upper_cap] |
      (shaped && (active[drum_facet_odd] | active[drum_lifter] | active[drum_facet_last])))
    load = DrumLoad{};
  const double r = p.radius[i];
  const double dx = p.x[i] - drum.centre_x, dy = p.y[i] - drum.centre_y;
  const double rho2 = dx * dx + dy * dy;
  const double reach = drum.radius - r;  // the wall is touched once rho > R - r
  const int mi = p.material[i];

  if (drum.facets > 0) {  // prism: its facets in their slots
    const PairParams& pp = model.pair(mi, drum.material);
    for (int slot : {int(drum_wall), int(drum_facet_odd), int(drum_facet_last)})
      if (slot != drum_facet_last || drum.facets % 2 == 1)
        shape_contact(pp, facet_contact(drum, drum_angle, slot, dx, dy, r), drum_speed, r, p.mass[i], p.velocity(i),
                      p.spin(i), dt, h[slot], active[slot], f, torque, load, p.inv_inertia[i]);
  } else if (rho2 > reach * reach || reach < 0.0 ||
             (active[drum_wall] && held_apart(model.pair(mi, drum.material), h[drum_wall], active[drum_wall]))) {
    const double rho = std::sqrt(rho2);
    const Vec3 n = rho > 0.0 ? Vec3{dx / rho, dy / rho, 0.0} : Vec3{1.0, 0.0, 0.0};
    const double R = drum.radius;
    const Vec3 arm{R * n.x, R * n.y, 0.0};
    const Vec3 v_wall{-drum_speed * arm.y, drum_speed * arm.x, 0.0};
    surface_contact(model.pair(mi, drum.material), n, rho + r - R, arm, v_wall, r, p.mass[i], p.velocity(i), p.spin(i),
                    dt, h[drum_wall], active[drum_wall], f, torque, load, drum_speed, p.inv_inertia[i]);
  }

  if (drum_has_caps(model, drum)) {
    const double z = p.z[i], z_lower = drum.z_min, z_upper = drum.z_min + drum.length;
    const Vec3 arm{dx, dy, 0.0};
    const Vec3 v_cap{-drum_speed * dy, drum_speed * dx, 0.0};
    if (z - z_lower < r || (active[drum_lower_cap] &&
                            held_apart(model.pair(mi, drum.cap_material), h[drum_lower_cap], active[drum_lower_cap])))
      surface_contact(model.pair(mi, drum.cap_material), {0.0, 0.0, -1.0}, r - (z - z_lower), arm, v_cap, r, p.mass[i],
                      p.velocity(i), p.spin(i), dt, h[drum_lower_cap], active[drum_lower_cap], f, torque, load,
                      drum_speed, p.inv_inertia[i]);
    if (z_upper - z < r || (active[drum_upper_cap] &&
                            held_apart(model.pair(mi, drum.cap_material), h[drum_upper_cap], active[drum_upper_cap])))
      surface_contact(model.pair(mi, drum.cap_material), {0.0, 0.0, 1.0}, r - (z_upper - z), arm, v_cap, r, p.mass[i],
                      p.velocity(i), p.spin(i), dt, h[drum_upper_cap], active[drum_upper_cap], f, torque, load,
                      drum_speed, p.inv_inertia[i]);
  }
  if (drum.lifters.count > 0)
    shape_contact(model.pair(mi, drum.material), lifter_contact(drum, drum_angle, dx, dy, r), drum_speed, r, p.mass[i],
                  p.velocity(i), p.spin(i), dt, h[drum_lifter], active[drum_lifter], f, torque, load, p.inv_inertia[i]);
}

}  // namespace drumdem
