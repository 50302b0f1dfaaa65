// Tangential contact laws as stateless kernels on the history struct.
#pragma once
#include <algorithm>
#include <cmath>

#include "core/fast_math.hpp"
#include "core/vec3.hpp"
#include "state/contact_history.hpp"

namespace drumdem {

// Thornton's incremental Mindlin-Deresiewicz scheme along one direction
// (thesis A.10-A.12 with READING-NOTES 1): T and d are signed along the
// contact's reference direction, virgin loading positive. normal_force is N
// after this step, normal_increment is Delta N, stiffness = 8 G* a.
// Returns the new T and sets theta_out (for the stiffness of the
// perpendicular part). May set flip=true: the unloading passed -T_1, the
// contact now loads the other way, and the caller reverses the direction.
[[gnu::always_inline]] inline double md_scalar_update(double T, double d, double normal_force, double normal_increment,
                               double friction, double stiffness, ContactHistory& h, double& theta_out,
                               bool& flip) {
  flip = false;
  const double mu_n = friction * normal_force;
  const double mu_dn = friction * normal_increment;
  // Path from the sign of the increment relative to the stored force.
  if (h.path == 0 && d < 0.0) { h.path = 1; h.turn_unload = T; }
  else if (h.path == 1 && d > 0.0) { h.path = 2; h.turn_reload = T; }
  else if (h.path == 2 && d < 0.0) { h.path = 1; h.turn_unload = T; }
  // Turning points follow the normal force. A.12 shifts them by -(-1)^k mu dN,
  // right for a turning point at full sliding (|T_k| = mu N) but an O(mu) drift
  // for a partly stuck one: it broke the no-slip limit (loading and unloading
  // along T = N tan(alpha) < mu N must be reversible and slip-free) and let
  // undamped oblique impacts gain energy at large mu. Scale them with N
  // instead: the same shift at |T_k| = mu N, none as mu -> infinity.
  const double previous_normal = normal_force - normal_increment;
  if (h.path != 0 && previous_normal > 0.0) {
    const double scale = normal_force / previous_normal;
    h.turn_unload *= scale;
    h.turn_reload *= scale;
  }
  // A turning point never lies beyond the force on its own path (a falling N
  // can carry it there); the reversal then restarts from T.
  if (h.path == 1 && h.turn_unload < T) h.turn_unload = T;
  if (h.path == 2 && h.turn_reload > T) h.turn_reload = T;
  double theta = 1.0;  // A.11: no new slip while the normal increase dominates
  if (std::fabs(stiffness * d) >= mu_dn && mu_n > 0.0) {
    double arg;
    if (h.path == 0) arg = 1.0 - (T + mu_dn) / mu_n;
    else if (h.path == 1) arg = 1.0 - ((h.turn_unload - T) + 2.0 * mu_dn) / (2.0 * mu_n);
    else arg = 1.0 - ((T - h.turn_reload) + 2.0 * mu_dn) / (2.0 * mu_n);
    // theta <= 1: a partly slipping contact is never stiffer than a stuck one (8 G* a).
    theta = arg >= 1.0 ? 1.0 : arg > 0.0 ? cube_root(arg) : 0.0;
  }
  const double sign_k = h.path == 1 ? -1.0 : 1.0;  // (-1)^k
  T += stiffness * theta * d + sign_k * mu_dn * (1.0 - theta);
  if (h.path == 2 && T >= h.turn_unload) h.path = 0;   // reloading rejoins the virgin curve
  if (h.path == 1 && T <= -h.turn_unload) {            // fully reversed: virgin loading the other way
    h.path = 0;
    flip = true;
  }
  theta_out = theta;
  return T;
}

// Rotate a stored in-plane vector into the current contact plane, keeping its
// magnitude (READING-NOTES 4): drop the normal component, restore the length.
inline Vec3 rotate_into_plane(Vec3 v, Vec3 n) {
  const double m2 = dot(v, v);
  if (m2 == 0.0) return v;
  const double vn = dot(v, n);
  const double x = vn * vn / m2;  // share of |v|^2 along n
  if (!(x < 1.0)) return {};      // v along n: no in-plane direction left
  return length_restore(x) * (v - vn * n);
}

// Mindlin-Deresiewicz, vectorial (READING-NOTES 4). displacement is the
// tangential displacement increment of body 1 relative to body 2 this step;
// the result is the elastic tangential force on body 2 (stored in h).
[[gnu::always_inline]] inline Vec3 mindlin_deresiewicz(Vec3 n, Vec3 displacement, double normal_force, double normal_increment,
                                double friction, double stiffness, ContactHistory& h) {
  Vec3 T = rotate_into_plane({h.tangential[0], h.tangential[1], h.tangential[2]}, n);
  Vec3 u = rotate_into_plane({h.direction[0], h.direction[1], h.direction[2]}, n);
  if (dot(u, u) == 0.0) {
    const double dd = norm(displacement);
    if (dd == 0.0) return T;
    u = (1.0 / dd) * displacement;
    h.path = 0;
  }
  double Ts = dot(T, u);
  Vec3 Tp = T - Ts * u;
  double ds = dot(displacement, u);
  const Vec3 dp = displacement - ds * u;
  if (h.path == 0 && Ts <= 0.0 && ds < 0.0) {  // virgin loading starts in the -u sense
    u = -u; Ts = -Ts; ds = -ds;
  }
  double theta;
  bool flip;
  Ts = md_scalar_update(Ts, ds, normal_force, normal_increment, friction, stiffness, h, theta, flip);
  if (flip) { u = -u; Ts = -Ts; }
  Tp += stiffness * theta * dp;
  T = Ts * u + Tp;
  const double limit = friction * normal_force, mag2 = dot(T, T);
  h.sliding = mag2 > limit * limit;
  if (h.sliding) {  // T = Ts u + Tp scales as a whole
    const double s = mag2 > 0.0 ? limit / std::sqrt(mag2) : 0.0;
    T = s * T;
    Ts *= s;
    Tp = s * Tp;
  }
  // The force turned away from u by more than 45 degrees: re-base the scheme
  // on the force direction and continue on the virgin curve from |T|.
  if (dot(Tp, Tp) > Ts * Ts && mag2 > 0.0) {
    u = (1.0 / norm(T)) * T;
    h.path = 0;
  }
  h.tangential[0] = T.x; h.tangential[1] = T.y; h.tangential[2] = T.z;
  h.direction[0] = u.x; h.direction[1] = u.y; h.direction[2] = u.z;
  return T;
}

// Linear "no-slip" Mindlin spring k_t = 8 G* a, incremental, as in the
// LIGGGHTS/EDEM Hertz-Mindlin model; the Coulomb cap is applied by the caller
// to the elastic plus damping force.
inline Vec3 mindlin_no_slip(Vec3 n, Vec3 displacement, double stiffness, ContactHistory& h) {
  Vec3 T = rotate_into_plane({h.tangential[0], h.tangential[1], h.tangential[2]}, n);
  T += stiffness * displacement;
  h.tangential[0] = T.x; h.tangential[1] = T.y; h.tangential[2] = T.z;
  return T;
}

}  // namespace drumdem
