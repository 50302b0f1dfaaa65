// src/render pictures read back pixel by pixel: each style's colours at the
// particles' centre pixels against bands computed here by hand, the drum
// wall, the connection diagram, shaded spheres and their occlusion in 3D
// views, subsets and slabs, colouring by a stored field, byte-identical
// output, and one-line errors for options a picture cannot take.
#include <gtest/gtest.h>
#include <cairo.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "render/drum_image.hpp"
#include "render/legend.hpp"
#include "render/shapes.hpp"
#include "support/render_scenes.hpp"

#ifdef DRUMDEM_HAVE_FONTCONFIG
#include <fontconfig/fontconfig.h>
#endif

namespace drumdem {
namespace {

using namespace test;
using render::Rgb;

// Drop cairo's and fontconfig's caches at exit, so LeakSanitizer reports only our leaks.
class DropFontCaches : public ::testing::Environment {
 public:
  void TearDown() override {
    cairo_debug_reset_static_data();
#ifdef DRUMDEM_HAVE_FONTCONFIG
    FcFini();
#endif
  }
};
const auto* const drop_font_caches = ::testing::AddGlobalTestEnvironment(new DropFontCaches);

// The thesis's five band colours, low to high (render/colour_map.cpp), and
// its nine signed ones; band edges at 0.35, 0.70, 0.85, 0.94 of omega R.
const Rgb five[] = {{40, 70, 160}, {70, 160, 220}, {90, 180, 90}, {240, 190, 40}, {210, 40, 40}};
const Rgb nine[] = {{20, 50, 140},   {50, 100, 190}, {100, 150, 220}, {165, 200, 235}, {215, 215, 215},
                    {245, 185, 160}, {235, 125, 95}, {205, 60, 45},   {140, 20, 25}};

RenderOptions options(RenderStyle style, int size = 400) {
  RenderOptions o;
  o.style = style;
  o.size = size;
  return o;
}

TEST(DrumImage, CvelDiscsInTheirSpeedBandAtTheirCentres) {
  const Scene s = tiny_scene();
  const fs::path png = scratch_dir() / "cvel.png";
  render_png(png, s.model, s.state, options(RenderStyle::cvel));
  const Png img(png);
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img.width(), 400);
  EXPECT_EQ(img.height(), 400);
  const ImageLayout L = image_layout(s.model, s.state.particles, 400);
  EXPECT_EQ(img.at(L.px(cx), L.py(cy + R)), render::wall_colour);  // top of the drum
  const Particles& p = s.state.particles;
  const size_t band[4] = {0, 1, 3, 4};  // speeds 0, 0.5, 0.9, 1.2 omega R
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(img.at(L.px(p.x[i]), L.py(p.y[i])), five[band[i]]) << "particle " << i;
  EXPECT_EQ(img.at(L.px(cx), L.py(cy + 0.6 * R)), render::background);              // inside the drum, no particle
  EXPECT_EQ(img.at(L.px(cx - 1.07 * R), L.py(cy + 1.07 * R)), render::background);  // outside it
  // Drum at angle ~0: the marker is outside the wall at +x, not on top.
  EXPECT_EQ(img.at(L.px(cx + 1.04 * R), L.py(cy)), render::marker_colour);
}

TEST(DrumImage, OtherBandSetsAndAContinuousMap) {
  const Scene s = tiny_scene();
  const fs::path dir = scratch_dir();
  const ImageLayout L = image_layout(s.model, s.state.particles, 400);
  const Particles& p = s.state.particles;
  // Fig 3.17: 0.2, 0.4, 0.6, 0.8 of omega R in green, black, light blue, red, dark blue.
  RenderOptions o = options(RenderStyle::cvel);
  o.colour_map = render::ColourMap::bands_317;
  render_png(dir / "317.png", s.model, s.state, o);
  const Rgb fig317[] = {{0, 160, 60}, {0, 0, 0}, {110, 190, 240}, {220, 30, 30}, {20, 40, 150}};
  const Png a(dir / "317.png");
  const size_t band317[4] = {0, 2, 4, 4};
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(a.at(L.px(p.x[i]), L.py(p.y[i])), fig317[band317[i]]) << i;
  // viridis over [0, 0.2] m/s: speeds 0, 0.05, 0.09, 0.12 m/s at 0, 1/4, 0.45, 0.6 of the map.
  o.colour_map = render::ColourMap::viridis;
  o.range = std::pair{0.0, 0.2};
  render_png(dir / "viridis.png", s.model, s.state, o);
  const Png b(dir / "viridis.png");
  for (size_t i = 0; i < 4; ++i) {
    const double t = std::hypot(p.vx[i], p.vy[i], p.vz[i]) / 0.2;
    const double expected[4] = {0.0, 0.25, 0.45, 0.6};
    EXPECT_NEAR(t, expected[i], 1e-12);
    EXPECT_EQ(b.at(L.px(p.x[i]), L.py(p.y[i])), render::map_colour(render::ColourMap::viridis, t)) << i;
  }
}

TEST(DrumImage, CtvelAndCrvelInSignedBands) {
  Scene s = tiny_scene();
  Particles& p = s.state.particles;
  // C, left of the axis and above it, moving straight down at 0.5 omega R:
  // tangential (dx vy - dy vx) / rho, radial (dx vx + dy vy) / rho, by hand.
  const double rim = omega * R, dx = -0.025, dy = 0.01, rho = std::hypot(dx, dy);
  p.vx[2] = 0.0;
  p.vy[2] = -0.5 * rim;
  const double vt = dx * p.vy[2] / rho / rim, vr = dy * p.vy[2] / rho / rim;  // 0.464, -0.186
  ASSERT_GT(vt, 0.35);
  ASSERT_LT(vt, 0.70);
  ASSERT_LT(vr, 0.0);
  ASSERT_GT(vr, -0.35);
  const fs::path dir = scratch_dir();
  const ImageLayout L = image_layout(s.model, p, 400);
  render_png(dir / "ctvel.png", s.model, s.state, options(RenderStyle::ctvel));
  render_png(dir / "crvel.png", s.model, s.state, options(RenderStyle::crvel));
  EXPECT_EQ(Png(dir / "ctvel.png").at(L.px(p.x[2]), L.py(p.y[2])), nine[5]);  // +0.35 to +0.70
  EXPECT_EQ(Png(dir / "crvel.png").at(L.px(p.x[2]), L.py(p.y[2])), nine[4]);  // -0.35 to +0.35 (grey)
  EXPECT_EQ(Png(dir / "ctvel.png").at(L.px(p.x[0]), L.py(p.y[0])), nine[4]);  // A: still
}

TEST(DrumImage, ConnectionDiagramLinesBetweenContactingCentres) {
  const Scene s = tiny_scene();
  const Picture pic = picture_of(s.model, s.state);
  ASSERT_EQ(pic.contacts.size(), 2u);  // A-B and A-wall
  const fs::path png = scratch_dir() / "cnd.png";
  render_png(png, s.model, pic, options(RenderStyle::cnd));
  const Png img(png);
  ASSERT_TRUE(img.ok());
  const ImageLayout L = image_layout(s.model, s.state.particles, 400);
  const Particles& p = s.state.particles;
  // The pair's R* is r/2, the wall's r: at about equal overlaps the wall force
  // is the larger, so above the mean, the pair's below it.
  double pair_force = 0, wall_force = 0;
  for (const ContactLine& c : pic.contacts) (c.j >= 0 ? pair_force : wall_force) = c.normal_force;
  ASSERT_GT(pair_force, 0.0);
  ASSERT_GT(wall_force, pair_force);
  EXPECT_EQ(img.at(L.px(cx), L.py(0.5 * (p.y[0] + p.y[1]))), render::weak_force_colour);
  EXPECT_EQ(img.at(L.px(cx), L.py(0.5 * (p.y[0] + cy - R))), render::strong_force_colour);
  EXPECT_EQ(img.at(L.px(p.x[2]), L.py(p.y[2])), render::background);  // C: outline only
  EXPECT_EQ(img.at(L.px(cx), L.py(cy + R)), render::wall_colour);
}

// A 3D slice of the tiny drum with spheres placed by the test.
Scene slice(const std::vector<std::pair<Vec3, double>>& spheres, const std::vector<double>& speed_ratio) {
  Scene s;
  s.model = tiny_drum_model(3);
  Particles& p = s.state.particles;
  for (size_t k = 0; k < spheres.size(); ++k) {
    p.add(spheres[k].first, {speed_ratio[k] * omega * R, 0, 0}, {}, spheres[k].second, 2650, 0);
    p.id.back() = static_cast<int32_t>(k);
  }
  prepare(s.model, s.state);
  return s;
}

TEST(DrumImage, AShadedSphereShowsItsBandColourAtItsCentrePixel) {
  const Scene s = slice({{{cx, cy, 0.02}, r}}, {0.9});  // band 3
  const fs::path dir = scratch_dir();
  for (const char* view : {"front", "oblique", "axial", "1,2,3"}) {
    RenderOptions o = options(RenderStyle::cvel);
    o.view = parse_view(view);
    render_png(dir / "a.png", s.model, picture_of(s.model, s.state), o);
    const Png img(dir / "a.png");
    const ImageLayout L = image_layout(s.model, s.state.particles, 400, camera_of(o.view));
    const Vec3 c = s.state.particles.position(0);
    EXPECT_EQ(img.at(L.px(c), L.py(c)), five[3]) << view;
    // Shaded: darker towards the rim, the same hue.
    const Rgb rim = img.at(L.px(c) + 0.85 * r * L.scale, L.py(c));
    EXPECT_LT(rim.r, five[3].r) << view;
    EXPECT_NEAR(double(rim.g) / rim.r, double(five[3].g) / five[3].r, 0.05) << view;
  }
}

TEST(DrumImage, ANearSphereHidesAFarOneWhereBothProject) {
  const View view = parse_view("oblique");
  const Camera cam = camera_of(view);
  const Vec3 near{cx, cy, 0.02};
  const Vec3 far = near - 3.0 * r * cam.out;  // straight behind it, larger
  const fs::path dir = scratch_dir();
  // Either order in the arrays: the depth decides, not the drawing order.
  for (bool near_first : {true, false}) {
    const Scene s =
        near_first ? slice({{near, r}, {far, 1.6 * r}}, {0.5, 0.0}) : slice({{far, 1.6 * r}, {near, r}}, {0.0, 0.5});
    RenderOptions o = options(RenderStyle::cvel);
    o.view = view;
    render_png(dir / "o.png", s.model, picture_of(s.model, s.state), o);
    const Png img(dir / "o.png");
    const ImageLayout L = image_layout(s.model, s.state.particles, 400, cam);
    EXPECT_EQ(img.at(L.px(near), L.py(near)), five[1]) << near_first;  // the near one's band
    // Beside the near sphere only the far one projects: its band's hue.
    const Vec3 side = far + 1.3 * r * cam.right;
    const Rgb c = img.at(L.px(side), L.py(side));
    EXPECT_NE(c, render::background);
    EXPECT_NEAR(double(c.r) / c.b, double(five[0].r) / five[0].b, 0.05) << near_first;
  }
}

TEST(DrumImage, ASubsetDrawsOnlyItsMembers) {
  const Scene s = tiny_scene();
  const fs::path png = scratch_dir() / "subset.png";
  RenderOptions o = options(RenderStyle::cvel);
  o.subset = "id != 2 and speed_ratio < 1";  // not C, not D (1.2 omega R)
  render_png(png, s.model, s.state, o);
  const Png img(png);
  const Particles& p = s.state.particles;
  const ImageLayout L = image_layout(s.model, p, 400, {}, {1, 1, 0, 0}, 2);
  EXPECT_EQ(img.at(L.px(p.x[0]), L.py(p.y[0])), five[0]);
  EXPECT_EQ(img.at(L.px(p.x[1]), L.py(p.y[1])), five[1]);
  EXPECT_EQ(img.at(L.px(p.x[2]), L.py(p.y[2])), render::background);
  EXPECT_EQ(img.at(L.px(p.x[3]), L.py(p.y[3])), render::background);
}

TEST(DrumImage, ASlabShowsOnlyTheParticlesWithinIt) {
  // Drum from z = 0 to 0.04: the slab of 0.01 about its middle holds only the first.
  const Scene s = slice({{{cx - 0.02, cy, 0.02}, 0.004}, {{cx + 0.02, cy, 0.032}, 0.004}}, {0.5, 0.5});
  const fs::path png = scratch_dir() / "slab.png";
  RenderOptions o = options(RenderStyle::cvel);
  o.slab = 0.01;
  render_png(png, s.model, picture_of(s.model, s.state), o);
  const Png img(png);
  const Particles& p = s.state.particles;
  const ImageLayout L = image_layout(s.model, p, 400, {}, {1, 0}, 2);
  EXPECT_EQ(img.at(L.px(p.x[0]), L.py(p.y[0])), five[1]);
  EXPECT_EQ(img.at(L.px(p.x[1]), L.py(p.y[1])), render::background);
}

TEST(DrumImage, ColourByAStoredFieldOnAContinuousMap) {
  const Scene s = tiny_scene();
  Picture pic = picture_of(s.model, s.state);
  pic.fields.push_back({"wet_surface_energy", "J/m^2", 1, {0.0, 0.1, 0.2, 0.4}});
  RenderOptions o = options(RenderStyle::sphere);
  o.colour_by = "wet_surface_energy";
  const fs::path png = scratch_dir() / "wet.png";
  render_png(png, s.model, pic, o);
  const Png img(png);
  const Particles& p = s.state.particles;
  const ImageLayout L = image_layout(s.model, p, 400);
  for (size_t i = 0; i < 4; ++i) {  // viridis over the shown range 0-0.4: 0, 1/4, 1/2, 1
    const double t = pic.fields[0].values[i] / 0.4;
    EXPECT_EQ(img.at(L.px(p.x[i]), L.py(p.y[i])), render::map_colour(render::ColourMap::viridis, t)) << i;
  }
}

TEST(DrumImage, IdenticalInputsGiveIdenticalBytes) {
  const Scene s = tiny_scene();
  const Scene s3 = slice({{{cx, cy, 0.02}, r}, {{cx + 0.012, cy, 0.01}, 1.2 * r}}, {0.5, 1.0});
  const fs::path dir = scratch_dir();
  render::SpriteCache kept;
  auto twice = [&](const Scene& sc, const RenderOptions& o, const std::string& what) {
    const Picture pic = picture_of(sc.model, sc.state);
    render_png(dir / "a.png", sc.model, pic, o);
    render_image(sc.model, pic, o, &kept).write_png(dir / "b.png");  // a warm sprite cache, too
    render_image(sc.model, pic, o, &kept).write_png(dir / "c.png");
    const Png img(dir / "a.png");
    ASSERT_TRUE(img.ok()) << what;
    EXPECT_EQ(img.width(), o.size) << what;
    EXPECT_EQ(file_bytes(dir / "a.png"), file_bytes(dir / "b.png")) << what;
    EXPECT_EQ(file_bytes(dir / "a.png"), file_bytes(dir / "c.png")) << what;
  };
  for (const auto& st : render_style_names) {
    twice(s, options(st.style, 123), std::string(st.name));
    twice(s3, options(st.style, 123), std::string(st.name) + " 3D");
    if (!is_disc_style(st.style)) continue;
    for (const char* v : {"oblique", "axial", "0.3,1,0.5"}) {
      RenderOptions o = options(st.style, 123);
      o.view = parse_view(v);
      twice(s3, o, fmt::format("{} {}", st.name, v));
    }
  }
  RenderOptions o = options(RenderStyle::sphere, 123);
  o.colour_by = "tangential_ratio";
  twice(s, o, "colour by");
}

// One line that names the valid choices.
void expect_one_line_error(const std::function<void()>& f, const std::vector<std::string>& mentions) {
  try {
    f();
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    for (const std::string& s : mentions) EXPECT_NE(m.find(s), std::string::npos) << "'" << s << "' not in: " << m;
  }
}

TEST(DrumImage, OptionsAPictureCannotTakeAreOneLineErrors) {
  const Scene s = tiny_scene();
  const Picture pic = picture_of(s.model, s.state);
  auto render = [&](RenderOptions o) { return [&, o] { render_image(s.model, pic, o); }; };
  RenderOptions o = options(RenderStyle::sphere);
  o.colour_by = "granule_sise";
  expect_one_line_error(render(o), {"unknown field 'granule_sise'", "speed_ratio", "angular_velocity.z", "radius"});
  o.colour_by.clear();
  o.subset = "nonsense > 1";
  expect_one_line_error(render(o), {"--subset 'nonsense > 1'", "unknown field 'nonsense'", "orbital_ratio"});
  o.subset = "speed >";
  expect_one_line_error(render(o), {"--subset 'speed >'", "expected a field name or a number"});
  o = options(RenderStyle::cnd);
  o.view = parse_view("oblique");
  expect_one_line_error(render(o), {"cnd", "--view front only", "sphere"});
  o = options(RenderStyle::vel);
  o.colour_by = "speed";
  expect_one_line_error(render(o), {"--color-by", "cvel", "sphere"});
  o = options(RenderStyle::cvel);
  o.colour_map = render::ColourMap::bands;
  o.range = std::pair{0.0, 1.0};
  expect_one_line_error(render(o), {"--range", "viridis"});
  o = options(RenderStyle::cvel);
  o.slab = 0.01;
  expect_one_line_error(render(o), {"--slab", "2D"});
  Scene still = tiny_scene();
  still.model.drum->speed.points = {{0.0, 0.0}};
  o = options(RenderStyle::sphere);
  o.colour_by = "speed_ratio";
  expect_one_line_error([&] { render_image(still.model, picture_of(still.model, still.state), o); },
                        {"'speed_ratio'", "does not turn"});
  expect_one_line_error([] { parse_view("sideways"); }, {"'sideways'", "front", "oblique", "axial", "X,Y,Z"});
  expect_one_line_error([] { parse_view("0,0,0"); }, {"zero"});
}

TEST(DrumImage, SprayConesAreOutlinedWhereTheirEdgesProject) {
  // A cone from (cx, cy + 3 cm) straight down, 60 degrees at the apex, 3 cm
  // high: its base, 1.73 cm in radius, is centred 3 cm below the apex.
  const double h = 0.03, alpha = std::numbers::pi / 6, rho = h * std::tan(alpha);
  Spray spray;
  spray.source = {cx, cy + h, 0.02};
  spray.axis = {0.0, -1.0, 0.0};
  spray.cone_angle = 2 * alpha;
  spray.height = h;
  const fs::path dir = scratch_dir();
  // Some pixel of the 3 x 3 about a point has the outline's colour (an
  // 800 px picture's line is 2.7 px wide).
  auto outlined = [](const Png& img, double x, double y) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (img.at(x + dx, y + dy) == render::spray_colour) return true;
    return false;
  };
  for (const int dimension : {2, 3}) {
    Scene s = dimension == 2 ? tiny_scene() : slice({{{cx - 0.03, cy - 0.03, 0.02}, r}}, {0.5});
    s.model.sprays = {spray};
    for (const char* view : {"front", "oblique"}) {
      if (dimension == 2 && std::string(view) != "front") continue;
      RenderOptions o = options(RenderStyle::cvel, 800);
      o.view = parse_view(view);
      render_png(dir / "spray.png", s.model, picture_of(s.model, s.state), o);
      const Png img(dir / "spray.png");
      const ImageLayout L = image_layout(s.model, s.state.particles, 800, camera_of(o.view));
      // Seen from the side (axis across the view), the outline is the two
      // generators through the base's ends on the screen's right axis, and
      // the base circle seen edge-on.
      const Vec3 apex = spray.source, c = apex + h * spray.axis;
      for (const double side : {-1.0, 1.0}) {
        const Vec3 end = c + side * rho * L.camera.right;
        const Vec3 mid = apex + 0.5 * (end - apex);
        EXPECT_TRUE(outlined(img, L.px(mid), L.py(mid))) << dimension << view << side;
      }
      const Vec3 base_mid = c + 0.5 * rho * L.camera.right;
      EXPECT_TRUE(outlined(img, L.px(base_mid), L.py(base_mid))) << dimension << view;
      // Outline only: a point inside the cone, away from its edges, is the background.
      const Vec3 inside = apex + 0.5 * h * spray.axis;
      EXPECT_EQ(img.at(L.px(inside), L.py(inside)), render::background) << dimension << view;
    }
  }
  // Seen along its axis the cone is its base circle, and nothing else.
  Scene s = slice({{{cx - 0.03, cy - 0.03, 0.02}, r}}, {0.5});
  s.model.sprays = {spray};
  RenderOptions o = options(RenderStyle::sphere, 800);
  o.view = parse_view("0,1,0");
  render_png(dir / "spray.png", s.model, picture_of(s.model, s.state), o);
  const Png img(dir / "spray.png");
  const ImageLayout L = image_layout(s.model, s.state.particles, 800, camera_of(o.view));
  const Vec3 c = spray.source + h * spray.axis;
  EXPECT_TRUE(outlined(img, L.px(c + rho * L.camera.right), L.py(c + rho * L.camera.right)));
  EXPECT_EQ(img.at(L.px(c + 0.5 * rho * L.camera.right), L.py(c + 0.5 * rho * L.camera.right)), render::background);
}

