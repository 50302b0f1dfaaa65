// Drawing pieces (internal to src/render): flat discs, shaded spheres,
// arrows, the drum seen along its axis or obliquely, plane walls, spray
// cones. All drawing is cairo's; a shaded sphere is a cairo radial gradient,
// drawn once per colour, pixel radius and quarter-pixel phase into a small
// sprite that is then composited on whole pixels at each particle (the
// pixels of drawing each gradient to within 1/8 px of position, about five
// times faster for the 3D slice's 50,000 spheres).
#pragma once
#include <cairo.h>

#include <cstdint>
#include <unordered_map>

#include "model/model.hpp"
#include "render/drum_image.hpp"
#include "render/legend.hpp"

namespace drumdem::render {

// Shaded sphere sprites by (colour, radius in 1/8 px, position within a
// pixel in 1/4 px).
class SpriteCache {
 public:
  SpriteCache() = default;
  ~SpriteCache();
  SpriteCache(const SpriteCache&) = delete;
  SpriteCache& operator=(const SpriteCache&) = delete;
  // A sphere of colour c and radius r px lit from the viewer: exactly c over
  // its centre (at least 1.5 px around it, so the centre pixel shows the
  // colour itself), darkening to 35 % at the rim (Lambert shading,
  // I = 0.35 + 0.65 cos(angle of the surface normal to the view)).
  void draw(cairo_t* cr, double x_px, double y_px, double r_px, Rgb c);

 private:
  struct Sprite {
    cairo_surface_t* surface = nullptr;
    int size = 0;
  };
  std::unordered_map<uint64_t, Sprite> sprites_;
};

void circle_path(cairo_t* cr, double x_px, double y_px, double r_px);
void arrow(cairo_t* cr, double x0, double y0, double dx, double dy, double width);

// The drum seen along its axis: the wall and a marker at the drum's angle.
void draw_drum_front(cairo_t* cr, const Model& model, const ImageLayout& L, double angle);
// The drum seen obliquely, as a cut-away: `far` draws the half of both rims
// behind the axis, the silhouette lines and the marker line at the drum's
// angle if it is behind (before the particles); otherwise the near half of
// the rims, dashed, and the marker if it is in front (after them).
void draw_drum_outline(cairo_t* cr, const Model& model, const ImageLayout& L, double angle, bool far);
// Plane walls seen edge-on (front view only), clipped to the drawing area.
void draw_plane_walls(cairo_t* cr, const Model& model, const ImageLayout& L, double time);
// The model's spray cones (thesis 6.2, B.2.5) as outlines in any view: the
// base circle and the two generators of the silhouette; solid while the
// spray is on at `time`, dashed while off.
void draw_spray_cones(cairo_t* cr, const Model& model, const ImageLayout& L, double time);

}  // namespace drumdem::render
