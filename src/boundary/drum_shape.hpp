// The shaped drum walls: an N-sided prism in place of the cylinder, and
// lifters (straight bars along the axis, fixed to the wall, turning with the
// drum). Analytic surfaces, each met through the same kernel as a particle
// pair (boundary/drum.cpp), as the cylinder is (thesis 3.2).
//
// Prism: facet k is the plane at distance R (the drum radius is the prism's
// inscribed radius) from the axis with outward normal n_k at angle
// drum_angle + k 2 pi / N. A particle touches at most the facet whose sector
// holds its centre and the neighbour on its side of that facet's middle
// (facets are longer than two particle diameters, scenario check).
//   overlap  delta = (x - axis) . n_k + r - R,  normal n_k (particle -> wall)
// Lifter j: a bar whose foot sits on the wall at angle drum_angle + offset +
// j 2 pi / n, leaning by `angle` from the radial line (positive: its tip
// turned anticlockwise, ahead of its foot for a drum turning anticlockwise),
// `height` long from the wall inwards, `width` across. Its cross-section is
// a rectangle (continued behind the wall so that no gap opens under a
// leaning foot); the contact is with the rectangle's nearest point q:
//   overlap  delta = r - |q - x|,  normal (q - x) / |q - x|
// (a centre inside the rectangle: the nearest face, overlap r + depth).
// Both: contact point c = x + (r - delta) n, wall velocity omega z x (c -
// axis), and the normal force has a moment about the axis (it is radial only
// on the cylinder), so the drum's torque takes the whole force.
#pragma once
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/vec3.hpp"
#include "model/drum.hpp"

namespace drumdem {

// A particle's contact geometry with one shaped surface.
struct ShapeContact {
  bool candidate = false;  // a surface of this slot is near the particle
  double overlap = 0.0;    // m (> 0 touching)
  Vec3 normal;             // unit, particle -> surface
  Vec3 arm;                // contact point - axis (x-y), m
};

// History slot of facet k of an N-sided prism: adjacent facets never share
// one (even facets slot drum_wall = 0, odd ones drum_facet_odd = 3; with N
// odd the last facet, next to facet 0, drum_facet_last = 5; boundary/drum.hpp).
inline int facet_slot(int k, int n) {
  if (n % 2 == 1 && k == n - 1) return 5;
  return k % 2 == 0 ? 0 : 3;
}

// The facet of `slot` (0, 3, 5) a particle at (dx, dy) from the axis may
// touch, with its geometry.
inline ShapeContact facet_contact(const Drum& d, double drum_angle, int slot, double dx, double dy, double r) {
  ShapeContact c;
  const int n = d.facets;
  const double pitch = 2.0 * std::numbers::pi / n;
  const double u = (std::atan2(dy, dx) - drum_angle) / pitch;
  const double centre = std::round(u);
  const int near = static_cast<int>(((static_cast<long long>(centre) % n) + n) % n);
  const int side = ((u >= centre ? near + 1 : near - 1) + n) % n;
  int k = -1;
  if (facet_slot(near, n) == slot)
    k = near;
  else if (facet_slot(side, n) == slot)
    k = side;
  if (k < 0) return c;
  const double a = drum_angle + k * pitch;
  c.candidate = true;
  c.normal = {std::cos(a), std::sin(a), 0.0};
  c.overlap = dx * c.normal.x + dy * c.normal.y + r - d.radius;
  c.arm = {dx + (r - c.overlap) * c.normal.x, dy + (r - c.overlap) * c.normal.y, 0.0};
  return c;
}

// How far the lifter's rectangle runs on behind the wall from its foot, m:
// enough that no gap opens under a leaning foot or on a prism's facet.
inline double lifter_root(const Drum& d) {
  const Lifters& L = d.lifters;
  double b = 0.5 * L.width * (1.0 + std::fabs(std::tan(L.angle))) + L.width * L.width / (4.0 * d.radius);
  if (d.facets > 0) b += d.radius * (1.0 / std::cos(std::numbers::pi / d.facets) - 1.0);
  return b;
}

// Contact with lifter j (its rectangle), particle at (dx, dy) from the axis.
inline ShapeContact lifter_contact_of(const Drum& d, double drum_angle, int j, double dx, double dy, double r) {
  const Lifters& L = d.lifters;
  const double psi = drum_angle + L.offset + j * 2.0 * std::numbers::pi / L.count;
  const double bx = d.radius * std::cos(psi), by = d.radius * std::sin(psi);  // foot
  // Along the bar (inwards, leaning by L.angle) and across it.
  const double ux = -std::cos(psi - L.angle), uy = -std::sin(psi - L.angle);
  const double vx = -uy, vy = ux;
  const double s = (dx - bx) * ux + (dy - by) * uy, t = (dx - bx) * vx + (dy - by) * vy;
  const double half = 0.5 * L.width, behind = lifter_root(d);
  ShapeContact c;
  c.candidate = true;
  double qs = std::clamp(s, -behind, L.height), qt = std::clamp(t, -half, half);
  double ns, nt, overlap;    // normal in (u, v), particle -> lifter
  if (qs == s && qt == t) {  // centre inside: out through the nearest face (not the buried root)
    const double depth[3] = {L.height - s, half - t, t + half};
    int f = 0;
    for (int k = 1; k < 3; ++k)
      if (depth[k] < depth[f]) f = k;
    ns = f == 0 ? -1.0 : 0.0;
    nt = f == 1 ? -1.0 : f == 2 ? 1.0 : 0.0;
    overlap = r + depth[f];
  } else {
    const double es = qs - s, et = qt - t, dist = std::hypot(es, et);
    ns = es / dist;
    nt = et / dist;
    overlap = r - dist;
  }
  c.normal = {ns * ux + nt * vx, ns * uy + nt * vy, 0.0};
  c.overlap = overlap;
  c.arm = {dx + (r - overlap) * c.normal.x, dy + (r - overlap) * c.normal.y, 0.0};
  return c;
}

// The lifter nearest the particle among the three nearest by angle.
inline ShapeContact lifter_contact(const Drum& d, double drum_angle, double dx, double dy, double r) {
  const int n = d.lifters.count;
  const double pitch = 2.0 * std::numbers::pi / n;
  const long long near = std::llround((std::atan2(dy, dx) - drum_angle - d.lifters.offset) / pitch);
  ShapeContact best;
  for (long long k = near - 1; k <= near + 1; ++k) {
    const int j = static_cast<int>(((k % n) + n) % n);
    const ShapeContact c = lifter_contact_of(d, drum_angle, j, dx, dy, r);
    if (!best.candidate || c.overlap > best.overlap) best = c;
    if (n < 3 && k == near) break;  // one or two lifters: the nearest two suffice (no repeats)
  }
  return best;
}

}  // namespace drumdem
