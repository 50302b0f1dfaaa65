#include "model/model.hpp"

#include <cmath>
#include <numbers>

namespace drumdem {

double damping_ratio_from_restitution(double restitution) {
  if (restitution >= 1.0) return 0.0;
  const double l = std::log(restitution);
  return std::sqrt(5.0 / 6.0) * (-l) / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

int Model::material_index(const std::string& name) const {
  for (size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == name) return static_cast<int>(i);
  return -1;
}

void derive_yield_constants(PairParams& p) {
  if (!(p.yield_pressure > 0.0)) {
    p.yield_overlap_ratio = p.yield_force_ratio = p.plastic_compliance = 0.0;
    return;
  }
  const double pi = std::numbers::pi, E = p.effective_modulus, py = p.yield_pressure;
  // s^2 as the kernel once formed it (pi p_y / (2E*), squared), so elastic
  // contacts keep the same bits.
  const double s = pi * py / (2.0 * E);
  p.yield_overlap_ratio = s * s;
  p.yield_force_ratio = pi * pi * pi * py * py * py / (6.0 * E * E);
  p.plastic_compliance = 1.0 / (2.0 * pi * py);
}

void Model::set_pair(int a, int b, const PairParams& params) {
  const size_t m = materials.size();
  pair_params.resize(m * m);
  PairParams& ab = pair_params[static_cast<size_t>(a) * m + static_cast<size_t>(b)];
  ab = params;
  derive_yield_constants(ab);
  pair_params[static_cast<size_t>(b) * m + static_cast<size_t>(a)] = ab;
}

namespace {
// Compliances 1/E* and 1/G* a material adds to a contact (A.5, A.13); none if rigid.
double normal_compliance(const Material& m) {
  return m.rigid ? 0.0 : (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus;
}
double shear_compliance(const Material& m) { return m.rigid ? 0.0 : (2.0 - m.poisson_ratio) / m.shear_modulus(); }
}  // namespace

PairParams elastic_pair_params(const Material& a, const Material& b) {
  PairParams p;
  // Two rigid materials never touch (the scenario refuses such a pair): E* = G* = infinity.
  p.effective_modulus = 1.0 / (normal_compliance(a) + normal_compliance(b));
  p.effective_shear_modulus = 1.0 / (shear_compliance(a) + shear_compliance(b));
  p.stiffness_ratio_sqrt = std::sqrt(4.0 * p.effective_shear_modulus / p.effective_modulus);
  return p;
}

}  // namespace drumdem
