// Long-run health: an undamped, frictionless Hertz bed (periodic in x and y,
// a floor, gravity) is a conservative system, and the step's semi-implicit
// (symplectic) Euler update A.34-A.38 keeps its energy within a bounded
// oscillation of order dt instead of a drift. Over 1e5 steps (about 1.6 s,
// dozens of bounces and thousands of contacts) the total energy -- kinetic,
// rotational, gravitational and the elastic energy of every contact,
// U = 8/15 E* sqrt(R*) delta^(5/2) (the integral of Hertz's force, A.4) --
// stays within the bound below of its start.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/periodic.hpp"
#include "support/beds.hpp"

namespace drumdem::test {
namespace {

// Elastic energy of a Hertz contact of overlap d, J.
double hertz_energy(double effective_modulus, double effective_radius, double d) {
  return d > 0.0 ? 8.0 / 15.0 * effective_modulus * std::sqrt(effective_radius) * std::pow(d, 2.5) : 0.0;
}

// Total energy of the bed, J (potential zero at the floor).
double total_energy(const Model& m, const State& s) {
  const Particles& p = s.particles;
  const double e_star = m.pair(0, 0).effective_modulus;
  const Vec3 len = m.domain.length();
  const PeriodicImage image(m.domain.periodic, {len.x, len.y, len.z});
  double e = kinetic_energy(s);
  for (size_t i = 0; i < p.size(); ++i) {
    e -= p.mass[i] * dot(m.gravity, p.position(i));
    e += hertz_energy(e_star, p.radius[i], p.radius[i] - p.z[i]);  // the floor z = 0
    for (size_t j = i + 1; j < p.size(); ++j) {
      const double dx = image.fold(0, p.x[j] - p.x[i]), dy = image.fold(1, p.y[j] - p.y[i]), dz = p.z[j] - p.z[i];
      const double rsum = p.radius[i] + p.radius[j];
      e += hertz_energy(e_star, p.radius[i] * p.radius[j] / rsum, rsum - std::sqrt(dx * dx + dy * dy + dz * dz));
    }
  }
  return e;
}

struct EnergyRun {
  double drift, worst, contacts;
};

// 1e5 steps of the bed at `scale` x 0.2 of the Rayleigh step. The deviation
// is sampled every 1000 steps; the drift is the mean deviation of the second
// half of the run less that of the first.
EnergyRun run_bed(double scale) {
  Bed b = periodic_gas(72);
  Model& m = b.model;
  const Material& soft = m.materials[0];
  m.set_pair(0, 0, make_pair_params(soft, soft, laws_of<Hertz, NoTangential>, 0.0, 0.0, 0.0));
  m.time_step *= scale;
  prepare(m, b.state);
  const double e0 = total_energy(m, b.state);
  const int64_t steps = 100000, every = 1000;
  EnergyRun r{0.0, 0.0, 0.0};
  for (int64_t k = 0; k < steps; k += every) {
    advance(m, b.state, every);
    r.contacts += static_cast<double>(b.state.pairs.open_contacts());
    const double dev = (total_energy(m, b.state) - e0) / e0;
    r.worst = std::max(r.worst, std::fabs(dev));
    r.drift += (k < steps / 2 ? -dev : dev) / double(steps / every / 2);
  }
  std::printf(
      "energy over %lld steps of %.3g s: E0 = %.6g J, drift %.3g, largest deviation %.3g, %.0f contacts "
      "seen at the samples\n",
      static_cast<long long>(steps), m.time_step, e0, r.drift, r.worst, r.contacts);
  return r;
}

TEST(LongRun, UndampedElasticBedKeepsItsEnergy) {
  const EnergyRun full = run_bed(1.0), half = run_bed(0.5);
  EXPECT_GT(full.contacts, 100.0);  // the bed collides: the check covers contacts, not free flight
  // Measured (docs/reliability.md): drift -6.5e-4, largest deviation 1.65e-3
  // at 0.2 of the critical step; 8.5e-6 and 9.6e-4 at 0.1.
  EXPECT_LT(std::fabs(full.drift), 1.5e-3);
  EXPECT_LT(full.worst, 3e-3);
  // An error of order dt, not a slow leak: half the step, about half the error.
  EXPECT_LT(half.worst, 0.75 * full.worst);
}

}  // namespace
}  // namespace drumdem::test
