#include "granulation/wetting.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/threads.hpp"

namespace drumdem {

PeriodicImage periodic_image(const Model& m) {
  const Vec3 len = m.domain.length();
  return PeriodicImage(m.domain.periodic, {len.x, len.y, len.z});
}

namespace {

Vec3 separation(const PeriodicImage& image, Vec3 from, Vec3 to) {
  return {image.fold(0, to.x - from.x), image.fold(1, to.y - from.y), image.fold(2, to.z - from.z)};
}

// Two unit vectors completing the spray axis to an orthonormal frame.
void cone_frame(const Vec3& axis, Vec3& e1, Vec3& e2) {
  const Vec3 helper = std::fabs(axis.z) < 0.9 ? Vec3{0.0, 0.0, 1.0} : Vec3{1.0, 0.0, 0.0};
  e1 = cross(axis, helper);
  e1 = (1.0 / norm(e1)) * e1;
  e2 = cross(axis, e1);
}

}  // namespace

ConePoint locate(const Spray& sp, const PeriodicImage& image, Vec3 x) {
  ConePoint c;
  const Vec3 d = separation(image, sp.source, x);
  c.distance = norm(d);
  c.height = dot(d, sp.axis);
  if (!(c.height > 0.0 && c.height <= sp.height)) return c;
  const double radial = norm(d - c.height * sp.axis);
  c.inside = radial <= c.height * std::tan(0.5 * sp.cone_angle);
  return c;
}

void prepare_wetting(const Model& m, State& s) {
  const size_t n = s.particles.size(), ns = m.sprays.size();
  if (ns == 0) return;
  Wetting& w = s.wetting;
  if (w.spray.size() == n && w.residence.size() == ns * n) return;
  w.spray_time.assign(n, 0.0);
  w.dry_time.assign(n, 0.0);
  w.zone_energy.assign(n, 0.0);
  w.spray.assign(n, -1);
  w.inside.assign(n, -1);
  w.residence.assign(ns * n, 0.0);
  w.passes.assign(ns * n, 0);
  s.particles.wet_surface_energy.assign(n, 0.0);
}

void spray_depths(const Spray& sp, const PeriodicImage& image, const Particles& p, std::vector<double>& depth) {
  const size_t n = p.size();
  depth.assign(n, -1.0);
  Vec3 e1, e2;
  cone_frame(sp.axis, e1, e2);
  // Grid on the tangent plane at unit distance: q = (d.e1, d.e2) / (d.axis).
  double r_min = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) r_min = std::min(r_min, p.radius[i]);
  const double q_max = std::tan(0.5 * sp.cone_angle);
  const double width = std::max(r_min / sp.slant(), q_max / 512.0);  // a bin: about a smallest radius at s_m
  const int bins = static_cast<int>(std::ceil(2.0 * q_max / width)) + 1;
  constexpr int max_reach = 24;  // bins either side a disc may cover (particles very near the source)
  std::vector<double> front(static_cast<size_t>(bins) * bins, std::numeric_limits<double>::infinity());
  std::vector<int> cell(n, -1);
  std::vector<double> qx(n), qy(n), near(n);
  auto bin_of = [&](double q) { return std::clamp(static_cast<int>(std::floor((q + q_max) / width)), 0, bins - 1); };
  // Candidates: particles whose disc may reach into the cone (up to a radius
  // beyond it), so a particle just outside still shadows those inside.
  for (size_t i = 0; i < n; ++i) {
    const Vec3 d = separation(image, sp.source, p.position(i));
    const double h = dot(d, sp.axis), r = p.radius[i];
    if (!(h > 0.0) || h > sp.height + r) continue;
    const double a = dot(d, e1) / h, b = dot(d, e2) / h, dist = norm(d);
    const double reach = r * dist / (h * h);  // the disc's radius on the plane (its radial extent)
    if (std::hypot(a, b) > q_max + reach) continue;
    qx[i] = a;
    qy[i] = b;
    near[i] = dist - r;
    const int cx = bin_of(a), cy = bin_of(b);
    cell[i] = cy * bins + cx;
    const int k = std::min(max_reach, static_cast<int>(std::ceil(reach / width)));
    for (int y = std::max(0, cy - k); y <= std::min(bins - 1, cy + k); ++y)
      for (int x = std::max(0, cx - k); x <= std::min(bins - 1, cx + k); ++x) {
        const double bx = -q_max + (x + 0.5) * width - a, by = -q_max + (y + 0.5) * width - b;
        if (bx * bx + by * by <= (reach + 0.5 * width) * (reach + 0.5 * width) || (x == cx && y == cy)) {
          double& f = front[static_cast<size_t>(y) * bins + x];
          f = std::min(f, dist - r);
        }
      }
  }
  for (size_t i = 0; i < n; ++i)
    if (cell[i] >= 0 && locate(sp, image, p.position(i)).inside)
      depth[i] = std::max(0.0, near[i] - front[static_cast<size_t>(cell[i])]);
}

