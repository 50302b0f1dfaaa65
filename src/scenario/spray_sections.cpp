// [[spray]] tables: spray zones of a granulation run (thesis 6.2, 6.2.4,
// Table 6.2; docs/scenario-format.md).
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "contact/law_registry.hpp"
#include "scenario/sections.hpp"

namespace drumdem::scenario_sections {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

double positive_or(const TableReader& t, std::string_view key, double fallback, std::string_view unit) {
  if (!t.has(key)) return fallback;
  const double v = t.number(key);
  if (!(v > 0.0) || !std::isfinite(v)) t.fail(key, fmt::format("must be a finite number > 0 ({}), got {}", unit, v));
  return v;
}

// The source lies inside the drum (within its radius; between the caps of a capped drum).
void check_source_in_drum(const TableReader& t, const Model& m, const Spray& sp) {
  if (!m.drum) return;
  const Drum& d = *m.drum;
  const double r = std::hypot(sp.source.x - d.centre_x, sp.source.y - d.centre_y);
  if (!(r < d.radius))
    t.fail("source", fmt::format("({:.6g}, {:.6g}, {:.6g}) m lies {:.6g} m from the drum axis, outside the drum "
                                 "(radius {:.6g} m)",
                                 sp.source.x, sp.source.y, sp.source.z, r, d.radius));
  if (m.dimension == 3 && d.ends == DrumEnds::caps && !(sp.source.z > d.z_min && sp.source.z < d.z_min + d.length))
    t.fail("source", fmt::format("z = {:.6g} m lies outside the drum's length [{:.6g}, {:.6g}] m", sp.source.z, d.z_min,
                                 d.z_min + d.length));
}

}  // namespace

void read_sprays(const TableReader& root, Model& m) {
  for (const auto& t : tables_of(root, "spray")) {
    t.allow_only({"source", "tilt", "axis", "cone_angle", "height", "max_energy", "dry_out_factor", "max_dry_time",
                  "wetting_time", "bond_drying_time", "start", "stop", "model", "penetration_depth"});
    Spray sp;
    sp.source = t.vec3("source");
    if (m.dimension == 2 && sp.source.z != 0.0) t.fail("source", "must have z = 0 in a 2D run");
    if (t.has("tilt") && t.has("axis")) t.fail("axis", "and tilt both set the cone's axis; give one");
    if (t.has("axis")) {
      const Vec3 a = t.vec3("axis");
      if (!(norm(a) > 0.0)) t.fail("axis", "must be a non-zero vector (from the source into the cone)");
      sp.axis = (1.0 / norm(a)) * a;
      if (m.dimension == 2 && sp.axis.z != 0.0) t.fail("axis", "must have z = 0 in a 2D run");
    } else {
      // Eq 6.7 with the sign of thesis decision 8: the vertical cone turned by beta.
      const double beta = t.number("tilt", 0.0);
      if (!(std::fabs(beta) <= 180.0)) t.fail("tilt", fmt::format("must lie in [-180, 180] degrees (got {})", beta));
      sp.axis = {std::sin(beta * deg), -std::cos(beta * deg), 0.0};
    }
    const double theta = t.number("cone_angle");
    if (!(theta > 0.0 && theta < 180.0))
      t.fail("cone_angle", fmt::format("must lie in (0, 180) degrees (got {})", theta));
    sp.cone_angle = theta * deg;
    sp.height = t.positive("height");
    sp.max_energy = t.number("max_energy");
    if (!(sp.max_energy > 0.0) || !std::isfinite(sp.max_energy))
      t.fail("max_energy", fmt::format("must be > 0 (J/m^2, the largest wet surface energy), got {}", sp.max_energy));
    sp.dry_out_factor = t.number("dry_out_factor");
    if (!(sp.dry_out_factor >= 1.0) || !std::isfinite(sp.dry_out_factor))
      t.fail("dry_out_factor", fmt::format("must be >= 1 (dry bond energy / wet energy), got {}", sp.dry_out_factor));
    sp.max_dry_time = t.number("max_dry_time");
    if (!(sp.max_dry_time > 0.0) || !std::isfinite(sp.max_dry_time))
      t.fail("max_dry_time", fmt::format("must be > 0 (s), got {}", sp.max_dry_time));
    sp.wetting_time = positive_or(t, "wetting_time", 1.0, "s");
    sp.bond_drying_time = positive_or(t, "bond_drying_time", 1.0, "s");
    sp.start = t.number("start", 0.0);
    if (!(sp.start >= 0.0) || !std::isfinite(sp.start)) t.fail("start", "must be a finite time >= 0 (s)");
    if (t.has("stop")) {
      sp.stop = t.number("stop");
      if (!(sp.stop > sp.start)) t.fail("stop", fmt::format("must be later than start ({} s)", sp.start));
    }
    const std::string model = t.string("model", "thesis");
    if (model == "thesis") {
      sp.model = WettingModel::thesis;
      if (t.has("penetration_depth")) t.fail("penetration_depth", "belongs to model = \"depth\"");
    } else if (model == "depth") {
      sp.model = WettingModel::depth;
      if (!t.has("penetration_depth")) t.fail("model", "\"depth\" needs penetration_depth (m, d_m of eq 6.8)");
      sp.penetration_depth = t.positive("penetration_depth");
    } else {
      t.fail("model", fmt::format("'{}' is not a wetting model (known: thesis, depth)", model));
    }
    check_source_in_drum(t, m, sp);
    m.sprays.push_back(sp);
  }
}

void check_spray_bonds(const TableReader& root, Model& m, const Particles& particles) {
  if (m.sprays.empty()) return;
  const size_t nm = m.materials.size();
  std::vector<bool> present(nm, false);
  for (size_t i = 0; i < particles.size(); ++i) present[particles.material[i]] = true;
  const auto sprays = tables_of(root, "spray");
  const double reach = max_bond_energy(m.sprays);
  for (const auto& t : tables_of(root, "contact")) {
    const toml::array* pair = t.array("materials");
    const int a = m.material_index(pair->get(0)->as_string()->get());
    const int b = m.material_index(pair->get(1)->as_string()->get());
    if (!present[a] || !present[b]) continue;  // not a pair of particles: no bond forms there
    PairParams p = m.pair(a, b);
    if (!has_surface_energy(p))
      t.fail("normal",
             fmt::format("is \"{}\", but the [[spray]] at line {} wets particles of '{}' and '{}', whose bonds "
                         "pull through this contact's surface energy: set normal = \"jkr\" with "
                         "surface_energy = the dry value (0: dry particles do not stick)",
                         law_info(LawSlot::normal, p.laws.normal).name, sprays.front().line(), m.materials[a].name,
                         m.materials[b].name));
    // The neighbour list keeps a bonded pair listed until it separates at
    // the JKR overlap of the strongest bond (contact/law_registry.hpp).
    p.max_surface_energy = std::max({p.max_surface_energy, p.surface_energy, reach});
    m.set_pair(a, b, p);
  }
}

}  // namespace drumdem::scenario_sections
