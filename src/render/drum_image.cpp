#include "render/drum_image.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <numeric>

#include "boundary/drum.hpp"
#include "core/error.hpp"
#include "render/colouring.hpp"
#include "render/shapes.hpp"
#include "render/subset.hpp"

namespace drumdem {

using namespace render;

std::optional<RenderStyle> parse_render_style(std::string_view name) {
  for (const auto& s : render_style_names)
    if (s.name == name) return s.style;
  return std::nullopt;
}

std::string_view render_style_name(RenderStyle style) {
  for (const auto& s : render_style_names)
    if (s.style == style) return s.name;
  return "?";
}

std::string render_style_list() {
  std::string s;
  for (const auto& n : render_style_names) s += fmt::format("{}{}", s.empty() ? "" : ", ", n.name);
  return s;
}

bool is_disc_style(RenderStyle s) {
  return s == RenderStyle::cir || s == RenderStyle::cvel || s == RenderStyle::ctvel || s == RenderStyle::crvel ||
         s == RenderStyle::spin || s == RenderStyle::sphere;
}
bool is_arrow_style(RenderStyle s) { return s == RenderStyle::vel || s == RenderStyle::tvel || s == RenderStyle::rvel; }

ImageLayout image_layout(const Model& model, const Particles& p, int size, const Camera& camera,
                         const std::vector<uint8_t>& shown, int title_lines) {
  ImageLayout L;
  L.size = size;
  L.camera = camera;
  L.title_height = std::round((title_lines > 1 ? 0.08 : 0.05) * size);
  L.legend_top = size - std::round(0.11 * size);
  const double area = L.legend_top - L.title_height;
  L.cx_px = 0.5 * size;
  L.cy_px = L.title_height + 0.5 * area;
  double half = 0.0;
  if (model.drum && camera.along_axis()) {
    const Vec3 c{model.drum->centre_x, model.drum->centre_y, 0.0};
    L.cx = camera.sx(c);
    L.cy = camera.sy(c);
    const Drum& d = *model.drum;  // a prism's corners reach R / cos(pi / N)
    half = 1.08 * (d.facets > 0 ? d.radius / std::cos(std::numbers::pi / d.facets) : d.radius);
  } else {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    auto take = [&](Vec3 q, double r) {
      x0 = std::min(x0, camera.sx(q) - r), x1 = std::max(x1, camera.sx(q) + r);
      y0 = std::min(y0, camera.sy(q) - r), y1 = std::max(y1, camera.sy(q) + r);
    };
    if (model.drum) {
      const Drum& d = *model.drum;
      const double reach = d.facets > 0 ? d.radius / std::cos(std::numbers::pi / d.facets) : d.radius;
      for (int k = 0; k < 72; ++k) {
        const double phi = 2.0 * std::numbers::pi * k / 72.0;
        for (double z : {d.z_min, d.z_min + d.length})
          take({d.centre_x + reach * std::cos(phi), d.centre_y + reach * std::sin(phi), z}, 0.0);
      }
    }
    for (size_t i = 0; i < p.size(); ++i)
      if (shown.empty() || shown[i]) take(p.position(i), p.radius[i]);
    if (x1 >= x0) {
      L.cx = 0.5 * (x0 + x1);
      L.cy = 0.5 * (y0 + y1);
      half = (model.drum ? 0.54 : 0.55) * std::max(x1 - x0, y1 - y0);
    }
  }
  if (!(half > 0.0) || !std::isfinite(half)) half = 1.0;
  L.scale = 0.5 * area / half;
  return L;
}

Image::Image(int size) : s_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, size, size)), size_(size) {}
Image::~Image() {
  if (s_) cairo_surface_destroy(s_);
}
Image::Image(Image&& o) noexcept : s_(o.s_), size_(o.size_) { o.s_ = nullptr; }
Image& Image::operator=(Image&& o) noexcept {
  std::swap(s_, o.s_);
  std::swap(size_, o.size_);
  return *this;
}
const unsigned char* Image::data() const {
  cairo_surface_flush(s_);
  return cairo_image_surface_get_data(s_);
}
int Image::stride() const { return cairo_image_surface_get_stride(s_); }
void Image::write_png(const std::filesystem::path& png) const {
  cairo_surface_flush(s_);
  const cairo_status_t status = cairo_surface_write_to_png(s_, png.c_str());
  if (status != CAIRO_STATUS_SUCCESS)
    throw Error(fmt::format("{}: cannot write the image: {}", png.string(), cairo_status_to_string(status)));
}

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// The reference drum speed (signed, rad/s): the option, else the drum's speed
// now, else its schedule's largest in magnitude.
double reference_omega(const Model& model, const RenderOptions& o, double speed_now) {
  if (o.reference_speed != 0.0) return o.reference_speed;
  if (!model.drum) return 0.0;
  double omega = speed_now;
  if (omega == 0.0)
    for (const auto& pt : model.drum->speed.points)
      if (std::fabs(pt.speed) > std::fabs(omega)) omega = pt.speed;
  return omega;
}

