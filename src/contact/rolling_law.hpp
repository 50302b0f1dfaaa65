// Rolling resistance: a torque against the relative rolling of two bodies in
// contact, the sub-model real beads need and freely rolling spheres lack
// (Ai, Chen, Rotter and Ooi 2011, "Assessment of rolling resistance models
// in discrete element simulations"; its models A, B and C; C with
// Iwashita and Oda's (1998) spring). Per contact:
//   omega_r  relative rolling velocity: omega_1 - omega_2 less its twist
//            about the normal (a wall's omega_2 is the drum's, zero for a
//            plane), rad/s
//   R*, N    effective radius, m; the normal law's elastic force, N (>= 0)
//   M        torque on body 1 (body 2 gets -M), N m
// none             M = 0
// constant_torque  model A: M = -mu_r R* N omega_r / |omega_r|
// viscous          model B: M = -mu_v R* N |v_r| omega_r / |omega_r| with the
//                  rolling speed v_r = R* |omega_r|, i.e. -mu_v R*^2 N omega_r
//                  (mu_v in s/m)
// epsd             model C: a spring M_k += -k_r omega_r dt (kept in the
//                  contact's history, in its contact plane), capped at the
//                  full mobilisation torque mu_r R* N, with
//                  k_r = c_r k_n mu_r^2 R*^2 (Ai's c_r = 2.25 in 3D; k_n =
//                  2 E* a the normal law's tangent stiffness), and below the
//                  cap a dashpot -C_r omega_r, C_r = 2 eta_r sqrt(I_r k_r),
//                  I_r the bodies' rolling inertia about the contact
//                  (1/I_r = sum 1/(I + m R^2); a wall's is infinite); at the
//                  cap the dashpot is off (Ai's f = 0)
// Each law is a template on its number type D (core/lanes.hpp), as the
// Mindlin-Deresiewicz kernel is: D = double for one contact (walls, drum,
// the reports), D = Lanes for the pair loop's batches (contact/pair_force.hpp,
// MdBatch), with selects in place of branches, so a contact gets the same
// bits either way (tests/contact/test_lanes.cpp).
#pragma once
#include <cmath>

#include "contact/law_info.hpp"
#include "core/lanes.hpp"
#include "core/vec3.hpp"
#include "model/contact_model.hpp"
#include "state/contact_history.hpp"

