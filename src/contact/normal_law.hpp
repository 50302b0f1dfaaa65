// Normal contact laws as stateless kernels: overlap and history in, elastic
// normal force and contact radius out. Each law is a struct with its
// declaration (contact/law_info.hpp) and its step; the registry
// (contact/law_registry.hpp) lists them.
#pragma once
#include <cmath>
#include <numbers>

#include "contact/law_info.hpp"
#include "core/fast_math.hpp"
#include "model/contact_model.hpp"
#include "state/contact_history.hpp"

namespace drumdem {

struct NormalResult {
  double force = 0.0;           // elastic normal force N, N (> 0 repulsive; < 0 in adhesive tension)
  double contact_radius = 0.0;  // a, m
};

// Hertz: N = (4/3) E* sqrt(R*) delta^(3/2), a = sqrt(R* delta) (A.4-A.8).
// The thesis updates N by the tangent increment dN = 2 E* a d(delta) (A.9);
// we take the exact increment N(delta_new) - N(delta_old), the same law
// integrated without the O(dt) drift, so an elastic impact conserves energy.
inline NormalResult hertz_normal(double effective_modulus, double effective_radius, double overlap) {
  const double a = std::sqrt(effective_radius * overlap);
  return {4.0 / 3.0 * effective_modulus * a * overlap, a};
}

// Thornton (1997) elastic-perfectly-plastic: Hertz until the contact pressure
// reaches the limiting value p_y (at delta_y), then N = F_y + pi p_y R* (delta - delta_y);
// unloading (and reloading below delta*) is Hertzian about a flattened radius
// R_p from the plastic overlap delta_p. docs/reference-formulas.md "Thornton (1997)".
// History: max_overlap (delta*), max_force (F*).
// Inlined by force, with Thornton1997::step: the compiler called both out of
// line from the pair loop that finds the separations ahead, whose contacts
// then spilled and reloaded around the call (docs/performance.md, "The
// motion update in lanes, and calls the compiler left out of line").
[[gnu::always_inline]] inline NormalResult thornton_normal(const PairParams& p, double effective_radius, double overlap,
                                                           ContactHistory& h) {
  // delta_y = (pi p_y/(2E*))^2 R* and F_y = pi^3 p_y^3 R*^2/(6E*^2), their
  // pair constants derived once (derive_yield_constants).
  const double E = p.effective_modulus, R = effective_radius, py = p.yield_pressure;
  const double pi = std::numbers::pi;
  const double overlap_yield = p.yield_overlap_ratio * R;  // delta_y
  if (overlap <= overlap_yield && h.max_overlap <= overlap_yield) {
    // Never yielded: Hertz, loading or not; the maxima follow by selects
    // (whether this step is past the previous maximum is a coin toss).
    const NormalResult r = hertz_normal(E, R, overlap);
    const bool past = overlap >= h.max_overlap;
    h.max_overlap = past ? overlap : h.max_overlap;
    h.max_force = past ? r.force : h.max_force;
    return r;
  }
  if (overlap >= h.max_overlap) {  // loading (virgin or past the previous maximum)
    NormalResult r;
    if (overlap <= overlap_yield) {
      r = hertz_normal(E, R, overlap);
    } else {
      const double force_yield = p.yield_force_ratio * R * R;
      r.force = force_yield + pi * py * R * (overlap - overlap_yield);
      r.contact_radius = std::sqrt(R * overlap);
    }
    h.max_overlap = overlap;
    h.max_force = r.force;
    return r;
  }
  if (h.max_overlap <= overlap_yield) return hertz_normal(E, R, overlap);  // never yielded: elastic
  // Elastic unloading/reloading below delta*: Hertz about the flattened
  // radius R_p from the plastic overlap delta_p (Thornton 1997):
  //   R_p = (4E*/(3F*)) X^(3/2),  X = (2F* + F_y)/(2 pi p_y),
  //   F* = (4/3) E* sqrt(R_p) w^(3/2),  w = delta* - delta_p = (3F*/(4E*)) / sqrt(X).
  // In t = (delta - delta_p)/w = 1 + (delta - delta*) sqrt(X) 4E*/(3F*) the
  // Hertz force and radius about R_p read F = F* t^(3/2), a = sqrt(X t):
  // two square roots and one division, no powers (most contacts of a bed
  // that has yielded take this branch every step), and F = F* exactly at
  // delta*.
  const double force_yield = p.yield_force_ratio * R * R;
  const double fm = h.max_force;
  const double x = (2.0 * fm + force_yield) * p.plastic_compliance;
  const double sqrt_x = std::sqrt(x);
  const double t = 1.0 + (overlap - h.max_overlap) * sqrt_x * (4.0 * E / (3.0 * fm));
  if (t <= 0.0) return {0.0, 0.0};
  const double sqrt_t = std::sqrt(t);
  return {fm * t * sqrt_t, sqrt_x * sqrt_t};
}

// The step every normal law ends with: the increment against the stored
// force, and the new force stored.
inline NormalStep finish_normal_step(const NormalResult& nr, ContactHistory& h) {
  const double increment = nr.force - h.normal_force;
  h.normal_force = nr.force;
  return {nr.force, increment, nr.contact_radius};
}

struct Hertz {
  static constexpr LawInfo info{LawSlot::normal, "hertz", "Hertz (1882), thesis A.4-A.9", {}, 16};
  // History: normal_force, max_overlap (!= 0 marks an open contact for every law).
  static NormalStep step(const PairParams& p, const ContactGeometry& g, ContactHistory& h) {
    const NormalResult nr = hertz_normal(p.effective_modulus, g.effective_radius, g.overlap);
    if (g.overlap > h.max_overlap) h.max_overlap = g.overlap;
    return finish_normal_step(nr, h);
  }
};

struct Thornton1997 {
  static constexpr ParamSpec params[] = {
      {"yield_pressure", "Pa", "limiting contact pressure p_y (the thesis's \"yield stress\", thesis decision 6)",
       ParamRule::positive, true, [](PairParams& p, double v) { p.yield_pressure = v; }}};
  static constexpr LawInfo info{LawSlot::normal, "thornton",
                                "Thornton (1997) elastic-perfectly-plastic, limiting pressure p_y", params, 24};
  // History: normal_force, max_overlap (delta*), max_force (F*).
  [[gnu::always_inline]] static NormalStep step(const PairParams& p, const ContactGeometry& g, ContactHistory& h) {
    return finish_normal_step(thornton_normal(p, g.effective_radius, g.overlap, h), h);
  }
};

// JKR (Johnson, Kendall & Roberts 1971; thesis A.2.2, A.14-A.18, with the
// pull-off N_c = 3 pi gamma R* of thesis decision 5). In the contact radius
// at zero load a0 = (9 pi gamma R*^2 / E*)^(1/3) and x = sqrt(a / a0), A.18
// and A.17 read
//   delta R* / a0^2 = x^4 - (2/3) x,     N / N_c = 4 (x^6 - x^3).
// Under displacement control the contact separates where d(delta)/dx = 0:
// x^3 = 1/6, delta_f = -(1/2) 6^(-1/3) a0^2 / R* (= -(3/4) (pi^2 w^2 R*/E*^2)^(1/3),
// w = 2 gamma), at N = -(5/9) N_c; the largest tension on the way is N_c.
struct JkrScale {
  double a0;        // contact radius at zero load, m
  double overlap0;  // a0^2 / R*, m
  double pull_off;  // N_c = 3 pi gamma R*, N
};
inline JkrScale jkr_scale(double effective_modulus, double effective_radius, double surface_energy) {
  const double pi = std::numbers::pi, R = effective_radius;
  const double a0 = cube_root(9.0 * pi * surface_energy * R * R / effective_modulus);
  return {a0, a0 * a0 / R, 3.0 * pi * surface_energy * R};
}
// delta_f R* / a0^2 = -(1/2) 6^(-1/3).
inline constexpr double kJkrSeparation = -0.27516060407455225;
// The overlap at which an open JKR contact separates, m (< 0; 0 without adhesion).
inline double jkr_separation_overlap(double effective_modulus, double effective_radius, double surface_energy) {
  if (!(surface_energy > 0.0)) return 0.0;
  return kJkrSeparation * jkr_scale(effective_modulus, effective_radius, surface_energy).overlap0;
}
// x = sqrt(a / a0) on the stable branch (x^3 >= 1/6) for d = delta R* / a0^2:
// f(x) = x^4 - (2/3) x - d is convex and increasing there, and
// x0 = max(d, 0)^(1/4) + (2/3)^(1/3) lies above the root (expand x0^4).
// Two steps x <- (d + (2/3) x)^(1/4) keep it above and bring it close
// (square roots only), then Newton falls monotonically onto the root.
inline double jkr_root(double d) {
  d = d > kJkrSeparation ? d : kJkrSeparation;                                 // no root below: the separation point
  double x = (d > 0.0 ? std::sqrt(std::sqrt(d)) : 0.0) + 0.87358046473629886;  // (2/3)^(1/3)
  x = std::sqrt(std::sqrt(d + (2.0 / 3.0) * x));
  x = std::sqrt(std::sqrt(d + (2.0 / 3.0) * x));
  for (int k = 0; k < 100; ++k) {
    const double x3 = x * x * x;
    const double step = (x3 * x - (2.0 / 3.0) * x - d) / (4.0 * x3 - 2.0 / 3.0);
    x -= step;
    if (!(step > 1e-15 * x)) break;  // converged (or on the rounding floor)
  }
  return x;
}
inline NormalResult jkr_normal(double effective_modulus, double effective_radius, double surface_energy,
                               double overlap) {
  if (!(surface_energy > 0.0))
    return overlap > 0.0 ? hertz_normal(effective_modulus, effective_radius, overlap) : NormalResult{};
  const JkrScale s = jkr_scale(effective_modulus, effective_radius, surface_energy);
  const double x = jkr_root(overlap / s.overlap0), x3 = x * x * x;
  return {4.0 * s.pull_off * (x3 * x3 - x3), s.a0 * x * x};
}

struct Jkr {
  static constexpr ParamSpec params[] = {
      {"surface_energy", "J/m^2",
       "surface energy gamma of one surface (work of adhesion 2 gamma; thesis decision 5); 0: no adhesion until a "
       "granulation bond sets a contact's own",
       ParamRule::non_negative, true, [](PairParams& p, double v) {
         p.surface_energy = v;
         p.max_surface_energy = p.max_surface_energy > v ? p.max_surface_energy : v;
       }}};
  static constexpr LawInfo info{
      LawSlot::normal, "jkr", "JKR adhesion (Johnson, Kendall & Roberts 1971), A.14-A.19", params, 24, true, true};
  // History: normal_force, max_overlap (> 0: the contact is open), surface_energy.
  // Hysteresis: a contact forms only on touching, then holds in tension
  // until the overlap falls below delta_f of its own surface energy.
  static bool holds(const PairParams& p, const ContactGeometry& g, const ContactHistory& h) {
    if (h.max_overlap == 0.0) return g.overlap > 0.0;
    return g.overlap > jkr_separation_overlap(p.effective_modulus, g.effective_radius, h.surface_energy);
  }
  // How far beyond touching a contact of effective radius R* can stay open, m.
  static double reach(const PairParams& p, double effective_radius) {
    return -jkr_separation_overlap(p.effective_modulus, effective_radius,
                                   p.max_surface_energy > p.surface_energy ? p.max_surface_energy : p.surface_energy);
  }
  // An open contact carried from another scenario's state starts at the pair's energy.
  static void carry(const PairParams& p, ContactHistory& h) {
    if (h.max_overlap != 0.0) h.surface_energy = p.surface_energy;
  }
  static NormalStep step(const PairParams& p, const ContactGeometry& g, ContactHistory& h) {
    if (h.max_overlap == 0.0) h.surface_energy = p.surface_energy;  // a contact forms: the pair's energy
    if (g.overlap > h.max_overlap) h.max_overlap = g.overlap;
    NormalStep ns =
        finish_normal_step(jkr_normal(p.effective_modulus, g.effective_radius, h.surface_energy, g.overlap), h);
    ns.pull_off = 3.0 * std::numbers::pi * h.surface_energy * g.effective_radius;  // N_c (thesis decision 5)
    return ns;
  }
};

}  // namespace drumdem
