// Composition of a normal law, a tangential law and the dashpots into one
// contact force (thesis A.3, A.6). The law pair is a template parameter so
// the pair loop has no virtual call (DESIGN-NOTES habit 4); contact_force()
// switches once per contact between the few instantiations.
#pragma once
#include <cmath>

#include "contact/normal_law.hpp"
#include "contact/tangential_law.hpp"
#include "model/contact_model.hpp"

namespace drumdem {

// What the kernel needs to know about one contact. Body 1 is particle i, body
// 2 the other particle or the wall; normal points from body 1 to body 2.
struct ContactGeometry {
  Vec3 normal;              // unit, from body 1 to body 2
  double overlap = 0.0;     // delta = R1 + R2 - D (or R - distance to a wall), m
  Vec3 relative_velocity;   // velocity of body 1's surface minus body 2's at the contact, m/s
  double effective_radius;  // R*, m (R for a wall)
  double effective_mass;    // m*, kg (m for a wall)
};

struct ContactForce {
  Vec3 force;              // total force on body 1, N (body 2 gets the opposite)
  Vec3 tangential;         // total tangential force on body 2, N (torque: -R n x tangential on both)
  double normal = 0.0;     // total normal force, N (> 0 repulsive; the dashpot may make it < 0)
  double contact_radius = 0.0;  // a, m
};

template <NormalLaw NL, TangentialLaw TL>
inline ContactForce contact_force_of(const PairParams& p, const ContactGeometry& g, double dt, ContactHistory& h) {
  if (g.overlap <= 0.0) {
    h = ContactHistory{};
    return {};
  }
  NormalResult nr;
  if constexpr (NL == NormalLaw::hertz) {
    nr = hertz_normal(p.effective_modulus, g.effective_radius, g.overlap);
    // max_overlap != 0 marks an open contact for every law (the loops reset history on separation).
    if (g.overlap > h.max_overlap) h.max_overlap = g.overlap;
  } else {
    nr = thornton_normal(p, g.effective_radius, g.overlap, h);
  }
  const double normal_increment = nr.force - h.normal_force;
  h.normal_force = nr.force;

  const Vec3 n = g.normal;
  const double approach_rate = dot(g.relative_velocity, n);  // > 0 approaching (READING-NOTES 2)
  const Vec3 slip_rate = g.relative_velocity - approach_rate * n;
  const double a = nr.contact_radius;
  // Dashpots: 2 beta_c sqrt(m* k) times the rate (A.19, A.26, READING-NOTES 3).
  const double damping = 2.0 * p.damping_ratio;
  const double normal_stiffness = 2.0 * p.effective_modulus * a;  // A.8
  const double normal_dashpot = damping * std::sqrt(g.effective_mass * normal_stiffness);
  const double normal_total = nr.force + normal_dashpot * approach_rate;

  Vec3 tangential;
  if constexpr (TL != TangentialLaw::none) {
    const double stiffness = 8.0 * p.effective_shear_modulus * a;  // Mindlin k_t = 8 G* a
    const Vec3 displacement = dt * slip_rate;
    Vec3 elastic;
    if constexpr (TL == TangentialLaw::mindlin_deresiewicz)
      elastic = mindlin_deresiewicz(n, displacement, nr.force, normal_increment, p.friction, stiffness, h);
    else
      elastic = mindlin_no_slip(n, displacement, stiffness, h);
    // sqrt(m* k_t) = sqrt(m* k_n) sqrt(k_t / k_n)
    const Vec3 dashpot = (normal_dashpot * p.stiffness_ratio_sqrt) * slip_rate;
    tangential = elastic + dashpot;
    const double limit = p.friction * std::fabs(nr.force), mag2 = dot(tangential, tangential);
    if (mag2 > limit * limit) {
      tangential = (limit / std::sqrt(mag2)) * tangential;
      if constexpr (TL == TangentialLaw::mindlin_no_slip) {
        // Keep the spring at the sliding force less the dashpot (as LIGGGHTS does).
        const Vec3 spring = tangential - dashpot;
        h.tangential[0] = spring.x; h.tangential[1] = spring.y; h.tangential[2] = spring.z;
        h.sliding = 1;
      }
    } else if constexpr (TL == TangentialLaw::mindlin_no_slip) {
      h.sliding = 0;
    }
  }
  return {-normal_total * n - tangential, tangential, normal_total, a};
}

inline ContactForce contact_force(const PairParams& p, const ContactGeometry& g, double dt, ContactHistory& h) {
  using N = NormalLaw;
  using T = TangentialLaw;
  if (p.normal == N::hertz) {
    switch (p.tangential) {
      case T::mindlin_deresiewicz: return contact_force_of<N::hertz, T::mindlin_deresiewicz>(p, g, dt, h);
      case T::mindlin_no_slip: return contact_force_of<N::hertz, T::mindlin_no_slip>(p, g, dt, h);
      case T::none: return contact_force_of<N::hertz, T::none>(p, g, dt, h);
    }
  }
  switch (p.tangential) {
    case T::mindlin_deresiewicz: return contact_force_of<N::thornton, T::mindlin_deresiewicz>(p, g, dt, h);
    case T::mindlin_no_slip: return contact_force_of<N::thornton, T::mindlin_no_slip>(p, g, dt, h);
    case T::none: break;
  }
  return contact_force_of<N::thornton, T::none>(p, g, dt, h);
}

}  // namespace drumdem
