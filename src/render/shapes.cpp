#include "render/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "boundary/drum_outline.hpp"

namespace drumdem::render {

namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr double ambient = 0.35;  // intensity at the rim of a shaded sphere
}  // namespace

SpriteCache::~SpriteCache() {
  for (auto& [key, s] : sprites_) cairo_surface_destroy(s.surface);
}

void SpriteCache::draw(cairo_t* cr, double x, double y, double r_px, Rgb c) {
  // The sprite goes on whole pixels (pixman's fast path, no resampling); the
  // sphere is drawn into it at the quarter pixel nearest its position.
  const uint64_t eighths = static_cast<uint64_t>(std::max(1.0, std::round(8.0 * r_px)));
  const int size = static_cast<int>(std::ceil(eighths / 4.0)) + 4;  // 2 r + a margin for the phase
  const double centre = 0.5 * size;
  double left = std::floor(x - centre), top = std::floor(y - centre);
  int qx = static_cast<int>(std::lround(4.0 * (x - centre - left)));
  int qy = static_cast<int>(std::lround(4.0 * (y - centre - top)));
  if (qx == 4) qx = 0, left += 1.0;
  if (qy == 4) qy = 0, top += 1.0;
  const uint64_t key = (eighths << 28) | (uint64_t(qx) << 26) | (uint64_t(qy) << 24) | (uint64_t(c.r) << 16) |
                       (uint64_t(c.g) << 8) | c.b;
  auto it = sprites_.find(key);
  if (it == sprites_.end()) {
    const double r = eighths / 8.0;
    Sprite s;
    s.size = size;
    s.surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, s.size, s.size);
    cairo_t* g = cairo_create(s.surface);
    const double ox = centre + 0.25 * qx, oy = centre + 0.25 * qy;
    cairo_pattern_t* shade = cairo_pattern_create_radial(ox, oy, 0.0, ox, oy, r);
    // Flat over the centre, then Lambert falloff over the rest of the radius.
    const double flat = std::min(0.6, 1.5 / r);
    auto stop = [&](double at, double intensity) {
      cairo_pattern_add_color_stop_rgb(shade, at, intensity * c.r / 255.0, intensity * c.g / 255.0,
                                       intensity * c.b / 255.0);
    };
    stop(0.0, 1.0);
    for (int k = 0; k <= 10; ++k) {
      const double u = k / 10.0;
      stop(flat + (1.0 - flat) * u, ambient + (1.0 - ambient) * std::sqrt(std::max(0.0, 1.0 - u * u)));
    }
    cairo_set_source(g, shade);
    cairo_arc(g, ox, oy, r, 0.0, two_pi);
    cairo_fill(g);
    cairo_pattern_destroy(shade);
    cairo_destroy(g);
    it = sprites_.emplace(key, s).first;
  }
  const Sprite& s = it->second;
  cairo_set_source_surface(cr, s.surface, left, top);
  cairo_rectangle(cr, left, top, s.size, s.size);
  cairo_fill(cr);
}

void circle_path(cairo_t* cr, double x, double y, double r) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, x, y, r, 0.0, two_pi);
}

void arrow(cairo_t* cr, double x0, double y0, double dx, double dy, double width) {
  const double len = std::hypot(dx, dy);
  if (len < 0.5) return;
  const double ux = dx / len, uy = dy / len, head = std::min(0.45 * len, 4.0 * width);
  const double bx = x0 + dx - head * ux, by = y0 + dy - head * uy;
  cairo_set_line_width(cr, width);
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, bx, by);
  cairo_stroke(cr);
  cairo_move_to(cr, x0 + dx, y0 + dy);
  cairo_line_to(cr, bx - 0.5 * head * uy, by + 0.5 * head * ux);
  cairo_line_to(cr, bx + 0.5 * head * uy, by - 0.5 * head * ux);
  cairo_close_path(cr);
  cairo_fill(cr);
}

namespace {
double wall_width(const ImageLayout& L) { return std::max(2.0, L.size / 300.0); }
Vec3 rim_point(const Drum& d, double phi, double z) {
  return {d.centre_x + d.radius * std::cos(phi), d.centre_y + d.radius * std::sin(phi), z};
}
}  // namespace

