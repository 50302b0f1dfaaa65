// [drum] and [fill] sections of a scenario file (docs/scenario-format.md).
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <unistd.h>

#include "boundary/drum_shape.hpp"
#include "boundary/wall_layer.hpp"
#include "core/error.hpp"
#include "scenario/fill.hpp"
#include "scenario/scenario.hpp"
#include "scenario/sections.hpp"

namespace drumdem::scenario_sections {

// Particles a [fill] may place (ids are 32-bit; a billion is far past memory).
int64_t max_fill_count = int64_t{1} << 30;
// Memory a particle of a run takes, about (arrays, pair list with history,
// drum history; docs/performance.md measures 0.6-0.9 kB): for the check above.
constexpr double bytes_per_particle = 1000.0;

SpeedSchedule read_speed(const TableReader& t, std::string_view constant_key, std::string_view schedule_key,
                         const SpeedSchedule& fallback) {
  if (t.has(constant_key) && t.has(schedule_key))
    t.fail(schedule_key, fmt::format("and {} both set the drum speed; give one", constant_key));
  if (t.has(constant_key)) return SpeedSchedule{{{0.0, t.number(constant_key)}}};
  const toml::array* a = t.array(schedule_key);
  if (!a) return fallback;
  SpeedSchedule s;
  s.points.clear();
  for (const auto& n : *a) {
    double tv = 0.0, w = 0.0;
    if (!finite_pair(&n, tv, w)) t.fail(schedule_key, "must be a list of [time_s, speed_rad_s] pairs of finite numbers");
    if (!s.points.empty() && tv < s.points.back().time)
      t.fail(schedule_key, "times must not decrease");
    if (tv < 0.0) t.fail(schedule_key, "times must be >= 0 (stage time, s)");
    s.points.push_back({tv, w});
  }
  if (s.points.empty()) t.fail(schedule_key, "needs at least one [time_s, speed_rad_s] point");
  return s;
}

// facets and [drum.lifters] (boundary/drum_shape.hpp); the checks that need
// the particles' sizes are check_drum_shape's.
void read_drum_shape(const TableReader& t, Drum& d) {
  if (t.has("facets")) {
    const int64_t n = t.integer("facets", 0);
    if (n < 3 || n > 100000)
      t.fail("facets", fmt::format("must be a whole number of sides from 3 to 100000 (got {})", n));
    d.facets = static_cast<int>(n);
  }
  const auto l = t.table("lifters");
  if (!l) return;
  l->allow_only({"count", "height", "width", "angle", "offset"});
  const int64_t n = l->integer("count", 0);
  if (n < 1 || n > 10000) l->fail("count", fmt::format("must be a whole number from 1 to 10000 (got {})", n));
  Lifters& L = d.lifters;
  L.count = static_cast<int>(n);
  L.height = l->positive("height");
  if (!(L.height < d.radius))
    l->fail("height",
            fmt::format("{} m reaches the drum's axis: it must be below the radius {} m", L.height, d.radius));
  L.width = l->positive("width");
  if (!(double(n) * L.width < 2.0 * d.radius * std::numbers::pi))
    l->fail("width", fmt::format("{} lifters {} m wide do not fit round a wall of radius {} m", n, L.width, d.radius));
  const double angle = l->number("angle", 0.0);
  if (!(std::fabs(angle) <= 60.0)) l->fail("angle", fmt::format("must lie in [-60, 60] degrees (got {})", angle));
  L.angle = angle * std::numbers::pi / 180.0;
  L.offset = l->number("offset", 0.0) * std::numbers::pi / 180.0;
}

// Beads a wall layer may have: its overlap check compares every pair.
constexpr int64_t max_wall_beads = 20000;

// [drum.wall_layer] (boundary/wall_layer.hpp): the sites, after the drum's
// length is known. The beads join the state in add_wall_layer.
void read_wall_layer(const TableReader& t, const Model& m, Drum& d) {
  const auto l = t.table("wall_layer");
  if (!l) return;
  l->allow_only({"diameter", "material", "spacing", "count", "seed"});
  if (d.facets > 0) t.fail("wall_layer", "is for a cylindrical drum; a faceted drum (facets) cannot have one");
  const double diameter = l->positive("diameter");
  if (!(diameter < d.radius))
    l->fail("diameter", fmt::format("{} m must be below the drum's radius {} m", diameter, d.radius));
  const int material = particle_material_of(*l, "material", m);
  if (l->has("spacing") == l->has("count"))
    l->fail("spacing", "or count must be given (one: a regular layer, or count beads at random places)");
  WallLayer layer;
  if (l->has("spacing")) {
    if (l->has("seed")) l->fail("seed", "is for a random layer (count); a regular one (spacing) has no seed");
    const double spacing = l->positive("spacing");
    if (!(spacing >= diameter))
      l->fail("spacing", fmt::format("{} m is below the beads' diameter {} m: they would overlap", spacing, diameter));
    const double around = 2.0 * std::numbers::pi * (d.radius - 0.5 * diameter) / spacing;
    const double rings = m.dimension == 3 ? std::max(1.0, d.length / spacing) : 1.0;
    if (!(around * rings <= double(max_wall_beads)))
      l->fail("spacing",
              fmt::format("gives about {:.3g} beads; at most {} are allowed", around * rings, max_wall_beads));
    layer = regular_wall_layer(d, m.dimension, 0.5 * diameter, spacing);
    if (layer.size() == 0) l->fail("spacing", "gives no beads: the drum is shorter than a bead");
    const std::string overlap = wall_layer_overlap(d, m.dimension, layer);
    if (!overlap.empty())
      l->fail("spacing", fmt::format("makes a layer that overlaps itself ({}); give a larger spacing", overlap));
  } else {
    const int64_t count = l->integer("count", 0);
    if (count < 1 || count > max_wall_beads)
      l->fail("count", fmt::format("must be a whole number from 1 to {} (got {})", max_wall_beads, count));
    try {
      layer = random_wall_layer(d, m.dimension, 0.5 * diameter, count, static_cast<uint64_t>(l->integer("seed", 1)));
    } catch (const Error& e) {
      l->fail("count", fmt::format("makes a layer that overlaps itself: {}", e.what()));
    }
  }
  layer.material = material;
  d.wall_layer = std::move(layer);
}

void add_wall_layer(const TableReader& root, Model& m, State& s, std::vector<int>& lines) {
  if (!m.drum || m.drum->wall_layer.size() == 0) return;
  WallLayer& L = m.drum->wall_layer;
  const int line = root.table("drum")->table("wall_layer")->line();
  Particles& p = s.particles;
  size_t beads = 0;
  for (size_t i = 0; i < p.size(); ++i) beads += p.fixed(i) ? 1 : 0;
  if (beads == 0) {  // a fresh layer, after the bed's ids
    L.first_id = static_cast<int32_t>(p.size());
    const double density = m.materials[L.material].density;
    for (size_t k = 0; k < L.size(); ++k) {
      p.add({L.x[k] + m.drum->centre_x, L.y[k] + m.drum->centre_y, L.z[k]}, {}, {}, L.radius, density, L.material);
      p.inv_mass.back() = 0.0;  // part of the drum (Particles::fixed)
      p.inv_inertia.back() = 0.0;
      if (lines.size() < p.size()) lines.resize(p.size(), line);
    }
    if (!s.wall_history.empty() || !s.pairs.start.empty()) {
      s.pairs = PairList{};  // a saved state's list does not know the beads: rebuilt (its pair history is lost)
      s.wall_history.clear();
      s.drum_slot.clear();
      s.drum_history.clear();
    }
    return;
  }
  // A saved state with its layer: the same beads, the last ids.
  L.first_id = static_cast<int32_t>(p.size() - L.size());
  bool same = beads == L.size();
  for (size_t i = 0; i < p.size() && same; ++i)
    same = p.fixed(i) == (p.id[i] >= L.first_id) &&
           (!p.fixed(i) || (p.radius[i] == L.radius && p.material[i] == L.material));
  if (!same)
    root.table("drum")->fail("wall_layer", fmt::format("does not match the {} wall beads of the saved state; give the "
                                                       "[drum.wall_layer] it was run with",
                                                       beads));
}

void read_drum(const TableReader& root, Model& m) {
  const auto t = root.table("drum");
  if (!t) return;
  t->allow_only({"radius", "length", "centre", "z_min", "ends", "material", "cap_material", "speed", "speed_schedule",
                 "incline", "facets", "lifters", "wall_layer"});
  Drum d;
  d.radius = t->positive("radius");
  if (t->has("centre") && !finite_pair(t->array("centre"), d.centre_x, d.centre_y))
    t->fail("centre", "must be [x, y] of the drum axis (m), finite numbers");
  d.material = material_of(*t, "material", m);
  d.cap_material = t->has("cap_material") ? material_of(*t, "cap_material", m) : d.material;
  d.speed = read_speed(*t, "speed", "speed_schedule", SpeedSchedule{});
  read_drum_shape(*t, d);
  if (m.dimension == 3) {
    d.length = t->positive("length");
    d.z_min = t->number("z_min", 0.0);
    const std::string ends = t->string("ends", "periodic");
    if (ends == "periodic") {
      d.ends = DrumEnds::periodic;
      m.domain.periodic[2] = true;
      m.domain.lower.z = d.z_min;
      m.domain.upper.z = d.z_min + d.length;
    } else if (ends == "caps") {
      d.ends = DrumEnds::caps;
    } else {
      t->fail("ends", fmt::format("'{}' is not known (known: periodic, caps)", ends));
    }
  } else {
    for (auto k : {"length", "z_min", "ends", "cap_material"})
      if (t->has(k)) t->fail(k, "applies to 3D drums only (dimension = 3)");
  }
  read_wall_layer(*t, m, d);
  if (t->has("incline")) {
    // Tilt so that the +z end is lower: gravity gains +g sin(beta) along z
    // (thesis Table 3.8: (0, -9.81 cos 5, 9.81 sin 5)).
    const double beta = t->number("incline") * std::numbers::pi / 180.0;
    if (std::fabs(beta) >= std::numbers::pi / 2) t->fail("incline", "must lie in (-90, 90) degrees");
    if (m.dimension == 2) t->fail("incline", "applies to 3D drums only");
    const Vec3 g = m.gravity;
    m.gravity = {g.x, g.y * std::cos(beta) + g.z * std::sin(beta), -g.y * std::sin(beta) + g.z * std::cos(beta)};
  }
  m.drum = d;
}

void read_fill(const TableReader& root, const Model& m, State& s, std::vector<int>& lines) {
  const auto t = root.table("fill");
  if (!t) return;
  t->allow_only({"region", "centre", "radius", "z_min", "z_max", "lower", "upper", "sizes", "fractions", "count",
                 "fill_fraction", "packing_fraction", "material", "seed", "velocity", "gap"});
  const int mat = particle_material_of(*t, "material", m);
  // Sizes: explicit [[diameter, count], ...] or [[diameter, fraction], ...] with count or fill_fraction.
  auto pairs_of = [&](std::string_view key) {
    std::vector<std::pair<double, double>> out;
    const toml::array* a = t->array(key);
    for (const auto& n : *a) {
      double d = 0.0, v = 0.0;
      if (!finite_pair(&n, d, v)) t->fail(key, "must be a list of [diameter_m, value] pairs of finite numbers");
      if (!(d > 0.0)) t->fail(key, fmt::format("diameters must be > 0 (got {})", d));
      if (!(v >= 0.0)) t->fail(key, fmt::format("counts and fractions must be >= 0 (got {})", v));
      out.emplace_back(d, v);
    }
    if (out.empty()) t->fail(key, "needs at least one size");
    return out;
  };
  std::vector<SizeClass> sizes;
  if (t->has("sizes") == t->has("fractions")) t->fail("sizes", "or fractions must be given (one of them)");
  if (t->has("sizes")) {
    for (auto [d, c] : pairs_of("sizes")) {
      if (c != std::floor(c) || c > double(max_fill_count))
        t->fail("sizes", fmt::format("counts must be whole numbers up to {} (got {})", max_fill_count, c));
      sizes.push_back({d, static_cast<int64_t>(c)});
    }
    if (t->has("count") || t->has("fill_fraction")) t->fail("count", "is set by sizes already");
  } else {
    const auto fr = pairs_of("fractions");
    double sum = 0.0;
    for (auto [d, f] : fr) sum += f;
    if (!(sum > 0.0)) t->fail("fractions", "must not all be zero");
    if (t->has("count") == t->has("fill_fraction"))
      t->fail("fill_fraction", "or count must be given with fractions (one of them)");
    if (t->has("count")) {
      const int64_t n = t->integer("count", 0);
      if (n < 1 || n > max_fill_count) t->fail("count", fmt::format("must lie in [1, {}] (got {})", max_fill_count, n));
      int64_t placed = 0;
      for (size_t k = 0; k < fr.size(); ++k) {
        const int64_t c = std::max<int64_t>(
            0, k + 1 == fr.size() ? n - placed : std::llround(double(n) * fr[k].second / sum));
        sizes.push_back({fr[k].first, c});
        placed += c;
      }
    } else {
      if (!m.drum) t->fail("fill_fraction", "needs a [drum] (the fill is a fraction of its volume)");
      const double fill = t->number("fill_fraction");
      if (!(fill > 0.0 && fill <= 1.0)) t->fail("fill_fraction", fmt::format("must lie in (0, 1] (got {})", fill));
      const double packing = t->number("packing_fraction", m.dimension == 2 ? 0.82 : 0.62);
      if (!(packing > 0.0 && packing < 1.0))
        t->fail("packing_fraction", fmt::format("must lie in (0, 1) (got {})", packing));
      sizes = counts_for_fill(fr, m.drum->radius, m.drum->length, m.dimension, fill, packing);
    }
  }
  FillRegion region{};
  const std::string shape = t->string("region", "drum");
  if (shape == "drum") {
    if (!m.drum) t->fail("region", "'drum' needs a [drum]");
    region.shape = m.dimension == 2 ? FillRegion::Shape::disc : FillRegion::Shape::cylinder;
    region.centre_x = m.drum->centre_x;
    region.centre_y = m.drum->centre_y;
    // Inside the lifters' tips (a prism's radius is its inscribed circle's).
    region.radius = m.drum->radius - (m.drum->lifters.count > 0 ? m.drum->lifters.height : 0.0) -
                    2.0 * m.drum->wall_layer.radius;  // and inside a wall layer
    region.z_min = m.drum->z_min;
    region.z_max = m.drum->z_min + m.drum->length;
  } else if (shape == "disc" || shape == "cylinder") {
    if (shape == "cylinder" && m.dimension == 2) t->fail("region", "'cylinder' is for 3D runs; use 'disc'");
    if (shape == "disc" && m.dimension == 3) t->fail("region", "'disc' is for 2D runs; use 'cylinder'");
    region.shape = shape == "disc" ? FillRegion::Shape::disc : FillRegion::Shape::cylinder;
    if (!finite_pair(t->array("centre"), region.centre_x, region.centre_y))
      t->fail("centre", "must be [x, y] (m), finite numbers");
    region.radius = t->positive("radius");
    if (region.shape == FillRegion::Shape::cylinder) {
      region.z_min = t->number("z_min");
      region.z_max = t->number("z_max");
      if (!(region.z_max > region.z_min)) t->fail("z_max", "must exceed z_min");
    }
  } else if (shape == "box") {
    region.shape = FillRegion::Shape::box;
    region.lower = t->vec3("lower");
    region.upper = t->vec3("upper");
  } else {
    t->fail("region", fmt::format("'{}' is not known (known: drum, disc, cylinder, box)", shape));
  }
  // Refuse what cannot fit before allocating it: more particles than the
  // ids hold, or a solid fraction above 1 in the region.
  double total = 0.0, solid = 0.0;
  for (const auto& c : sizes) {
    total += double(c.count);
    const double r = 0.5 * c.diameter;
    solid += double(c.count) * (m.dimension == 2 || region.shape == FillRegion::Shape::disc
                                    ? std::numbers::pi * r * r
                                    : 4.0 / 3.0 * std::numbers::pi * r * r * r);
  }
  const char* count_key = t->has("sizes") ? "sizes" : t->has("count") ? "count" : "fill_fraction";
  if (total > double(max_fill_count))
    t->fail(count_key, fmt::format("gives {:.3g} particles; at most {} can be filled", total, max_fill_count));
  if (total == 0.0) t->fail(count_key, "gives no particles");
  double space = 0.0;
  try {
    space = fill_region_measure(region, m.dimension);
  } catch (const Error& e) {
    throw Error(fmt::format("{} {}", t->where_table(), e.what()));
  }
  if (!(solid <= space))
    t->fail(count_key, fmt::format("{:.3g} particles fill {:.3g} times the region's {}; they cannot fit", total,
                                 solid / space, m.dimension == 2 ? "area" : "volume"));
  const double memory = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
  if (memory > 0.0 && total * bytes_per_particle > memory)
    t->fail(count_key, fmt::format("gives {:.3g} particles, which need about {:.3g} GB; this machine has {:.3g} GB",
                                   total, total * bytes_per_particle * 1e-9, memory * 1e-9));
  std::vector<double> radii;
  radii.reserve(static_cast<size_t>(total));
  for (const auto& c : sizes)
    for (int64_t k = 0; k < c.count; ++k) radii.push_back(0.5 * c.diameter);
  std::sort(radii.begin(), radii.end(), std::greater<>());

  const int64_t seed = t->integer("seed", 1);
  const double gap = t->number("gap", 0.0);
  if (gap < 0.0) t->fail("gap", "must be >= 0 (m)");
  const Vec3 v = t->vec3("velocity", {});
  if (m.dimension == 2 && v.z != 0.0) t->fail("velocity", "must have z = 0 in a 2D run");
  std::vector<Vec3> xs;
  try {
    xs = random_fill(region, radii, static_cast<uint64_t>(seed), m.dimension, gap);
  } catch (const Error& e) {
    throw Error(fmt::format("{} {}", t->where_table(), e.what()));
  }
  for (size_t k = 0; k < xs.size(); ++k) {
    s.particles.add(xs[k], v, {}, radii[k], m.materials[mat].density, mat);
    lines.push_back(t->line());
  }
}

void check_drum_shape(const TableReader& root, const Scenario& sc) {
  const Model& m = sc.model();
  if (!m.drum || (m.drum->facets == 0 && m.drum->lifters.count == 0)) return;
  const Drum& d = *m.drum;
  const auto t = root.table("drum");
  double d_max = 0.0;
  for (double r : sc.state.particles.radius) d_max = std::max(d_max, 2.0 * r);
  if (d.facets > 0) {
    const double side = 2.0 * d.radius * std::tan(std::numbers::pi / d.facets);
    if (!(side >= 2.0 * d_max))
      t->fail("facets", fmt::format("gives sides {:.4g} m long, under two diameters of the largest particle "
                                    "({:.4g} m): a particle could touch three at once",
                                    side, d_max));
  }
  if (d.lifters.count > 1) {
    const Lifters& L = d.lifters;
    const double gap = 2.0 * std::numbers::pi * (d.radius - L.height) / L.count - L.width;
    if (!(gap > d_max))
      t->table("lifters")->fail("count", fmt::format("leaves {:.4g} m between the lifters' tips, no more than the "
                                                     "largest particle's diameter ({:.4g} m): a particle could "
                                                     "touch two at once",
                                                     gap, d_max));
  }
}

void check_inside_drum(const Scenario& sc, const std::vector<int>& lines, bool centres_only) {
  const Model& m = sc.model();
  if (!m.drum) return;
  const Drum& d = *m.drum;
  const Particles& p = sc.state.particles;
  const bool axial_ends = m.dimension == 3 && (d.ends == DrumEnds::caps || !m.domain.periodic[2]);
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.fixed(i)) continue;  // a wall bead: placed on the wall
    const double rho = std::hypot(p.x[i] - d.centre_x, p.y[i] - d.centre_y);
    const double r = centres_only ? 0.0 : p.radius[i];
    const bool radial = !(rho + r <= d.radius);
    const bool axial = axial_ends && !(p.z[i] - r >= d.z_min && p.z[i] + r <= d.z_min + d.length);
    if (!radial && !axial && d.lifters.count > 0 && !centres_only &&
        lifter_contact(d, sc.state.drum_angle, p.x[i] - d.centre_x, p.y[i] - d.centre_y, p.radius[i]).overlap > 0.0)
      throw Error(fmt::format("{}:{}: particle {} at ({:.6g}, {:.6g}, {:.6g}) m overlaps a lifter at the start",
                              sc.file, lines.empty() ? 0 : lines[i], i, p.x[i], p.y[i], p.z[i]));
    if (!radial && !axial) continue;
    if (centres_only)
      throw Error(fmt::format("{}:{}: key 'initial.checkpoint': particle {} of '{}' has its centre at ({:.6g}, "
                              "{:.6g}, {:.6g}) m, outside this scenario's [drum] (radius {} m{}); the saved bed "
                              "does not fit this drum",
                              sc.file, lines.empty() ? 0 : lines[i], p.id[i], sc.initial_checkpoint, p.x[i], p.y[i],
                              p.z[i], d.radius,
                              axial_ends ? fmt::format(", z from {} to {} m", d.z_min, d.z_min + d.length) : ""));
    throw Error(fmt::format("{}:{}: particle {} at ({:.6g}, {:.6g}, {:.6g}) m does not lie inside the [drum] "
                            "(radius {} m) at the start",
                            sc.file, lines.empty() ? 0 : lines[i], i, p.x[i], p.y[i], p.z[i], d.radius));
  }
}

}  // namespace drumdem::scenario_sections

namespace drumdem {
void set_fill_limit(int64_t particles) {
  scenario_sections::max_fill_count = std::clamp<int64_t>(particles, 1, int64_t{1} << 30);
}
int64_t fill_limit() { return scenario_sections::max_fill_count; }
}  // namespace drumdem