TEST(DrumImage, TheDrumIsACutAwayOutlineInAnObliqueView) {
  const Scene s = slice({{{cx, cy - 0.03, 0.02}, r}}, {0.0});
  RenderOptions o = options(RenderStyle::cvel);
  o.view = parse_view("oblique");
  const fs::path png = scratch_dir() / "outline.png";
  render_png(png, s.model, picture_of(s.model, s.state), o);
  const Png img(png);
  const ImageLayout L = image_layout(s.model, s.state.particles, 400, camera_of(o.view));
  // The far rim's farthest point (opposite the viewer) on the far end cap: solid wall.
  const Camera& cam = L.camera;
  const double phi = std::atan2(cam.out.y, cam.out.x) + std::acos(-1.0);
  const Vec3 far_rim{cx + R * std::cos(phi), cy + R * std::sin(phi), 0.0};
  EXPECT_EQ(img.at(L.px(far_rim), L.py(far_rim)), render::wall_colour);
  // The drum's axis, between the ends, is inside the cut-away: background.
  const Vec3 axis{cx, cy + 0.02, 0.02};
  EXPECT_EQ(img.at(L.px(axis), L.py(axis)), render::background);
}

// Shaped drums (boundary/drum_shape.hpp) are drawn as they are, turned by
// the picture's drum angle: a prism as its polygon (its facets' middles on
// the wall, its corners beyond the circle of radius R, the circle's points
// along a corner inside it), lifters as filled bars (height, width, lean).
TEST(DrumImage, APrismIsItsPolygonAndLiftersAreTheirBars) {
  const fs::path dir = scratch_dir();
  const double angle = 0.3;
  auto near_colour = [](const Png& img, double x, double y, Rgb c) {  // in the 3 x 3 about a point
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (img.at(x + dx, y + dy) == c) return true;
    return false;
  };
  {
    Scene s = tiny_scene();
    s.model.drum->facets = 6;
    s.state.drum_angle = angle;
    const RenderOptions o = options(RenderStyle::cvel, 800);
    render_png(dir / "prism.png", s.model, picture_of(s.model, s.state), o);
    const Png img(dir / "prism.png");
    const ImageLayout L = image_layout(s.model, s.state.particles, 800);
    const double pitch = std::numbers::pi / 3.0, corner = R / std::cos(0.5 * pitch);
    auto at = [&](double rho, double phi) { return Vec3{cx + rho * std::cos(phi), cy + rho * std::sin(phi), 0.0}; };
    // Facet 1's middle (normal at angle + pi/3, distance R) and a point a
    // quarter along it: on the edge.
    for (const Vec3 q : {at(R, angle + pitch), at(R / std::cos(0.25 * pitch), angle + 0.75 * pitch)})
      EXPECT_TRUE(near_colour(img, L.px(q), L.py(q), render::wall_colour)) << q.x << " " << q.y;
    // The corner between facets 0 and 1 is on the outline; the circle's
    // point towards it, R from the axis, is inside the drum: background.
    const Vec3 c1 = at(corner, angle + 0.5 * pitch), inside = at(R, angle + 0.5 * pitch);
    EXPECT_TRUE(near_colour(img, L.px(c1), L.py(c1), render::wall_colour));
    EXPECT_EQ(img.at(L.px(inside), L.py(inside)), render::background);
    // The layout takes the corners in: the lowest corner is inside the image.
    EXPECT_GT(L.py(at(corner, -std::numbers::pi / 2)), L.title_height);
  }
  {
    Scene s = tiny_scene();
    Lifters& lifters = s.model.drum->lifters;
    lifters.count = 3;
    lifters.height = 0.015;
    lifters.width = 0.006;
    lifters.angle = 0.2;
    s.state.drum_angle = angle;
    const RenderOptions o = options(RenderStyle::cvel, 800);
    render_png(dir / "lifters.png", s.model, picture_of(s.model, s.state), o);
    const Png img(dir / "lifters.png");
    const ImageLayout L = image_layout(s.model, s.state.particles, 800);
    // Lifter 0: foot on the wall at the drum angle, along u (inwards, leaning
    // by 0.2 rad), v across it.
    const Vec3 foot{cx + R * std::cos(angle), cy + R * std::sin(angle), 0.0};
    const Vec3 u{-std::cos(angle - 0.2), -std::sin(angle - 0.2), 0.0}, v{-u.y, u.x, 0.0};
    auto bar = [&](double s_, double t) { return foot + s_ * u + t * v; };
    // Inside the bar (its middle, near its tip, near one side): filled.
    for (const Vec3 q : {bar(0.0075, 0.0), bar(0.0135, 0.0), bar(0.005, 0.0022)})
      EXPECT_EQ(img.at(L.px(q), L.py(q)), render::wall_colour) << q.x << " " << q.y;
    // Beside the bar, by its middle and by its foot, where no particle is
    // (particle D lies beyond its tip): background.
    for (const Vec3 q : {bar(0.0075, 0.012), bar(0.0075, -0.012), bar(0.003, 0.006)})
      EXPECT_EQ(img.at(L.px(q), L.py(q)), render::background) << q.x << " " << q.y;
    // Turning with the drum: half a pitch on, lifter 0's middle is background.
    s.state.drum_angle = angle + std::numbers::pi / 3.0;
    render_png(dir / "turned.png", s.model, picture_of(s.model, s.state), o);
    const Png turned(dir / "turned.png");
    EXPECT_EQ(turned.at(L.px(bar(0.0075, 0.0)), L.py(bar(0.0075, 0.0))), render::background);
  }
}

