// A spray zone (thesis 6.2, B.2.5, Table 6.2): a cone with its apex at the
// spray source, in which particles gain a "wet surface energy" (Kafui et
// al. 2008). Read-only during a stage; the particles' wetting lives in
// State::wetting, the bonds in State::bonds (granulation/).
#pragma once
#include <cmath>
#include <vector>

#include "core/vec3.hpp"

namespace drumdem {

enum class WettingModel {
  thesis,  // eq 6.1: attenuation with distance from the source, s = s_p / s_m
  depth,   // second eq 6.8 (6.4.3): attenuation with depth below the bed surface seen from the source
};

struct Spray {
  Vec3 source;                // cone apex, m
  Vec3 axis{0.0, -1.0, 0.0};  // unit vector from the source into the cone; tilt beta gives (sin b, -cos b, 0) (eq 6.7,
                              // thesis decision 8)
  double cone_angle = 0.0;    // theta_c, full angle at the apex, rad
  double height = 0.0;        // h_c, extent of the cone along its axis, m
  double max_energy = 0.0;    // gamma_wmax, J/m^2
  double dry_out_factor = 1.0;    // d_fac >= 1: dry bond energy / initial wet energy
  double max_dry_time = 0.0;      // t_dmax, s: drying period of a particle or bond at gamma_wmax (eqs 6.3, 6.5)
  double wetting_time = 1.0;      // t_w, s: time scale of eq 6.1 (1 s reproduces the thesis, thesis decision 10)
  double bond_drying_time = 1.0;  // s: time scale of eq 6.6 (1 s reproduces the thesis, thesis decision 10)
  double start = 0.0;             // s of run time: the spray is on in [start, stop)
  double stop = INFINITY;         // s
  WettingModel model = WettingModel::thesis;
  double penetration_depth = 0.0;  // d_m, m (depth model)

  // s_m = h_c / cos(theta_c / 2), the largest distance from the source in the cone (thesis decision 9).
  double slant() const { return height / std::cos(0.5 * cone_angle); }
  bool on(double time) const { return time >= start && time < stop; }
};

// The largest surface energy a bond between particles wetted by `sprays`
// can reach, J/m^2 (0 without sprays): a particle holds at most gamma_wmax
// in a zone (eqs 6.1, 6.8) and at most 2 gamma_wmax while drying (eq 6.4 at
// t_so = 0), so gamma_pair <= 2 max gamma_wmax; eq 6.6 raises a bond to
// gamma_pair d_fac, d_fac a mean over the wet particles <= max d_fac.
inline double max_bond_energy(const std::vector<Spray>& sprays) {
  double energy = 0.0, factor = 1.0;
  for (const Spray& sp : sprays) {
    energy = sp.max_energy > energy ? sp.max_energy : energy;
    factor = sp.dry_out_factor > factor ? sp.dry_out_factor : factor;
  }
  return 2.0 * energy * factor;
}

}  // namespace drumdem
