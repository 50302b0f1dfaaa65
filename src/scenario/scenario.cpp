#include "scenario/scenario.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cmath>
#include <fmt/format.h>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "model/time_step.hpp"
#include "neighbor/resort.hpp"
#include "neighbor/verlet.hpp"
#include "io/checkpoint.hpp"
#include "io/run_directory.hpp"
#include "scenario/sections.hpp"
#include "scenario/toml_reader.hpp"

namespace drumdem {

namespace scenario_sections {
int material_of(const TableReader& t, std::string_view key, const Model& m) {
  const std::string name = t.string(key);
  const int k = m.material_index(name);
  if (k < 0) t.fail(key, fmt::format("names material '{}', which no [[material]] defines", name));
  return k;
}
int particle_material_of(const TableReader& t, std::string_view key, const Model& m) {
  const int k = material_of(t, key, m);
  if (m.materials[k].rigid)
    t.fail(key, fmt::format("names material '{}', which is rigid: only walls and the drum can be rigid",
                            m.materials[k].name));
  return k;
}
}  // namespace scenario_sections

namespace {

using scenario_sections::material_of;
using scenario_sections::read_contacts;

constexpr uintmax_t max_scenario_bytes = uintmax_t{16} << 20;
constexpr int64_t max_steps = int64_t{1000000000000};  // 1e12 steps: years of computing


toml::table parse_text(const std::string& text, const std::string& file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw Error(fmt::format("{}:{}: TOML syntax error: {}", file, e.source().begin.line, e.description()));
  }
}

void read_materials(const TableReader& root, Model& m) {
  const auto mats = tables_of(root, "material");
  if (mats.empty()) root.fail("material", "is required: at least one [[material]] table");
  for (const auto& t : mats) {
    t.allow_only({"name", "youngs_modulus", "poisson_ratio", "density", "rigid"});
    Material mat;
    mat.name = t.string("name");
    if (m.material_index(mat.name) >= 0) t.fail("name", fmt::format("'{}' is defined twice", mat.name));
    mat.rigid = t.boolean("rigid", false);
    if (mat.rigid) {
      // A rigid wall or drum: no compliance, no mass (Material::rigid).
      for (auto key : {"youngs_modulus", "poisson_ratio", "density"})
        if (t.has(key)) t.fail(key, "a rigid material has no elastic constants or density; remove it");
      m.materials.push_back(mat);
      continue;
    }
    mat.youngs_modulus = t.positive("youngs_modulus");
    mat.poisson_ratio = t.number("poisson_ratio");
    if (!(mat.poisson_ratio > -1.0 && mat.poisson_ratio < 0.5))
      t.fail("poisson_ratio", fmt::format("must lie in (-1, 0.5) (got {})", mat.poisson_ratio));
    mat.density = t.positive("density");
    m.materials.push_back(mat);
  }
}


void read_walls(const TableReader& root, Model& m, std::vector<int>& wall_lines) {
  for (const auto& t : tables_of(root, "wall")) {
    t.allow_only({"type", "point", "normal", "velocity", "material"});
    const std::string type = t.string("type", "plane");
    if (type != "plane") t.fail("type", fmt::format("'{}' is not a wall type (known: plane)", type));
    PlaneWall w;
    w.point = t.vec3("point");
    const Vec3 n = t.vec3("normal");
    if (norm(n) == 0.0) t.fail("normal", "must be a non-zero vector");
    w.normal = (1.0 / norm(n)) * n;
    w.velocity = t.vec3("velocity", {});  // in-plane: a sliding surface; along the normal: a moving plane
    w.material = material_of(t, "material", m);
    m.walls.push_back(w);
    wall_lines.push_back(t.line());
  }
}

void read_particles(const TableReader& root, Model& m, State& s, std::vector<int>& lines) {
  const auto parts = tables_of(root, "particle");
  for (const auto& t : parts) {
    t.allow_only({"position", "velocity", "angular_velocity", "radius", "material"});
    const Vec3 x = t.vec3("position"), v = t.vec3("velocity", {}), w = t.vec3("angular_velocity", {});
    const double r = t.positive("radius");
    const int mat = scenario_sections::particle_material_of(t, "material", m);
    if (m.dimension == 2) {
      if (v.z != 0.0) t.fail("velocity", "must have z = 0 in a 2D run (motion in the x-y plane)");
      if (w.x != 0.0 || w.y != 0.0) t.fail("angular_velocity", "must be about z only in a 2D run");
    }
    s.particles.add(x, v, w, r, m.materials[mat].density, mat);
    lines.push_back(t.line());
  }
}

// Every pair of materials that can meet needs a [[contact]]: particles of two
// materials both present, particles and a wall, particles and the drum wall
// or (with end caps) the caps. Tables for pairs that cannot meet are allowed.
// The error names the line that brings the pair together.
void check_pairs_defined(const TableReader& root, const Model& m, const State& s, const std::vector<bool>& defined,
                         const std::vector<int>& particle_lines, const std::vector<int>& wall_lines) {
  const size_t nm = m.materials.size();
  const auto material_tables = tables_of(root, "material");
  std::vector<int> first(nm, -1);  // first particle of each material (the bed's: wall beads touch only the bed)
  for (size_t i = 0; i < s.particles.size(); ++i)
    if (first[s.particles.material[i]] < 0 && !s.particles.fixed(i))
      first[s.particles.material[i]] = static_cast<int>(i);
  // Line of the table that put particles of material k in the run (its [[material]] if unknown).
  auto source_line = [&](size_t k) {
    const int line = particle_lines.empty() ? 0 : particle_lines[first[k]];
    return line > 0 ? line : material_tables[k].line();
  };
  auto need = [&](size_t a, size_t b, int line, const std::string& why) {
    if (!defined[a * nm + b])
      throw Error(fmt::format("{}:{}: no [[contact]] for materials ['{}', '{}']: {}; add a [[contact]] table with "
                              "materials = [\"{}\", \"{}\"]",
                              root.file(), line, m.materials[a].name, m.materials[b].name, why, m.materials[a].name,
                              m.materials[b].name));
  };
  for (size_t a = 0; a < nm; ++a)
    for (size_t b = a; b < nm; ++b)
      if (first[a] >= 0 && first[b] >= 0)
        need(a, b, source_line(first[a] > first[b] ? a : b),
             a == b ? fmt::format("the run has particles of '{}', which can touch each other", m.materials[a].name)
                    : fmt::format("the run has particles of both, which can touch"));
  for (size_t w = 0; w < m.walls.size(); ++w)
    for (size_t a = 0; a < nm; ++a)
      if (first[a] >= 0)
        need(a, m.walls[w].material, wall_lines[w],
             fmt::format("particles of '{}' can touch this [[wall]]", m.materials[a].name));
  if (m.drum) {
    const auto drum = root.table("drum");
    std::vector<std::pair<int, const char*>> surfaces{{m.drum->material, "the drum wall"}};
    if (m.drum->ends == DrumEnds::caps && m.dimension == 3) surfaces.push_back({m.drum->cap_material, "the end caps"});
    for (const auto& [wm, what] : surfaces)
      for (size_t a = 0; a < nm; ++a)
        if (first[a] >= 0) need(a, wm, drum->line(), fmt::format("particles of '{}' can touch {}", m.materials[a].name, what));
    if (m.drum->wall_layer.size() > 0)
      for (size_t a = 0; a < nm; ++a)
        if (first[a] >= 0)
          need(a, m.drum->wall_layer.material, drum->table("wall_layer")->line(),
               fmt::format("particles of '{}' can touch the wall layer's beads", m.materials[a].name));
  }
}

// On a periodic axis every centre the run saves lies within a skin of the
// box, since the neighbour search wraps them; one more than a period outside
// cannot be wrapped exactly (a huge coordinate loses the digits of its place
// in the box), so such a state is refused, wherever its particles come from.
void check_periodic_positions(const Scenario& sc, const std::vector<int>& particle_lines, const std::string& origin) {
  const Domain& d = sc.model().domain;
  const Particles& p = sc.state.particles;
  const std::array<const std::vector<double>*, 3> axis{&p.x, &p.y, &p.z};
  const std::array<double, 3> lo{d.lower.x, d.lower.y, d.lower.z}, hi{d.upper.x, d.upper.y, d.upper.z};
  for (int a = 0; a < 3; ++a) {
    if (!d.periodic[a]) continue;
    const double period = hi[a] - lo[a];
    for (size_t i = 0; i < p.size(); ++i) {
      const double v = (*axis[a])[i];
      if (v >= lo[a] - period && v < hi[a] + period) continue;
      throw Error(fmt::format("{}:{}: {}particle {} has {} = {:.6g} m, more than one period outside the periodic "
                              "box [{}, {}) m along {}; the state is not of this scenario's domain",
                              sc.file, particle_lines.empty() ? 0 : particle_lines[i], origin, p.id[i], "xyz"[a], v,
                              lo[a], hi[a], "xyz"[a]));
    }
  }
}

void check_overlaps(const Scenario& sc, const std::vector<int>& particle_lines, const std::vector<int>& wall_lines) {
  const Particles& p = sc.state.particles;
  if (const auto [i, j] = scenario_sections::first_overlap(sc.model(), p); i >= 0)
    throw Error(fmt::format("{}:{}: [[particle]] {} overlaps [[particle]] {} (line {}) in the initial state; "
                            "particles must start apart",
                            sc.file, particle_lines[p.id[i]], p.id[i], p.id[j], particle_lines[p.id[j]]));
  const Particles& q = sc.state.particles;
  for (size_t w = 0; w < sc.model().walls.size(); ++w)
    for (size_t i = 0; i < q.size(); ++i) {
      const PlaneWall& pw = sc.model().walls[w];
      if (dot(q.position(i) - pw.point, pw.normal) < q.radius[i])
        throw Error(fmt::format("{}:{}: [[particle]] {} overlaps or lies behind [[wall]] {} (line {}) in the "
                                "initial state",
                                sc.file, particle_lines[i], i, w, wall_lines[w]));
    }
}

// [initial] checkpoint: a saved state of any run (its particles and contact
// history). Masses follow this scenario's densities. The state must be of
// this dimension, of materials this scenario has, finite; contacts may
// overlap (a settled bed rests on the wall): only centres outside the drum
// or behind a wall are refused (check_inside_drum, below).
void read_initial(const TableReader& init, const TableReader& root, const Model& m, Scenario& sc) {
  init.allow_only({"checkpoint"});
  const std::filesystem::path given = init.string("checkpoint");
  const std::filesystem::path path =
      given.is_absolute() ? given : std::filesystem::path(sc.file).parent_path() / given;
  if (root.has("fill") || root.has("particle"))
    init.fail("checkpoint", "replaces [fill] and [[particle]]; remove them");
  try {
    read_checkpoint(path, sc.state);
  } catch (const Error& e) {
    throw Error(fmt::format("{} cannot be read: {}", init.where("checkpoint"), e.what()));
  }
  sc.initial_checkpoint = path.string();
  Particles& p = sc.state.particles;
  if (p.size() == 0) init.fail("checkpoint", fmt::format("'{}' holds no particles", path.string()));
  if (sc.state.run.dimension != 0 && sc.state.run.dimension != m.dimension)
    init.fail("checkpoint", fmt::format("'{}' holds a {}D state; this scenario is {}D", path.string(),
                                        sc.state.run.dimension, m.dimension));
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.material[i] < 0 || static_cast<size_t>(p.material[i]) >= m.materials.size())
      init.fail("checkpoint", fmt::format("particle {} has material {}, which this scenario lacks", p.id[i],
                                          p.material[i]));
    if (m.materials[p.material[i]].rigid)
      init.fail("checkpoint", fmt::format("particle {} has material '{}', which this scenario makes rigid", p.id[i],
                                          m.materials[p.material[i]].name));
    const double r = p.radius[i];
    if (!(r > 0.0) || !std::isfinite(r) || !is_finite(p.position(i)) || !is_finite(p.velocity(i)) ||
        !is_finite(p.spin(i)))
      init.fail("checkpoint", fmt::format("particle {} has a non-finite or non-positive value", p.id[i]));
    if (m.dimension == 2 && (p.z[i] != 0.0 || p.vz[i] != 0.0 || p.wx[i] != 0.0 || p.wy[i] != 0.0))
      init.fail("checkpoint", fmt::format("particle {} moves out of the x-y plane: '{}' is not a 2D state",
                                          p.id[i], path.string()));
    if (p.id[i] < 0 || static_cast<size_t>(p.id[i]) >= p.size())
      init.fail("checkpoint", fmt::format("particle number {} out of range", p.id[i]));
    const double mass = m.materials[p.material[i]].density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    p.mass[i] = mass;
    if (p.fixed(i)) continue;  // a wall bead stays the drum's (boundary/wall_layer.hpp)
    p.inv_mass[i] = 1.0 / mass;
    p.inv_inertia[i] = 1.0 / (0.4 * mass * r * r);
  }
  std::vector<bool> seen(p.size(), false);
  for (size_t i = 0; i < p.size(); ++i) {
    if (seen[p.id[i]]) init.fail("checkpoint", fmt::format("particle number {} appears twice", p.id[i]));
    seen[p.id[i]] = true;
  }
  const Particles& q = sc.state.particles;
  for (size_t w = 0; w < m.walls.size(); ++w)
    for (size_t i = 0; i < q.size(); ++i)
      if (!(dot(q.position(i) - m.walls[w].point, m.walls[w].normal) > 0.0))
        init.fail("checkpoint", fmt::format("particle {} at ({:.6g}, {:.6g}, {:.6g}) m lies behind [[wall]] {}",
                                            q.id[i], q.x[i], q.y[i], q.z[i], w));
}