void check_options(const Model& model, const RenderOptions& o) {
  if (o.size < 16 || o.size > 16384) throw Error(fmt::format("image size {} px is outside 16-16384", o.size));
  const Camera cam = camera_of(o.view);
  const std::string style(render_style_name(o.style));
  if (!is_disc_style(o.style) && !(cam.along_axis() && cam.out.z > 0.0))
    throw Error(
        fmt::format("--style {} draws the cross-section: --view front only (in other views: cir, cvel, "
                    "ctvel, crvel, spin or sphere)",
                    style));
  if (!o.colour_by.empty() && !is_disc_style(o.style))
    throw Error(
        fmt::format("--color-by colours discs: --style cir, cvel, ctvel, crvel, spin or sphere (not {})", style));
  if (o.colour_map && o.style == RenderStyle::cir && o.colour_by.empty())
    throw Error("--colormap needs a field: cir colours by size class (add --color-by FIELD)");
  if (o.colour_map && o.style == RenderStyle::cnd) throw Error("--colormap: cnd has no colour map");
  if (o.range &&
      (!(o.range->second > o.range->first) || !std::isfinite(o.range->first) || !std::isfinite(o.range->second)))
    throw Error(fmt::format("--range {}:{}: the upper end must be above the lower", o.range->first, o.range->second));
  if (o.range && o.colour_map && is_banded(*o.colour_map))
    throw Error(
        fmt::format("--range is for continuous maps (viridis, coolwarm), not {}", colour_map_name(*o.colour_map)));
  if (o.slab < 0.0 || !std::isfinite(o.slab)) throw Error(fmt::format("--slab {}: must be > 0 (m)", o.slab));
  if (o.slab > 0.0 && model.dimension == 2) throw Error("--slab: a 2D run has no axial extent");
}

void draw_contacts(cairo_t* cr, const Picture& pic, const std::vector<uint8_t>& shown, const ImageLayout& L,
                   double mean_radius_px, double& mean, double& largest, size_t& count) {
  mean = 0.0;
  largest = 0.0;
  count = 0;
  auto visible = [&](const ContactLine& c) { return shown[c.i] && (c.j < 0 || shown[c.j]); };
  for (const ContactLine& c : pic.contacts) {
    if (!visible(c)) continue;
    mean += std::max(c.normal_force, 0.0);
    largest = std::max(largest, c.normal_force);
    ++count;
  }
  if (count > 0) mean /= double(count);
  const double widest = std::max(1.0, 0.5 * mean_radius_px);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const ContactLine& c : pic.contacts) {
    if (!visible(c)) continue;
    const double f = std::max(c.normal_force, 0.0);
    cairo_set_line_width(cr, std::max(0.75, largest > 0.0 ? widest * f / largest : 0.75));
    set_colour(cr, f < mean ? weak_force_colour : strong_force_colour);
    const Particles& p = pic.particles;
    cairo_move_to(cr, L.px(p.x[c.i]), L.py(p.y[c.i]));
    cairo_line_to(cr, L.px(c.to.x), L.py(c.to.y));
    cairo_stroke(cr);
  }
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

}  // namespace

namespace {

FieldFrame field_frame(const Model& model, double omega) {
  FieldFrame frame;
  if (model.drum)
    frame = {model.drum->centre_x, model.drum->centre_y, omega,
             model.drum->radius,   model.drum->z_min,    model.dimension == 3 ? model.drum->length : 0.0};
  return frame;
}

// Which particles are shown: the subset, within the slab; `selection` says so.
std::vector<uint8_t> shown_particles(const Model& model, const Particles& p, const FieldTable& fields,
                                     const RenderOptions& o, std::string& selection) {
  std::vector<uint8_t> shown(p.size(), 1);
  selection.clear();
  if (!o.subset.empty()) {
    shown = Subset::parse(o.subset).select(fields);
    selection = fmt::format("subset '{}'", o.subset);
  }
  if (o.slab > 0.0) {
    double centre = 0.0;
    if (o.slab_centre) {
      centre = *o.slab_centre;
    } else if (model.drum && model.drum->length > 0.0) {
      centre = model.drum->z_min + 0.5 * model.drum->length;
    } else if (p.size() > 0) {
      const auto [lo, hi] = std::minmax_element(p.z.begin(), p.z.end());
      centre = 0.5 * (*lo + *hi);
    }
    for (size_t i = 0; i < p.size(); ++i)
      if (std::fabs(p.z[i] - centre) > 0.5 * o.slab) shown[i] = 0;
    selection = fmt::format("slab {} mm about z = {} mm{}{}", short_number(1e3 * o.slab), short_number(1e3 * centre),
                            selection.empty() ? "" : "; ", selection);
  }
  return shown;
}

}  // namespace

