#include "sim/diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <string>

#include "core/error.hpp"
#include "core/periodic.hpp"

namespace drumdem {
namespace {

// The deepest contact of particle i: overlap (m) and what it touches.
struct Deepest {
  double overlap = 0.0;
  std::string with;
};

Deepest deepest_contact(const Model& m, const State& s, int64_t i) {
  const Particles& p = s.particles;
  const Vec3 len = m.domain.length();
  const PeriodicImage image(m.domain.periodic, {len.x, len.y, len.z});
  Deepest d;
  const PairList& L = s.pairs;
  const auto consider = [&](int64_t j) {
    const double dx = image.fold(0, p.x[j] - p.x[i]), dy = image.fold(1, p.y[j] - p.y[i]),
                 dz = image.fold(2, p.z[j] - p.z[i]);
    const double overlap = p.radius[i] + p.radius[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
    if (overlap > d.overlap) d = {overlap, fmt::format("particle {}", p.id[j])};
  };
  if (L.start.size() == p.size() + 1) {
    for (int64_t sl = L.start[i]; sl < L.start[i + 1]; ++sl) consider(L.partner[sl]);
    // Pairs where i is the partner: owners in earlier force blocks through
    // the reverse index, those in i's own block by their slots.
    if (L.reverse_start.size() == p.size() + 1)
      for (int64_t q = L.reverse_start[i]; q < L.reverse_start[i + 1]; ++q)
        consider(std::upper_bound(L.start.begin(), L.start.end(), L.reverse_slot[q]) - L.start.begin() - 1);
    const int64_t block = std::max<int64_t>(1, L.force_block);
    for (int64_t o = i - i % block; o < i; ++o)
      if (L.find(static_cast<int32_t>(o), static_cast<int32_t>(i)) >= 0) consider(o);
  }
  for (size_t w = 0; w < m.walls.size(); ++w) {
    const PlaneWall& pw = m.walls[w];
    const double overlap = p.radius[i] - dot(p.position(i) - (pw.point + s.time * pw.velocity), pw.normal);
    if (overlap > d.overlap) d = {overlap, fmt::format("wall {}", w)};
  }
  if (m.drum) {
    const double rho = std::hypot(p.x[i] - m.drum->centre_x, p.y[i] - m.drum->centre_y);
    const double overlap = rho + p.radius[i] - m.drum->radius;
    if (overlap > d.overlap) d = {overlap, "the drum wall"};
  }
  return d;
}

std::string step_words(const Model& m) {
  if (m.critical_time_step > 0.0)
    return fmt::format("time step {:.3g} s ({:.3g} of the critical {:.3g} s)", m.time_step,
                       m.time_step / m.critical_time_step, m.critical_time_step);
  return fmt::format("time step {:.3g} s", m.time_step);
}

// The likely cause, from the particle's speed before the step, the change the
// step made, the deepest overlap and the step against the critical one.
std::string likely_cause(const Model& m, const State& s, int64_t i, Fault fault, Vec3 v0, const Deepest& deep) {
  const Particles& p = s.particles;
  const double r = p.radius[i], dt = m.time_step;
  const double speed0 = norm(v0);
  if (m.critical_time_step > 0.0 && dt > m.critical_time_step)
    return fmt::format("the {} is above the critical step (allow_supercritical_time_step): contacts gain energy "
                       "every step until they blow up; lower time_step",
                       step_words(m));
  if (std::isfinite(speed0) && speed0 * dt > 0.5 * r)
    return fmt::format("its speed {:.3g} m/s before the step carries it {:.2g} radii per step: the initial or "
                       "imposed speed is too high for the {} (a particle must move much less than its radius per "
                       "step)",
                       speed0, speed0 * dt / r, step_words(m));
  if (fault == Fault::deep_overlap || deep.overlap > 0.5 * r)
    return fmt::format("the contact with {} overlaps by {:.3g} m ({:.2g} of its radius): an impact too fast for the "
                       "contact stiffness at the {}, or particles overlapping at the start",
                       deep.with, deep.overlap, deep.overlap / r, step_words(m));
  return fmt::format("a contact force too large for the {} (the contact stiffness needs a shorter step), or "
                     "particles overlapping at the start",
                     step_words(m));
}

}  // namespace

void report_fault(const Model& m, const State& s, int64_t i, Fault fault, Vec3 v0) {
  const Particles& p = s.particles;
  const Vec3 x = p.position(i), v = p.velocity(i);
  const Deepest deep = is_finite(x) ? deepest_contact(m, s, i) : Deepest{};
  const std::string where = fmt::format("at ({:.6g}, {:.6g}, {:.6g}) m, velocity ({:.6g}, {:.6g}, {:.6g}) m/s, at step "
                                        "{} (t = {:.9g} s)",
                                        x.x, x.y, x.z, v.x, v.y, v.z, s.step, s.time);
  const std::string cause = likely_cause(m, s, i, fault, v0, deep);
  switch (fault) {
    case Fault::escaped: {
      const Drum& d = *m.drum;
      throw Error(fmt::format("particle {} escaped the drum: {}, {:.6g} m from the axis (drum radius {} m); likely "
                              "cause: {}",
                              p.id[i], where, std::hypot(x.x - d.centre_x, x.y - d.centre_y), d.radius, cause));
    }
    case Fault::deep_overlap:
      throw Error(fmt::format("unstable run: particle {} overlaps {} by {:.3g} m, more than its radius {:.3g} m, {}; "
                              "likely cause: {}",
                              p.id[i], deep.with, deep.overlap, p.radius[i], where, cause));
    case Fault::jump:
      break;
  }
  throw Error(fmt::format("unstable run: particle {} {} {}; likely cause: {}", p.id[i],
                          is_finite(x) && is_finite(v) && std::isfinite(p.wx[i] + p.wy[i] + p.wz[i])
                              ? "moved more than its radius in one step"
                              : "has a non-finite value",
                          where, cause));
}

}  // namespace drumdem