void read_domain(const TableReader& root, Model& m) {
  const auto t = root.table("domain");
  if (!t) return;
  t->allow_only({"periodic", "lower", "upper"});
  if (const toml::array* a = t->array("periodic")) {
    if (a->size() != 3) t->fail("periodic", "must be three booleans [x, y, z]");
    for (size_t k = 0; k < 3; ++k) {
      const auto b = a->get(k)->as_boolean();
      if (!b) t->fail("periodic", "must be three booleans [x, y, z]");
      m.domain.periodic[k] = b->get();
    }
  }
  const bool any = m.domain.periodic[0] || m.domain.periodic[1] || m.domain.periodic[2];
  if (any || t->has("lower") || t->has("upper")) {
    m.domain.lower = t->vec3("lower");
    m.domain.upper = t->vec3("upper");
    const Vec3 len = m.domain.length();
    const double l[3] = {len.x, len.y, len.z};
    for (int k = 0; k < 3; ++k)
      if (m.domain.periodic[k] && !(l[k] > 0.0)) t->fail("upper", "must exceed lower on every periodic axis");
  }
}

void read_record(const TableReader& root, const Model& m, Scenario& sc, size_t n_particles, int64_t& every) {
  const auto t = root.table("record");
  if (!t) return;
  t->allow_only({"every", "particles", "contacts", "wall_contacts"});
  every = t->integer("every", 1);
  if (every < 1) t->fail("every", "must be >= 1 (steps between rows)");
  auto id = [&](std::string_view key, const toml::node* n, size_t limit, const char* what) {
    const auto v = n ? n->as_integer() : nullptr;
    if (limit == 0 || !v || v->get() < 0 || static_cast<size_t>(v->get()) >= limit)
      t->fail(key, fmt::format("must hold {} numbers from 0 to {}", what, int64_t(limit) - 1));
    return static_cast<int32_t>(v->get());
  };
  if (const toml::array* a = t->array("particles"))
    for (const auto& n : *a) sc.record.particles.push_back(id("particles", &n, n_particles, "particle"));
  auto pairs = [&](std::string_view key, size_t second_limit, const char* what,
                   std::vector<std::array<int32_t, 2>>& out) {
    const toml::array* a = t->array(key);
    if (!a) return;
    for (const auto& n : *a) {
      const auto pr = n.as_array();
      if (!pr || pr->size() != 2) t->fail(key, fmt::format("must be a list of [particle, {}] pairs", what));
      out.push_back({id(key, pr->get(0), n_particles, "particle"), id(key, pr->get(1), second_limit, what)});
    }
  };
  pairs("contacts", n_particles, "particle", sc.record.contacts);
  for (const auto& c : sc.record.contacts)
    if (c[0] == c[1]) t->fail("contacts", "pairs two different particles");
  if (t->has("wall_contacts") && m.walls.empty()) t->fail("wall_contacts", "needs at least one [[wall]]");
  pairs("wall_contacts", m.walls.size(), "wall", sc.record.wall_contacts);
}

