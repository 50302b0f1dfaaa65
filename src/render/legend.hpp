// Fixed colours, text, and the legend strip under the picture (internal to
// src/render): band boxes with their edges, a colour bar for a continuous
// map, or swatches (size classes, contact lines).
#pragma once
#include <cairo.h>

#include <string>
#include <vector>

#include "render/colour_map.hpp"

namespace drumdem::render {

void set_colour(cairo_t* cr, Rgb c);

inline constexpr Rgb background{255, 255, 255};
inline constexpr Rgb wall_colour{0, 0, 0};
inline constexpr Rgb marker_colour{220, 30, 30};
inline constexpr Rgb wall_layer_colour{125, 90, 60};  // beads of a rough wall layer, fixed to the drum
inline constexpr Rgb outline_colour{60, 60, 60};
inline constexpr Rgb faint_colour{175, 175, 175};      // particle outlines under arrows and contacts
inline constexpr Rgb drum_back_colour{150, 150, 150};  // the far half of the drum in a 3D view
inline constexpr Rgb spray_colour{0, 150, 70};         // spray cone outlines (the thesis's green)
inline constexpr Rgb text_colour{0, 0, 0};
inline constexpr Rgb weak_force_colour{40, 90, 200};    // cnd: normal force below the mean
inline constexpr Rgb strong_force_colour{210, 40, 40};  // cnd: at or above the mean

// The legend strip: a box of width w and height h with its top left at (x, y).
void draw_band_legend(cairo_t* cr, const std::string& caption, const BandScale& s, double x, double y, double w,
                      double h, double font);
void draw_colour_bar(cairo_t* cr, const std::string& caption, const ColourScale& s, double x, double y, double w,
                     double h, double font);
struct Swatch {
  Rgb colour;
  std::string label;
  double line_width = 0.0;  // 0: a filled disc; > 0: a line sample of that width
};
void draw_swatch_legend(cairo_t* cr, const std::string& caption, const std::vector<Swatch>& items, double x, double y,
                        double w, double h, double font);

// Text with its baseline's left end at (x, y).
void draw_text(cairo_t* cr, const std::string& text, double x, double y, double font, Rgb c = text_colour);
double text_width(cairo_t* cr, const std::string& text, double font);
// `font`, or smaller so that `text` fits in `width` px.
double fitted_font(cairo_t* cr, const std::string& text, double font, double width);

// A number in 3 significant figures without needless exponent ("0.0752", "1.5e-05").
std::string short_number(double v);

}  // namespace drumdem::render