namespace {
// The wall's outline at depth z as a closed path (px).
void wall_path(cairo_t* cr, const Drum& d, const ImageLayout& L, double angle, double z) {
  const std::vector<OutlinePoint> wall = drum_wall_outline(d, angle);
  cairo_new_sub_path(cr);
  for (const OutlinePoint& q : wall) cairo_line_to(cr, L.px(Vec3{q.x, q.y, z}), L.py(Vec3{q.x, q.y, z}));
  cairo_close_path(cr);
}
// Lifter j's bar at depth z as a closed path (px), from `from` behind its foot.
void lifter_path(cairo_t* cr, const Drum& d, const ImageLayout& L, double angle, int j, double z, double from) {
  cairo_new_sub_path(cr);
  for (const OutlinePoint& q : lifter_outline(d, angle, j, from))
    cairo_line_to(cr, L.px(Vec3{q.x, q.y, z}), L.py(Vec3{q.x, q.y, z}));
  cairo_close_path(cr);
}
// A point's depth towards the viewer against the axis, m.
double depth_of(const Drum& d, const Camera& cam, double x, double y) {
  return cam.out.x * (x - d.centre_x) + cam.out.y * (y - d.centre_y);
}
}  // namespace

void draw_drum_front(cairo_t* cr, const Model& model, const ImageLayout& L, double angle) {
  if (!model.drum) return;
  const Drum& d = *model.drum;
  const Vec3 c{d.centre_x, d.centre_y, d.z_min};
  const double w = wall_width(L), r = d.radius * L.scale;
  const double x0 = L.px(c), y0 = L.py(c);
  const bool shaped = d.facets > 0 || d.lifters.count > 0;
  if (d.lifters.count > 0) {  // the bars, filled, inside the wall only (their roots run on behind it)
    cairo_save(cr);
    cairo_new_path(cr);
    wall_path(cr, d, L, angle, d.z_min);
    cairo_clip(cr);
    set_colour(cr, wall_colour);
    cairo_new_path(cr);
    for (int j = 0; j < d.lifters.count; ++j) lifter_path(cr, d, L, angle, j, d.z_min, -lifter_outline_root(d));
    cairo_fill(cr);
    cairo_restore(cr);
  }
  set_colour(cr, wall_colour);
  cairo_set_line_width(cr, w);
  cairo_new_path(cr);
  if (shaped)
    wall_path(cr, d, L, angle, d.z_min);
  else
    circle_path(cr, x0, y0, r);
  cairo_stroke(cr);
  // Marker (thesis B.1): a triangle outside the wall pointing at the drum's angle.
  const Vec3 m = rim_point(d, angle, d.z_min);
  const double mx = L.px(m) - x0, my = L.py(m) - y0, n = std::hypot(mx, my);
  const double cs = n > 0.0 ? mx / n : 1.0, sn = n > 0.0 ? my / n : 0.0;
  const double tip = r + 0.5 * w, base = r + 0.06 * r, half = 0.03 * r;
  set_colour(cr, marker_colour);
  cairo_move_to(cr, x0 + tip * cs, y0 + tip * sn);
  cairo_line_to(cr, x0 + base * cs - half * sn, y0 + base * sn + half * cs);
  cairo_line_to(cr, x0 + base * cs + half * sn, y0 + base * sn - half * cs);
  cairo_close_path(cr);
  cairo_fill(cr);
}