// A duration or interval as a whole number of steps: at most max_steps.
int64_t step_count(const TableReader& t, std::string_view key, double seconds, double dt, bool round_up) {
  const double n = seconds / dt;
  if (!(n <= max_steps))
    t.fail(key, fmt::format("is {:.3g} time steps of {:.3g} s; at most {:.0e} steps are allowed", n, dt,
                            double(max_steps)));
  return round_up ? static_cast<int64_t>(std::ceil(n - 1e-9)) : std::max<int64_t>(1, std::llround(n));
}

int64_t steps_for(const TableReader& t, std::string_view key, double dt, int64_t fallback) {
  if (!t.has(key)) return fallback;
  const double seconds = t.positive(key);
  // Shorter than half a step would silently become every step (a 50,000-particle
  // frame each step); say so instead.
  if (seconds < 0.5 * dt)
    t.fail(key, fmt::format("is {:.3g} time steps of {:.3g} s; an output interval must be at least one time step",
                            seconds / dt, dt));
  return step_count(t, key, seconds, dt, false);
}

// A stage name becomes a file name (<name>.chk): letters, digits, '_', '-'
// and '.', not first; unique; not "final" (final.chk is the run's end).
void check_stage_name(const TableReader& t, const std::string& name, const std::vector<StageSpec>& before) {
  const bool chars = std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '.';
  });
  if (name.empty() || !chars || name.front() == '.' || name.size() > 64)
    t.fail("name", fmt::format("'{}' must be 1 to 64 letters, digits, '_', '-' or '.' (not first): it names the "
                               "file <name>.chk",
                               name));
  if (name == "final") t.fail("name", "'final' is taken by final.chk, the end of the run; choose another");
  for (const StageSpec& st : before)
    if (st.name == name) t.fail("name", fmt::format("'{}' names an earlier stage too; stage names must differ", name));
}

