// The drum's cross-section as polygons, for pictures (render/) and ParaView
// files (io/vtk.hpp): the wall (a circle as a fine polygon, or the prism's
// N corners) and each lifter's bar, at a drum angle. The same geometry the
// contacts meet (boundary/drum_shape.hpp): facet k's plane at distance R
// with normal at drum_angle + k 2 pi / N, so corner k, between facets k and
// k + 1, lies at R / cos(pi / N) and angle drum_angle + (k + 1/2) 2 pi / N;
// lifter j's rectangle from its foot on the wall (s = 0) to its tip (s =
// height), width across, leaning by its angle.
#pragma once
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "boundary/drum_shape.hpp"
#include "model/drum.hpp"

namespace drumdem {

struct OutlinePoint {
  double x = 0.0, y = 0.0;  // m, world coordinates (the axis at the drum's centre)
};

// Points of a cylinder's wall in its outline polygon.
inline constexpr int cylinder_outline_points = 96;

// The wall, anticlockwise; not closed (the last point joins the first).
inline std::vector<OutlinePoint> drum_wall_outline(const Drum& d, double drum_angle) {
  std::vector<OutlinePoint> p;
  const int n = d.facets > 0 ? d.facets : cylinder_outline_points;
  const double pitch = 2.0 * std::numbers::pi / n;
  const double reach = d.facets > 0 ? d.radius / std::cos(0.5 * pitch) : d.radius;
  const double start = d.facets > 0 ? drum_angle + 0.5 * pitch : drum_angle;
  for (int k = 0; k < n; ++k)
    p.push_back({d.centre_x + reach * std::cos(start + k * pitch), d.centre_y + reach * std::sin(start + k * pitch)});
  return p;
}

// Lifter j's bar: foot corners on the wall side (s = from, default the foot
// on the wall), then the tip corners, anticlockwise.
inline std::array<OutlinePoint, 4> lifter_outline(const Drum& d, double drum_angle, int j, double from = 0.0) {
  const Lifters& L = d.lifters;
  const double psi = drum_angle + L.offset + j * 2.0 * std::numbers::pi / L.count;
  const double bx = d.centre_x + d.radius * std::cos(psi), by = d.centre_y + d.radius * std::sin(psi);
  const double ux = -std::cos(psi - L.angle), uy = -std::sin(psi - L.angle), vx = -uy, vy = ux;
  const double h = 0.5 * L.width;
  auto at = [&](double s, double t) { return OutlinePoint{bx + s * ux + t * vx, by + s * uy + t * vy}; };
  return {at(from, -h), at(L.height, -h), at(L.height, h), at(from, h)};
}

// How far behind its foot a lifter's drawn bar must start to meet the wall
// everywhere (the rectangle the contacts use runs on behind it: lifter_root).
inline double lifter_outline_root(const Drum& d) { return lifter_root(d); }

}  // namespace drumdem
