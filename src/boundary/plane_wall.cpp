#include "boundary/plane_wall.hpp"

#include "contact/pair_force.hpp"

namespace drumdem {
namespace {

// Force of plane wall w on particle i (same kernel as a pair; R* = R, m* = m).
// `active` flags a history in use: the history is read only while the
// contact is open (touching, or held beyond touching by an adhesive law).
// Returns false if the overlap exceeds the radius (the centre is behind the wall).
bool wall_contact(const Model& model, const PlaneWall& w, const Particles& p, int64_t i, double t, ContactHistory& h,
                  uint8_t& active, Vec3& f, Vec3& torque) {
  const Vec3 x = p.position(i);
  const Vec3 on_plane = w.point + t * w.velocity;
  const double r = p.radius[i];
  const double overlap = r - dot(x - on_plane, w.normal);
  if (overlap <= 0.0) {
    if (!active) return true;
    if (!model.pair(p.material[i], w.material).beyond_contact) {
      h = ContactHistory{};
      active = 0;
      return true;
    }
  }
  const Vec3 n = -w.normal;  // from the particle to the wall
  ContactGeometry g;
  g.normal = n;
  g.overlap = overlap;
  g.relative_velocity = p.velocity(i) + r * cross(p.spin(i), n) - w.velocity;
  g.effective_radius = r;
  g.effective_mass = p.mass[i];
  const PairParams& pp = model.pair(p.material[i], w.material);
  if (pp.laws.rolling != 0) {  // a plane wall does not turn
    g.relative_spin = p.spin(i);
    g.rolling_inertia = wall_rolling_inertia(p.mass[i], r, p.inv_inertia[i]);
  }
  const ContactForce c = contact_force(pp, g, model.time_step, h);
  active = c.open;
  f += c.force;
  Vec3 moment = -r * cross(n, c.tangential);  // with the rolling torque before the sum (the report's order)
  if (pp.laws.rolling != 0) moment += c.rolling;
  torque += moment;
  return overlap <= r;
}

}  // namespace

bool plane_wall_contacts(const Model& model, const Particles& p, int64_t i, double t, ContactHistory* history,
                         uint8_t* active, Vec3& f, Vec3& torque) {
  const size_t n = p.size();
  bool in_front = true;
  for (size_t w = 0; w < model.walls.size(); ++w)
    if (!wall_contact(model, model.walls[w], p, i, t, history[w * n + i], active[w * n + i], f, torque))
      in_front = false;
  return in_front;
}

}  // namespace drumdem
