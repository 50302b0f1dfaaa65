// The contact law of one pair of materials: which normal, tangential and
// damping laws (ids into the lists of contact/law_registry.hpp, which also
// holds each law's name, parameters, history and reach) and their compiled
// parameters (effective moduli, friction, damping ratio), so the pair loop
// only reads them.
#pragma once
#include <cstdint>

namespace drumdem {

using LawId = uint8_t;  // index of a law in its list (contact/law_registry.hpp)

// The laws a pair of materials interacts by.
struct LawChoice {
  LawId normal = 0;
  LawId tangential = 0;
  LawId damping = 0;
  LawId rolling = 0;  // 0: none (contact/rolling_law.hpp)
};

// Parameters of one material pair, compiled from the two materials and the
// [[contact]] table (contact/law_registry.cpp: make_pair_params). A law reads
// the fields it declares; the others stay zero.
struct PairParams {
  LawChoice laws;
  // The normal law may keep a contact open at overlap <= 0 (adhesion): the
  // pair loop, walls and drum then evaluate an open contact until the law
  // closes it, and the neighbour list reaches beyond touching.
  bool beyond_contact = false;
  double effective_modulus = 0.0;        // E*, Pa: 1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2 (A.5)
  double effective_shear_modulus = 0.0;  // G*, Pa: 1/G* = (2-nu1)/G1 + (2-nu2)/G2 (A.13)
  double friction = 0.0;                 // mu, -
  double yield_pressure = 0.0;           // p_y, Pa (thornton only); limiting contact pressure
  // Thornton (1997) constants of E* and p_y, set by derive_yield_constants
  // (Model::set_pair calls it), so that a contact's step does not divide by
  // pair constants: delta_y = yield_overlap_ratio R*, F_y = yield_force_ratio R*^2.
  double yield_overlap_ratio = 0.0;  // (pi p_y / (2 E*))^2, -
  double yield_force_ratio = 0.0;    // pi^3 p_y^3 / (6 E*^2), Pa
  double plastic_compliance = 0.0;   // 1 / (2 pi p_y), 1/Pa
  // JKR (normal = "jkr"): surface energy gamma of one surface, J/m^2 (the
  // work of adhesion is 2 gamma, thesis decision 5), which a contact of the
  // pair starts with; a granulation bond may change a contact's own value
  // (ContactHistory::surface_energy). max_surface_energy is the largest any
  // contact of the pair can hold (>= surface_energy): it sets how far beyond
  // touching a contact reaches, so the neighbour list keeps it listed.
  double surface_energy = 0.0;
  double max_surface_energy = 0.0;
  // Fraction of critical damping beta_c of the contact dashpots (A.19, A.26,
  // thesis decision 3). Set directly, or from a coefficient of restitution e by
  // beta_c = sqrt(5/6) * (-ln e)/sqrt(ln^2 e + pi^2) (Tsuji et al. 1992; the
  // LIGGGHTS/EDEM Hertz-Mindlin damping).
  double damping_ratio = 0.0;
  // Derived by make_pair_params(): sqrt(k_t / k_n) = sqrt(8 G* a / (2 E* a)) =
  // sqrt(4 G* / E*), so the tangential dashpot sqrt(m* k_t) follows from the
  // normal one without a second square root per contact.
  double stiffness_ratio_sqrt = 0.0;
  // Rolling resistance (contact/rolling_law.hpp).
  double rolling_friction = 0.0;   // mu_r, -: torque mu_r R* N
  double rolling_viscosity = 0.0;  // mu_v, s/m (viscous)
  double rolling_stiffness = 0.0;  // c_r, -: k_r = c_r k_n mu_r^2 R*^2 (epsd)
  double rolling_damping = 0.0;    // eta_r, - (epsd)
};

double damping_ratio_from_restitution(double restitution);

// Set the Thornton (1997) constants of p from its E* and p_y (zero while p_y
// is zero). Whatever changes either after make_pair_params calls this again;
// Model::set_pair does.
void derive_yield_constants(PairParams& p);

}  // namespace drumdem