// A 3D prism seen obliquely: the polygon at both ends; the far facet's
// middle on the far end is drawn solid, the axis between the ends is clear.
TEST(DrumImage, APrismIsAPolygonalCutAwayInAnObliqueView) {
  Scene s = slice({{{cx, cy - 0.03, 0.02}, r}}, {0.0});
  s.model.drum->facets = 5;
  s.state.drum_angle = 0.4;
  RenderOptions o = options(RenderStyle::cvel);
  o.view = parse_view("oblique");
  const fs::path png = scratch_dir() / "prism.png";
  render_png(png, s.model, picture_of(s.model, s.state), o);
  const Png img(png);
  const ImageLayout L = image_layout(s.model, s.state.particles, 400, camera_of(o.view));
  const Camera& cam = L.camera;
  int far = 0;  // the facet facing the viewer from farthest away
  for (int k = 1; k < 5; ++k) {
    const double a = 0.4 + k * 2 * std::numbers::pi / 5, b = 0.4 + far * 2 * std::numbers::pi / 5;
    if (cam.out.x * std::cos(a) + cam.out.y * std::sin(a) < cam.out.x * std::cos(b) + cam.out.y * std::sin(b)) far = k;
  }
  const double a = 0.4 + far * 2 * std::numbers::pi / 5;
  const Vec3 middle{cx + R * std::cos(a), cy + R * std::sin(a), 0.0};
  bool drawn = false;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) drawn |= img.at(L.px(middle) + dx, L.py(middle) + dy) == render::wall_colour;
  EXPECT_TRUE(drawn);
  const Vec3 axis{cx, cy + 0.02, 0.02};
  EXPECT_EQ(img.at(L.px(axis), L.py(axis)), render::background);
}

// The beads of a rough wall layer (a frame's wall_layer field) are drawn in
// their own colour, whatever the style colours the bed by.
TEST(DrumImage, WallLayerBeadsInTheirOwnColour) {
  const Scene s = tiny_scene();
  Picture pic = picture_of(s.model, s.state);
  pic.fields.push_back({"wall_layer", "1", 1, {1.0, 0.0, 0.0, 0.0}});  // A, on the wall
  const fs::path png = scratch_dir() / "layer.png";
  render_png(png, s.model, pic, options(RenderStyle::cvel, 400));
  const Png img(png);
  const ImageLayout L = image_layout(s.model, s.state.particles, 400);
  const Particles& p = s.state.particles;
  EXPECT_EQ(img.at(L.px(p.position(0)), L.py(p.position(0))), render::wall_layer_colour);
  EXPECT_EQ(img.at(L.px(p.position(1)), L.py(p.position(1))), five[1]);  // B: 0.5 omega R, band 1
}

}  // namespace
}  // namespace drumdem
