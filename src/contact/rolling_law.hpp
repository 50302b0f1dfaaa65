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
// The torque is scalar per contact and evaluated the same way on every path
// (pair loop, lanes or not; walls; drum), so the lane form and the one-contact
// form give the same bits.
#pragma once
#include <cmath>

#include "contact/law_info.hpp"
#include "core/vec3.hpp"
#include "model/contact_model.hpp"
#include "state/contact_history.hpp"

namespace drumdem {

// What the rolling laws read of a contact besides its normal step.
struct RollingGeometry {
  Vec3 normal;              // unit, body 1 -> body 2
  Vec3 relative_spin;       // omega_1 - omega_2, rad/s
  double effective_radius;  // R*, m
  double rolling_inertia;   // I_r, kg m^2 (epsd only)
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
inline Vec3 rolling_velocity(const RollingGeometry& g) {
  return g.relative_spin - dot(g.relative_spin, g.normal) * g.normal;
}
}  // namespace rolling_detail

struct NoRolling {
  static constexpr LawInfo info{LawSlot::rolling, "none", "free rolling (no resistance)", {}, 0};
  static Vec3 torque(const PairParams&, const RollingGeometry&, const NormalStep&, double, ContactHistory&) {
    return {};
  }
};

struct ConstantTorqueRolling {
  static constexpr ParamSpec params[] = {
      {"rolling_friction", "-", "coefficient of rolling friction mu_r (torque mu_r R* N)", ParamRule::non_negative,
       true, [](PairParams& p, double v) { p.rolling_friction = v; }},
  };
  static constexpr LawInfo info{LawSlot::rolling, "constant_torque",
                                "constant directional torque mu_r R* N (Ai et al. 2011, model A)", params, 0};
  static Vec3 torque(const PairParams& p, const RollingGeometry& g, const NormalStep& ns, double, ContactHistory&) {
    const Vec3 w = rolling_detail::rolling_velocity(g);
    const double speed = norm(w);
    if (!(speed > 0.0)) return {};
    return (-p.rolling_friction * g.effective_radius * std::max(ns.force, 0.0) / speed) * w;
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
  static Vec3 torque(const PairParams& p, const RollingGeometry& g, const NormalStep& ns, double, ContactHistory&) {
    const double r = g.effective_radius;
    return (-p.rolling_viscosity * r * r * std::max(ns.force, 0.0)) * rolling_detail::rolling_velocity(g);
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
  static Vec3 torque(const PairParams& p, const RollingGeometry& g, const NormalStep& ns, double dt,
                     ContactHistory& h) {
    const Vec3 w = rolling_detail::rolling_velocity(g), n = g.normal;
    const double r = g.effective_radius, mu = p.rolling_friction;
    const double k_n = 2.0 * p.effective_modulus * ns.contact_radius;
    const double k_r = p.rolling_stiffness * k_n * mu * mu * r * r;
    // The stored spring, kept in the current contact plane, plus this step's turn.
    Vec3 spring{h.rolling[0], h.rolling[1], h.rolling[2]};
    spring = spring - dot(spring, n) * n - (k_r * dt) * w;
    const double cap = mu * r * std::max(ns.force, 0.0), size = norm(spring);
    Vec3 total = spring;
    if (size > cap) {
      spring = size > 0.0 ? (cap / size) * spring : Vec3{};  // fully mobilised: plastic rolling, no dashpot
      total = spring;
    } else if (p.rolling_damping > 0.0 && g.rolling_inertia > 0.0) {
      total = spring - (2.0 * p.rolling_damping * std::sqrt(g.rolling_inertia * k_r)) * w;
    }
    h.rolling[0] = spring.x;
    h.rolling[1] = spring.y;
    h.rolling[2] = spring.z;
    return total;
  }
};

}  // namespace drumdem