namespace drumdem {

// What the rolling laws read of a contact, as D: its geometry, the normal
// law's step and the pair's rolling parameters.
template <class D>
struct RollingInput {
  V3<D> normal;         // unit, body 1 -> body 2
  V3<D> relative_spin;  // omega_1 - omega_2, rad/s
  D effective_radius;   // R*, m
  D rolling_inertia;    // I_r, kg m^2 (epsd)
  D normal_force;       // N, the normal law's elastic force (may be < 0 with adhesion), N
  D contact_radius;     // a, m (epsd)
  D modulus;            // E*, Pa (epsd)
  D friction;           // mu_r, -
  D viscosity;          // mu_v, s/m
  D stiffness;          // c_r, -
  D damping;            // eta_r, -
};

// I_r of two particles (masses m, radii r, inverse moments of inertia
// inv_i), and of a particle on a wall: 1/I_r = sum 1/(I + m r^2).
inline double pair_rolling_inertia(double m1, double r1, double inv_i1, double m2, double r2, double inv_i2) {
  const double a = m1 * r1 * r1 + 1.0 / inv_i1, b = m2 * r2 * r2 + 1.0 / inv_i2;
  return a * b / (a + b);
}
inline double wall_rolling_inertia(double m, double r, double inv_i) { return m * r * r + 1.0 / inv_i; }

namespace rolling_detail {
// omega_r: the relative spin without its twist about n.
template <class D>
inline V3<D> rolling_velocity(const RollingInput<D>& g) {
  return g.relative_spin - dot(g.relative_spin, g.normal) * g.normal;
}
// max(N, 0): the torque scales with the compressive normal force only.
template <class D>
inline D compression(const RollingInput<D>& g) {
  return select(g.normal_force < 0.0, D{}, g.normal_force);
}
}  // namespace rolling_detail

// torque<D>(in, dt, spring): the torque on body 1; `spring` is the law's
// history (the EPSD spring, N m), read and updated by the laws that keep one.
struct NoRolling {
  static constexpr LawInfo info{LawSlot::rolling, "none", "free rolling (no resistance)", {}, 0};
  template <class D>
  static V3<D> torque(const RollingInput<D>&, double, V3<D>&) {
    return V3<D>{D{}, D{}, D{}};
  }
};

struct ConstantTorqueRolling {
  static constexpr ParamSpec params[] = {
      {"rolling_friction", "-", "coefficient of rolling friction mu_r (torque mu_r R* N)", ParamRule::non_negative,
       true, [](PairParams& p, double v) { p.rolling_friction = v; }},
  };
  static constexpr LawInfo info{LawSlot::rolling, "constant_torque",
                                "constant directional torque mu_r R* N (Ai et al. 2011, model A)", params, 0};
  template <class D>
  static V3<D> torque(const RollingInput<D>& g, double, V3<D>&) {
    const V3<D> w = rolling_detail::rolling_velocity(g);
    const D speed = lane_sqrt(dot(w, w));
    const auto rolls = speed > 0.0;  // at rest: no direction, no torque
    const D size =
        -g.friction * g.effective_radius * rolling_detail::compression(g) / select(rolls, speed, lanes_of<D>(1.0));
    return select(rolls, size * w, V3<D>{});
  }
};

struct ViscousRolling {
  static constexpr ParamSpec params[] = {
      {"rolling_viscosity", "s/m", "viscous rolling coefficient mu_v (torque mu_v R* N v_r)", ParamRule::non_negative,
       true, [](PairParams& p, double v) { p.rolling_viscosity = v; }},
  };
  static constexpr LawInfo info{LawSlot::rolling, "viscous",
                                "viscous torque mu_v R* N v_r, v_r = R* |omega_r| (Ai et al. 2011, model B)", params,
                                0};
  template <class D>
  static V3<D> torque(const RollingInput<D>& g, double, V3<D>&) {
    const D r = g.effective_radius;
    return (-g.viscosity * r * r * rolling_detail::compression(g)) * rolling_detail::rolling_velocity(g);
  }
};

struct EpsdRolling {
  static constexpr ParamSpec params[] = {
      {"rolling_friction", "-", "coefficient of rolling friction mu_r (full mobilisation torque mu_r R* N)",
       ParamRule::non_negative, true, [](PairParams& p, double v) { p.rolling_friction = v; }},
      {"rolling_stiffness", "-", "c_r in the rolling stiffness k_r = c_r k_n mu_r^2 R*^2 (Ai et al.: 2.25)",
       ParamRule::positive, true, [](PairParams& p, double v) { p.rolling_stiffness = v; }},
      {"rolling_damping", "-", "rolling damping ratio eta_r (C_r = 2 eta_r sqrt(I_r k_r))", ParamRule::non_negative,
       false, [](PairParams& p, double v) { p.rolling_damping = v; }},
  };
  static constexpr LawInfo info{LawSlot::rolling, "epsd",
                                "elastic-plastic spring-dashpot (Ai et al. 2011, model C; Iwashita and Oda 1998)",
                                params, 24};
  template <class D>
  static V3<D> torque(const RollingInput<D>& g, double dt, V3<D>& spring) {
    const V3<D> w = rolling_detail::rolling_velocity(g), n = g.normal;
    const D r = g.effective_radius, mu = g.friction, zero{};
    const D k_n = 2.0 * g.modulus * g.contact_radius;
    const D k_r = g.stiffness * k_n * mu * mu * r * r;
    // The stored spring, kept in the current contact plane, plus this step's turn.
    const V3<D> s = spring - dot(spring, n) * n - (k_r * dt) * w;
    const D cap = mu * r * rolling_detail::compression(g), size = lane_sqrt(dot(s, s));
    // Fully mobilised: plastic rolling at the cap, no dashpot (Ai's f = 0).
    const auto full = size > cap;
    const V3<D> capped = select(size > 0.0, (cap / select(size > 0.0, size, lanes_of<D>(1.0))) * s, V3<D>{});
    const auto damped = (g.damping > 0.0) & (g.rolling_inertia > 0.0);
    const D c_r = 2.0 * g.damping * lane_sqrt(select(damped, g.rolling_inertia * k_r, zero));
    spring = select(full, capped, s);
    return select(full, capped, select(damped, s - c_r * w, s));
  }
};

}  // namespace drumdem
