// JKR closed forms (Johnson, Kendall & Roberts 1971; thesis A.17-A.18,
// thesis decision 5; docs/reference-formulas.md "JKR"), written from the
// dimensional relations and solved by bisection, independently of the
// kernel: shared by the JKR and the granulation bond tests.
#pragma once
#include <cmath>

#include "support/scenes.hpp"

namespace drumdem::test {

struct JkrClosedForm {
  double e_star, r_star, gamma;
  double pull_off() const { return 3 * pi * gamma * r_star; }  // N_c
  // A.18 and A.17 as functions of the contact radius a.
  double overlap_at(double a) const { return a * a / r_star - std::sqrt(4 * pi * gamma * a / e_star); }
  double force_at(double a) const {
    return 4 * e_star * a * a * a / (3 * r_star) - 4 * std::sqrt(pi * gamma * e_star * a * a * a);
  }
  // Contact radius where d(overlap)/da = 0: the displacement-controlled separation.
  double separation_radius() const {
    double lo = 0, hi = 1;  // overlap_at falls then rises: bisect on its slope
    for (int k = 0; k < 300; ++k) {
      const double mid = 0.5 * (lo + hi), h = 1e-9 * mid;
      (overlap_at(mid + h) < overlap_at(mid - h) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  double separation_overlap() const { return overlap_at(separation_radius()); }
  // The force on the stable branch (a above the separation radius) at overlap delta.
  double force(double delta) const {
    double lo = separation_radius(), hi = 1.0;
    for (int k = 0; k < 300; ++k) {
      const double mid = 0.5 * (lo + hi);
      (overlap_at(mid) < delta ? lo : hi) = mid;
    }
    return force_at(0.5 * (lo + hi));
  }
  // Reference-formulas: delta_f = -(3/4) (pi^2 w^2 R* / E*^2)^(1/3), w = 2 gamma.
  double separation_overlap_formula() const {
    const double w = 2 * gamma;
    return -0.75 * std::cbrt(pi * pi * w * w * r_star / (e_star * e_star));
  }
  // Critical sticking velocity of a sphere of mass m* (Thornton & Ning 1998).
  double sticking_velocity(double m_star) const {
    const double w = 2 * gamma;
    const double loss = 7.0922 * std::cbrt(std::pow(w, 5) * std::pow(r_star, 4) / (e_star * e_star));
    return std::sqrt(2 * loss / m_star);
  }
};

}  // namespace drumdem::test