void update_wetting(const Model& m, State& s, double dt) {
  const size_t ns = m.sprays.size();
  if (ns == 0) return;
  prepare_wetting(m, s);
  Particles& p = s.particles;
  Wetting& w = s.wetting;
  const int64_t n = static_cast<int64_t>(p.size());
  const PeriodicImage image = periodic_image(m);
  thread_local std::vector<std::vector<double>> depths;  // per spray, for the depth model (scratch kept warm)
  depths.resize(ns);
  std::vector<std::vector<double>>& depth = depths;  // the calling thread's, shared by the loop below
  for (size_t k = 0; k < ns; ++k)
    if (m.sprays[k].model == WettingModel::depth && m.sprays[k].on(s.time))
      spray_depths(m.sprays[k], image, p, depth[k]);
#pragma omp parallel for schedule(static) num_threads(threads_for(n))
  for (int64_t i = 0; i < n; ++i) {
    int in = -1;
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < ns; ++k) {
      const Spray& sp = m.sprays[k];
      if (!sp.on(s.time)) continue;
      const ConePoint c = locate(sp, image, p.position(i));
      if (c.inside && c.distance < best) {
        best = c.distance;
        in = static_cast<int>(k);
      }
    }
    if (in >= 0 && p.fixed(i)) in = -1;  // a wall bead of the drum is not sprayed
    if (in >= 0) {
      const Spray& sp = m.sprays[in];
      if (w.inside[i] != in) ++w.passes[in * n + i];
      w.inside[i] = in;
      w.residence[in * n + i] += dt;
      w.spray_time[i] += dt;
      w.dry_time[i] = 0.0;
      const double attenuation = sp.model == WettingModel::thesis ? std::exp(-best / sp.slant())
                                                                  : std::exp(-depth[in][i] / sp.penetration_depth);
      const double g = sp.max_energy * attenuation * (1.0 - std::exp(-w.spray_time[i] / sp.wetting_time));
      if (g > w.zone_energy[i]) {  // re-entry keeps the higher energy (thesis decision 14)
        w.zone_energy[i] = g;
        w.spray[i] = in;
      }
      p.wet_surface_energy[i] = w.zone_energy[i];
    } else {
      w.inside[i] = -1;
      if (!(w.zone_energy[i] > 0.0)) continue;
      const Spray& sp = m.sprays[w.spray[i]];
      const double drying = w.zone_energy[i] / sp.max_energy * sp.max_dry_time;  // t_ds, eq 6.3
      w.dry_time[i] += dt;
      if (w.dry_time[i] < drying) {
        p.wet_surface_energy[i] = w.zone_energy[i] * (1.0 + std::exp(-w.dry_time[i] / drying));  // eq 6.4
      } else {  // dry: it can no longer form bonds (6.2.2)
        p.wet_surface_energy[i] = 0.0;
        w.zone_energy[i] = 0.0;
        w.spray_time[i] = 0.0;
        w.dry_time[i] = 0.0;
        w.spray[i] = -1;
      }
    }
  }
}

}  // namespace drumdem