// Output intervals (s) -> step counts, from a table ([output] or a [[stage]]).
OutputSpec read_output_intervals(const TableReader& t, double dt, const OutputSpec& fallback) {
  OutputSpec o = fallback;
  o.frame_every = steps_for(t, "frame_interval", dt, fallback.frame_every);
  o.checkpoint_every = steps_for(t, "checkpoint_interval", dt, fallback.checkpoint_every);
  o.monitor_every = steps_for(t, "monitor_interval", dt, fallback.monitor_every);
  return o;
}

void read_stages(const TableReader& root, const TableReader& sim, Scenario& sc, const Model& base,
                 const OutputSpec& output) {
  const auto stages = tables_of(root, "stage");
  const double dt = base.time_step;
  if (stages.empty()) {
    StageSpec st;
    st.name = "run";
    st.model = base;
    st.duration = sim.positive("duration");
    st.steps = step_count(sim, "duration", st.duration, dt, true);
    st.output = output;
    sc.stages.push_back(st);
  } else if (sim.has("duration")) {
    sim.fail("duration", "is given per [[stage]] when there are stages; remove it here");
  }
  for (const auto& t : stages) {
    t.allow_only({"name", "duration", "drum_speed", "drum_speed_schedule", "gravity", "global_damping",
                  "global_damping_window", "stop_max_speed", "stop_after", "frame_interval",
                  "checkpoint_interval", "monitor_interval"});
    StageSpec st;
    st.name = t.string("name", fmt::format("stage{}", sc.stages.size()));
    check_stage_name(t, st.name, sc.stages);
    st.model = base;
    st.duration = t.positive("duration");
    st.steps = step_count(t, "duration", st.duration, dt, true);
    if (t.has("drum_speed") || t.has("drum_speed_schedule")) {
      if (!base.drum) t.fail("drum_speed", "needs a [drum]");
      st.model.drum->speed =
          scenario_sections::read_speed(t, "drum_speed", "drum_speed_schedule", base.drum->speed);
    }
    st.model.gravity = t.vec3("gravity", base.gravity);
    if (base.dimension == 2 && st.model.gravity.z != 0.0) t.fail("gravity", "must have z = 0 in a 2D run");
    st.model.global_damping = t.number("global_damping", base.global_damping);
    if (st.model.global_damping < 0.0) t.fail("global_damping", "must be >= 0 (1/s)");
    if (const toml::array* w = t.array("global_damping_window")) {
      if (!finite_pair(w, st.model.global_damping_start, st.model.global_damping_end))
        t.fail("global_damping_window", "must be [start_s, end_s] in stage time, finite numbers");
      if (!(st.model.global_damping_end > st.model.global_damping_start))
        t.fail("global_damping_window", "end must exceed start");
    }
    st.stop_max_speed = t.number("stop_max_speed", 0.0);
    if (st.stop_max_speed < 0.0) t.fail("stop_max_speed", "must be >= 0 (m/s)");
    st.stop_after = t.number("stop_after", 0.0);
    st.output = read_output_intervals(t, dt, output);
    if (st.stop_max_speed > 0.0 && st.output.monitor_every == 0)
      st.output.monitor_every = std::max<int64_t>(1, std::llround(1e-3 / dt));  // test every 1 ms
    sc.stages.push_back(st);
  }
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& file, State* saved) {
  const toml::table doc = parse_text(text, file);
  const TableReader root(doc, file, "");
  root.allow_only({"simulation", "domain", "material", "contact", "wall", "drum", "fill", "particle", "initial",
                   "stage", "output", "record", "spray"});
  Scenario sc;
  sc.file = file;
  Model m;

  const auto sim = root.table("simulation");
  if (!sim) root.fail("simulation", "is required: a [simulation] table");
  sim->allow_only({"dimension", "duration", "time_step", "time_step_fraction", "allow_supercritical_time_step",
                   "gravity", "global_damping", "skin", "sort_interval"});
  m.dimension = static_cast<int>(sim->integer("dimension", 3));
  if (m.dimension != 2 && m.dimension != 3) sim->fail("dimension", "must be 2 or 3");
  m.gravity = sim->vec3("gravity", {0.0, -9.81, 0.0});
  if (m.dimension == 2 && m.gravity.z != 0.0) sim->fail("gravity", "must have z = 0 in a 2D run");
  m.global_damping = sim->number("global_damping", 0.0);
  if (m.global_damping < 0.0) sim->fail("global_damping", "must be >= 0 (1/s)");

  read_domain(root, m);
  read_materials(root, m);
  std::vector<bool> defined;
  read_contacts(root, m, defined);
  std::vector<int> wall_lines, particle_lines;
  read_walls(root, m, wall_lines);
  scenario_sections::read_drum(root, m);
  scenario_sections::read_sprays(root, m);

  if (saved) {  // a resumed run: the particles are the checkpoint's
    sc.state = std::move(*saved);
    particle_lines.assign(sc.state.particles.size(), 0);
    if (sc.state.particles.size() == 0) root.fail("particle", "or [fill] is required: the run has no particles");
  } else if (const auto init = root.table("initial")) {
    read_initial(*init, root, m, sc);
    particle_lines.assign(sc.state.particles.size(), init->line());
  } else {
    scenario_sections::read_fill(root, m, sc.state, particle_lines);
    read_particles(root, m, sc.state, particle_lines);
    if (sc.state.particles.size() == 0) root.fail("particle", "or [fill] is required: the run has no particles");
  }
  scenario_sections::add_wall_layer(root, m, sc.state, particle_lines);
  sc.state.particles.shrink_to_fit();
  if (!(m.drum && m.drum->wall_layer.size() > 0))
    for (size_t i = 0; i < sc.state.particles.size(); ++i)
      if (sc.state.particles.fixed(i))
        root.fail(saved ? "drum" : "initial",
                  "the saved state has wall beads (a [drum.wall_layer]); this scenario has none");
  check_pairs_defined(root, m, sc.state, defined, particle_lines, wall_lines);
  scenario_sections::check_spray_bonds(root, m, sc.state.particles);

  // Time step: a fraction of the Rayleigh critical step (A.48-A.49), or given.
  const Particles& p = sc.state.particles;
  std::vector<double> smallest(m.materials.size(), 0.0);
  double r_min = std::numeric_limits<double>::infinity(), d_sum = 0.0;
  size_t bed = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    double& s = smallest[p.material[i]];
    s = s > 0.0 ? std::min(s, p.radius[i]) : p.radius[i];
    r_min = std::min(r_min, p.radius[i]);
    if (p.fixed(i)) continue;  // the bed's mean, without wall beads
    d_sum += 2.0 * p.radius[i];
    ++bed;
  }
  sc.mean_diameter = d_sum / double(bed);
  sc.critical_time_step = critical_time_step(m.materials, smallest);
  if (sim->has("time_step") && sim->has("time_step_fraction"))
    sim->fail("time_step_fraction", "and time_step both set the step; give one");
  const double fraction = sim->number("time_step_fraction", 0.2);
  if (!(fraction > 0.0)) sim->fail("time_step_fraction", "must be > 0");
  m.time_step = sim->has("time_step") ? sim->positive("time_step") : fraction * sc.critical_time_step;
  m.critical_time_step = sc.critical_time_step;
  const bool override_step = sim->boolean("allow_supercritical_time_step", false);
  if (m.time_step > sc.critical_time_step && !override_step)
    sim->fail(sim->has("time_step") ? "time_step" : "time_step_fraction",
              fmt::format("gives a time step of {:.4g} s, above the critical time step {:.4g} s (Rayleigh, "
                          "thesis A.48); lower it or set allow_supercritical_time_step = true",
                          m.time_step, sc.critical_time_step));
  m.skin = sim->has("skin") ? sim->positive("skin") : 0.2 * r_min;
  // Re-sorting along the cell grid (neighbor/resort.hpp): by default every
  // kSortInterval-th build, for a bed too large for the cache.
  m.sort_interval = sim->integer("sort_interval", p.size() >= kSortParticles ? kSortInterval : 0);
  if (m.sort_interval < 0) sim->fail("sort_interval", "must be >= 0 (list builds between re-sorts; 0: never)");

  OutputSpec output;
  if (const auto out = root.table("output")) {
    out->allow_only({"frame_interval", "checkpoint_interval", "monitor_interval", "vtk", "hdf5"});
    output = read_output_intervals(*out, m.time_step, output);
    sc.write_vtk = out->boolean("vtk", true);
    sc.write_hdf5 = out->boolean("hdf5", true);
  }
  read_record(root, m, sc, p.size(), output.record_every);
  read_stages(root, *sim, sc, m, output);

  check_periodic_positions(sc, particle_lines,
                           saved                            ? "the checkpoint's "
                           : sc.initial_checkpoint.empty() ? ""
                                                            : "key 'initial.checkpoint': the saved state's ");
  if (!saved && sc.initial_checkpoint.empty()) check_overlaps(sc, particle_lines, wall_lines);
  if (!saved) scenario_sections::check_inside_drum(sc, particle_lines, !sc.initial_checkpoint.empty());
  scenario_sections::check_drum_shape(root, sc);
  return sc;
}