bool uses_continuous_map(const RenderOptions& o) {
  if (!is_disc_style(o.style)) return false;
  if (o.colour_map) return !is_banded(*o.colour_map);
  return !o.colour_by.empty();
}

std::optional<FieldRange> colour_field_range(const Model& model, const Picture& pic, const RenderOptions& o) {
  if (!uses_continuous_map(o)) return std::nullopt;
  check_options(model, o);
  const Particles& p = pic.particles;
  const FieldTable fields(p, pic.fields, field_frame(model, reference_omega(model, o, pic.drum_speed)));
  std::string selection;
  const std::vector<uint8_t> shown = shown_particles(model, p, fields, o, selection);
  const std::string name = o.colour_by.empty() ? colour_field_name(o.style) : o.colour_by;
  const std::vector<double> v = fields.values(name);
  std::optional<FieldRange> r;
  for (size_t i = 0; i < p.size(); ++i) {
    if (!shown[i] || !std::isfinite(v[i])) continue;
    if (!r) r = FieldRange{v[i], v[i], fields.find(name)->is_signed};
    r->lo = std::min(r->lo, v[i]);
    r->hi = std::max(r->hi, v[i]);
  }
  return r;
}

Image render_image(const Model& model, const Picture& pic, const RenderOptions& o, SpriteCache* sprites) {
  check_options(model, o);
  const Particles& p = pic.particles;
  const Camera cam = camera_of(o.view);
  const RenderStyle st = o.style;
  const double omega = reference_omega(model, o, pic.drum_speed);
  const double omega_now = pic.drum_speed;
  const FieldTable fields(p, pic.fields, field_frame(model, omega));
  std::string selection;
  const std::vector<uint8_t> shown = shown_particles(model, p, fields, o, selection);
  const size_t count = static_cast<size_t>(std::count(shown.begin(), shown.end(), uint8_t(1)));
  const ImageLayout L = image_layout(model, p, o.size, cam, shown, selection.empty() ? 1 : 2);
  const double S = o.size;
  const double axis_x = model.drum ? model.drum->centre_x : L.cx, axis_y = model.drum ? model.drum->centre_y : L.cy;

  Colouring colouring;
  ArrowField arrows;
  if (is_arrow_style(st)) {
    arrows = arrows_of(st, o, fields, p, shown, omega, model.drum ? model.drum->radius : 0.0, axis_x, axis_y);
    colouring = arrows.colouring;
  } else if (st != RenderStyle::cnd) {
    colouring = colouring_of(st, o, fields, p, shown, omega, model.drum ? model.drum->radius : 0.0);
  }

  // The beads of a rough wall layer (a frame's wall_layer field, or in a
  // state the fixed particles, inverse mass 0) turn with the drum: drawn in
  // their own colour in the disc styles, not in the field's.
  if (is_disc_style(st) && colouring.colour.size() == p.size()) {
    const StoredField* layer = nullptr;
    for (const StoredField& f : pic.fields)
      if (f.name == "wall_layer" && f.columns == 1 && f.values.size() == p.size()) layer = &f;
    const bool fixed = p.inv_mass.size() == p.size();
    for (size_t i = 0; i < p.size(); ++i)
      if ((layer && layer->values[i] == 1.0) || (fixed && p.inv_mass[i] == 0.0))
        colouring.colour[i] = wall_layer_colour;
  }

  Image image(o.size);
  cairo_t* cr = cairo_create(image.surface());
  set_colour(cr, background);
  cairo_paint(cr);

  // Far to near; ties by index, so the order is the same on every run.
  std::vector<size_t> order;
  order.reserve(count);
  std::vector<double> depth(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    depth[i] = cam.depth(p.position(i));
    if (shown[i]) order.push_back(i);
  }
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return depth[a] < depth[b] || (depth[a] == depth[b] && a < b); });
  double mean_radius_px = 0.0;
  for (size_t i : order) mean_radius_px += p.radius[i] * L.scale;
  if (!order.empty()) mean_radius_px /= double(order.size());

  const bool front = cam.along_axis();
  if (front && cam.out.z > 0.0) draw_plane_walls(cr, model, L, pic.time);
  if (!front) draw_drum_outline(cr, model, L, pic.drum_angle, true);
  const bool shaded = model.dimension == 3 || !front;
  SpriteCache local;
  SpriteCache& cache = sprites ? *sprites : local;
  if (is_disc_style(st)) {
    for (size_t i : order) {
      const double rpx = p.radius[i] * L.scale, x = L.px(p.position(i)), y = L.py(p.position(i));
      if (shaded) {
        cache.draw(cr, x, y, rpx, colouring.colour[i]);
        continue;
      }
      circle_path(cr, x, y, rpx);
      set_colour(cr, colouring.colour[i]);
      cairo_fill_preserve(cr);
      set_colour(cr, outline_colour);
      cairo_set_line_width(cr, std::clamp(0.06 * rpx, 0.5, 1.5));
      cairo_stroke(cr);
    }
  } else {  // faint outlines under the arrows or the contact lines
    for (size_t i : order) circle_path(cr, L.px(p.x[i]), L.py(p.y[i]), p.radius[i] * L.scale);
    set_colour(cr, faint_colour);
    cairo_set_line_width(cr, std::clamp(0.06 * mean_radius_px, 0.5, 1.5));
    cairo_stroke(cr);
  }
  if (is_arrow_style(st)) {
    for (size_t i : order) {
      const double vx = arrows.ax[i], vy = arrows.ay[i];
      // 3 mean radii at the reference speed; at most 1.5 times that (the colour tells the rest).
      const double k = 3.0 * mean_radius_px / std::max(arrows.reference, std::hypot(vx, vy) / 1.5);
      set_colour(cr, colouring.colour[i]);
      arrow(cr, L.px(p.x[i]), L.py(p.y[i]), k * vx, -k * vy, std::max(1.0, 0.12 * mean_radius_px));
    }
  }
  double mean_force = 0.0, largest_force = 0.0;
  size_t contacts = 0;
  if (st == RenderStyle::cnd) draw_contacts(cr, pic, shown, L, mean_radius_px, mean_force, largest_force, contacts);
  draw_spray_cones(cr, model, L, pic.time);
  if (front)
    draw_drum_front(cr, model, L, pic.drum_angle);
  else
    draw_drum_outline(cr, model, L, pic.drum_angle, false);

  // Title and legend.
  const double font = std::max(6.0, 0.022 * S), small = std::max(5.0, 0.017 * S);
  cairo_rectangle(cr, 0, 0, S, L.title_height);
  cairo_rectangle(cr, 0, L.legend_top, S, S - L.legend_top);
  set_colour(cr, background);
  cairo_fill(cr);
  const std::string title = st == RenderStyle::cnd ? "cnd: contact forces" : colouring.title;
  const std::string view = front && cam.out.z > 0.0 ? "" : fmt::format("    view {}", o.view.name);
  const double line = selection.empty() ? 0.7 * L.title_height : 0.42 * L.title_height;
  const std::string heading = fmt::format("t = {:.4f} s    drum {:.3f} rad/s    {:.3f} rev    {}{}    {} particles",
                                          pic.time, omega_now, pic.drum_angle / two_pi, title, view, p.size());
  draw_text(cr, heading, 0.02 * S, line, fitted_font(cr, heading, font, 0.96 * S));
  if (!selection.empty()) {
    const std::string shown_text = fmt::format("{} shown: {}", count, selection);
    draw_text(cr, shown_text, 0.02 * S, line + 1.25 * font, fitted_font(cr, shown_text, font, 0.96 * S));
  }
  const double lx = 0.04 * S, ly = L.legend_top + 0.01 * S, lw = 0.92 * S, lh = S - L.legend_top - 0.02 * S;
  if (st == RenderStyle::cnd) {
    const double wide = std::max(1.0, 0.5 * mean_radius_px);
    draw_swatch_legend(cr,
                       fmt::format("{} contacts, line width \u221d normal force: mean {} N, largest {} N", contacts,
                                   short_number(mean_force), short_number(largest_force)),
                       {{weak_force_colour, "below the mean", std::max(1.0, 0.4 * wide)},
                        {strong_force_colour, "at or above the mean", wide}},
                       lx, ly, lw, lh, small);
  } else if (colouring.legend == Colouring::Legend::swatches) {
    draw_swatch_legend(cr, colouring.caption, colouring.swatches, lx, ly, lw, lh, small);
  } else if (colouring.legend == Colouring::Legend::bar) {
    draw_colour_bar(cr, colouring.caption, colouring.scale, lx, ly, lw, lh, small);
  } else {
    draw_band_legend(cr, colouring.caption, colouring.scale.bands, lx, ly, lw, lh, small);
  }
  cairo_destroy(cr);
  return image;
}

void render_png(const std::filesystem::path& png, const Model& model, const Picture& picture, const RenderOptions& o) {
  render_image(model, picture, o).write_png(png);
}

void render_png(const std::filesystem::path& png, const Model& model, const State& state, const RenderOptions& o) {
  render_png(png, model, picture_of(model, state), o);
}

}  // namespace drumdem