// A prism or a lifter drum seen obliquely: the wall's polygon at both ends
// (far edges solid before the particles, near ones dashed after), the prism's
// corner edges along the axis, and each lifter's bar at both ends with its
// tip edges along the axis (with the far or near half, by its foot's depth).
namespace {
void draw_shaped_outline(cairo_t* cr, const Drum& d, const ImageLayout& L, double angle, bool far) {
  const Camera& cam = L.camera;
  const double z0 = d.z_min, z1 = d.z_min + d.length, w = wall_width(L);
  const std::vector<OutlinePoint> wall = drum_wall_outline(d, angle);
  const size_t n = wall.size();
  auto line = [&](OutlinePoint a, double za, OutlinePoint b, double zb) {
    cairo_move_to(cr, L.px(Vec3{a.x, a.y, za}), L.py(Vec3{a.x, a.y, za}));
    cairo_line_to(cr, L.px(Vec3{b.x, b.y, zb}), L.py(Vec3{b.x, b.y, zb}));
  };
  cairo_new_path(cr);
  for (size_t k = 0; k < n; ++k) {
    const OutlinePoint a = wall[k], b = wall[(k + 1) % n];
    const bool behind = depth_of(d, cam, 0.5 * (a.x + b.x), 0.5 * (a.y + b.y)) < 0.0;
    if (behind != far) continue;
    for (double z : {z0, z1}) line(a, z, b, z);
    if (d.facets > 0) line(a, z0, a, z1);  // the prism's corner edge
  }
  for (int j = 0; j < d.lifters.count; ++j) {
    const auto bar = lifter_outline(d, angle, j);
    const bool behind = depth_of(d, cam, 0.5 * (bar[0].x + bar[3].x), 0.5 * (bar[0].y + bar[3].y)) < 0.0;
    if (behind != far) continue;
    for (double z : {z0, z1})
      for (int e = 0; e < 3; ++e) line(bar[e], z, bar[e + 1], z);  // foot side open: it sits on the wall
    line(bar[1], z0, bar[1], z1);
    line(bar[2], z0, bar[2], z1);
  }
  if (far) {
    set_colour(cr, wall_colour);
    cairo_set_line_width(cr, w);
  } else {
    set_colour(cr, drum_back_colour);
    cairo_set_line_width(cr, 0.5 * w);
    const double dash[] = {3.0 * w, 2.0 * w};
    cairo_set_dash(cr, dash, 2, 0.0);
  }
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
  if ((depth_of(d, cam, d.centre_x + std::cos(angle), d.centre_y + std::sin(angle)) < 0.0) == far) {
    set_colour(cr, marker_colour);  // the marker line at the drum's angle (facet 0's middle)
    cairo_set_line_width(cr, w);
    const Vec3 a = rim_point(d, angle, z0), b = rim_point(d, angle, z1);
    cairo_move_to(cr, L.px(a), L.py(a));
    cairo_line_to(cr, L.px(b), L.py(b));
    cairo_stroke(cr);
  }
}
}  // namespace