// The text of a scenario file: a regular file of at most max_scenario_bytes
// (not a directory, device or pipe, which could be read forever).
std::string read_scenario_text(const std::string& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || !fs::exists(st)) throw Error(fmt::format("{}: cannot open scenario file: no such file", file));
  if (fs::is_directory(st)) throw Error(fmt::format("{}: is a directory, not a scenario file", file));
  if (!fs::is_regular_file(st)) throw Error(fmt::format("{}: is not a regular file (a scenario is a TOML text file)", file));
  const auto size = fs::file_size(file, ec);
  if (!ec && size > max_scenario_bytes)
    throw Error(fmt::format("{}: {} bytes is too large for a scenario file (at most {})", file, size,
                            max_scenario_bytes));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot open scenario file: {}", file, std::strerror(errno)));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Scenario load_scenario(const std::string& file) { return parse_scenario(read_scenario_text(file), file); }

Scenario load_run_scenario(const std::string& run_directory, State* saved, RunUse use) {
  const std::filesystem::path dir = run_directory;
  // Resuming (saved) needs the checkpoint's format; reading frames only theirs.
  const RunIdentity id = read_run_identity(dir, saved ? RunUse::resume : use);
  return parse_scenario(read_scenario_text((dir / "scenario.toml").string()), id.source, saved);
}

}  // namespace drumdem