void draw_drum_outline(cairo_t* cr, const Model& model, const ImageLayout& L, double angle, bool far) {
  if (!model.drum) return;
  const Drum& d = *model.drum;
  if (d.facets > 0 || d.lifters.count > 0) {
    draw_shaped_outline(cr, d, L, angle, far);
    return;
  }
  const Camera& cam = L.camera;
  const double z0 = d.z_min, z1 = d.z_min + d.length;
  // A rim point's depth against the axis is R (out.x cos phi + out.y sin phi):
  // the near half is centred on phi_v, the far half on phi_v + pi.
  const double phi_v = std::atan2(cam.out.y, cam.out.x);
  const double w = wall_width(L);
  auto arc = [&](double from, double to, double z) {
    const int n = 96;
    for (int k = 0; k <= n; ++k) {
      const Vec3 p = rim_point(d, from + (to - from) * k / n, z);
      k == 0 ? cairo_move_to(cr, L.px(p), L.py(p)) : cairo_line_to(cr, L.px(p), L.py(p));
    }
  };
  auto generator = [&](double phi) {
    const Vec3 a = rim_point(d, phi, z0), b = rim_point(d, phi, z1);
    cairo_move_to(cr, L.px(a), L.py(a));
    cairo_line_to(cr, L.px(b), L.py(b));
  };
  const double half_pi = 0.5 * std::numbers::pi;
  const bool marker_far = std::cos(angle - phi_v) < 0.0;
  cairo_new_path(cr);
  if (far) {
    set_colour(cr, wall_colour);
    cairo_set_line_width(cr, w);
    for (double z : {z0, z1}) arc(phi_v + half_pi, phi_v + 3.0 * half_pi, z);
    generator(phi_v + half_pi);
    generator(phi_v - half_pi);
    cairo_stroke(cr);
  } else {
    set_colour(cr, drum_back_colour);
    cairo_set_line_width(cr, 0.5 * w);
    const double dash[] = {3.0 * w, 2.0 * w};
    cairo_set_dash(cr, dash, 2, 0.0);
    for (double z : {z0, z1}) arc(phi_v - half_pi, phi_v + half_pi, z);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  if (marker_far == far) {  // the generator at the drum's angle
    set_colour(cr, marker_colour);
    cairo_set_line_width(cr, w);
    generator(angle);
    cairo_stroke(cr);
  }
}

void draw_plane_walls(cairo_t* cr, const Model& model, const ImageLayout& L, double time) {
  cairo_save(cr);
  cairo_rectangle(cr, 0, L.title_height, L.size, L.legend_top - L.title_height);
  cairo_clip(cr);
  set_colour(cr, wall_colour);
  cairo_set_line_width(cr, wall_width(L));
  for (const PlaneWall& w : model.walls) {
    const double nx = w.normal.x, ny = w.normal.y, n = std::hypot(nx, ny);
    if (n < 1e-6) continue;
    const Vec3 o = w.point + time * w.velocity;
    const double far = 4.0 * L.size / L.scale;
    cairo_move_to(cr, L.px(o.x - far * ny / n), L.py(o.y + far * nx / n));
    cairo_line_to(cr, L.px(o.x + far * ny / n), L.py(o.y - far * nx / n));
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

void draw_spray_cones(cairo_t* cr, const Model& model, const ImageLayout& L, double time) {
  const Camera& cam = L.camera;
  const double w = wall_width(L);
  for (const Spray& s : model.sprays) {
    // Apex at the source, axis a, half-angle alpha, a flat base at the cone's
    // height (thesis 6.2, B.2.5): base centre c, radius rho = h tan(alpha).
    const Vec3 a = (1.0 / norm(s.axis)) * s.axis;
    const double alpha = 0.5 * s.cone_angle, rho = s.height * std::tan(alpha);
    const Vec3 c = s.source + s.height * a;
    const Vec3 u0 = cross(a, std::fabs(a.z) < 0.9 ? Vec3{0.0, 0.0, 1.0} : Vec3{1.0, 0.0, 0.0});
    const Vec3 u = (1.0 / norm(u0)) * u0, v = cross(a, u);
    auto base = [&](double phi) { return c + rho * (std::cos(phi) * u + std::sin(phi) * v); };
    cairo_new_path(cr);
    const int n = 96;
    for (int k = 0; k <= n; ++k) {
      const Vec3 p = base(two_pi * k / n);
      k == 0 ? cairo_move_to(cr, L.px(p), L.py(p)) : cairo_line_to(cr, L.px(p), L.py(p));
    }
    // The silhouette: the generators where the cone's surface normal,
    // cos(alpha) e(phi) - sin(alpha) a, is perpendicular to the view:
    // A cos(phi) + B sin(phi) = tan(alpha) (out . a). None when the view
    // looks into the cone within its half-angle (the base circle is all).
    const double A = dot(cam.out, u), B = dot(cam.out, v), C = std::tan(alpha) * dot(cam.out, a);
    const double R = std::hypot(A, B);
    if (R > std::fabs(C)) {
      const double mid = std::atan2(B, A), half = std::acos(C / R);
      for (double phi : {mid - half, mid + half}) {
        const Vec3 p = base(phi);
        cairo_move_to(cr, L.px(s.source), L.py(s.source));
        cairo_line_to(cr, L.px(p), L.py(p));
      }
    }
    set_colour(cr, spray_colour);
    cairo_set_line_width(cr, w);
    // Solid while the spray is on at the picture's time, dashed while off.
    const double dash[] = {3.0 * w, 2.0 * w};
    if (!s.on(time)) cairo_set_dash(cr, dash, 2, 0.0);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
}

}  // namespace drumdem::render
