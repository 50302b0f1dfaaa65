// Scenario texts shared by the scenario, contact-law and granulation tests, with helpers to
// edit them and to check the one-line FILE:LINE: key errors of bad input.
#pragma once
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "core/error.hpp"
#include "scenario/scenario.hpp"

namespace drumdem::test {

// A small 3D drum with end caps: glass beads, a steel drum wall, rubber caps,
// and an unused material ("spare") that meets nothing.
inline const std::string capped_drum = R"([simulation]
dimension = 3
duration = 1.0e-4
time_step_fraction = 0.2

[[material]]
name = "glass"
youngs_modulus = 70.0e9
poisson_ratio = 0.3
density = 2650.0

[[material]]
name = "steel"
youngs_modulus = 210.0e9
poisson_ratio = 0.29
density = 7850.0

[[material]]
name = "rubber"
youngs_modulus = 10.0e6
poisson_ratio = 0.45
density = 1100.0

[[material]]
name = "spare"
youngs_modulus = 1.0e9
poisson_ratio = 0.3
density = 1000.0

[[contact]]
materials = ["glass", "glass"]
friction = 0.35

[[contact]]
materials = ["glass", "steel"]
friction = 0.4

[[contact]]
materials = ["glass", "rubber"]
friction = 0.6

[drum]
radius = 0.01
length = 0.004
centre = [0.0, 0.0]
ends = "caps"
material = "steel"
cap_material = "rubber"

[fill]
region = "drum"
sizes = [[0.001, 40]]
material = "glass"
seed = 2
)";

// A small 3D slice with periodic ends (the shape of cascading-3d): glass
// beads, a settle stage at rest, then the drum turning.
inline const std::string periodic_slice = R"([simulation]
dimension = 3
time_step_fraction = 0.3
gravity = [0.0, -9.81, 0.0]

[[material]]
name = "bead"
youngs_modulus = 30.0e6
poisson_ratio = 0.3
density = 2440.0

[[contact]]
materials = ["bead", "bead"]
normal = "thornton"
yield_pressure = 3.0e28
tangential = "mindlin_deresiewicz"
friction = 0.35
damping_ratio = 0.1

[drum]
radius = 0.008
length = 0.003
centre = [0.0081, 0.0081]
ends = "periodic"
material = "bead"
incline = 5.0

[fill]
region = "drum"
sizes = [[0.0008, 120], [0.0010, 80]]
material = "bead"
seed = 4

[[stage]]
name = "settle"
duration = 0.05
drum_speed = 0.0
global_damping = 50.0

[[stage]]
name = "rotate"
duration = 0.01
drum_speed = 10.0
)";

// A 2D drum (radius 0.1 m at (0.01, -0.02)) with a regular wall layer of
// 4 mm beads 4.2 mm apart (too close for a 3 mm disc to reach the smooth
// wall between them), soft glass, a dashpot; PARTICLES is replaced by
// [[particle]] tables or a [fill] (boundary/wall_layer.hpp's tests).
inline const std::string rough_drum_2d = R"([simulation]
dimension = 2
time_step_fraction = 0.2
gravity = [0.0, -9.81, 0.0]

[[material]]
name = "glass"
youngs_modulus = 1.0e7
poisson_ratio = 0.25
density = 2500.0

[[material]]
name = "bead"
youngs_modulus = 2.0e7
poisson_ratio = 0.25
density = 2500.0

[[contact]]
materials = ["glass", "glass"]
normal = "hertz"
tangential = "mindlin_no_slip"
friction = 0.5
restitution = 0.5

[[contact]]
materials = ["glass", "bead"]
normal = "hertz"
tangential = "mindlin_no_slip"
friction = 0.5
restitution = 0.5

[drum]
radius = 0.1
centre = [0.01, -0.02]
material = "glass"

[drum.wall_layer]
diameter = 0.004
material = "bead"
spacing = 0.0042

PARTICLES

[[stage]]
name = "turn"
duration = 1.0
drum_speed = 2.0
)";

// One glass sphere at rest in free space, no gravity; CONTACT stands for the
// keys of its glass-glass [[contact]] (the law registry's tests fill it in).
inline const std::string glass_sphere = R"([simulation]
dimension = 3
duration = 1.0e-6
time_step = 1.0e-9
gravity = [0.0, 0.0, 0.0]

[[material]]
name = "glass"
youngs_modulus = 70.0e9
poisson_ratio = 0.3
density = 2650.0

[[contact]]
materials = ["glass", "glass"]
CONTACT

[[particle]]
position = [0.0, 0.0, 0.0]
radius = 1.0e-3
material = "glass"
)";

// `text` with the first `from` replaced by `to` (the test fails if `from` is absent).
inline std::string edited(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return text;
  return text.replace(at, from.size(), to);
}

// glass_sphere 2 mm above a plane wall of a rigid material ("floor").
inline std::string glass_sphere_on_rigid_floor() {
  std::string text = edited(glass_sphere, "[[contact]]", "[[material]]\nname = \"floor\"\nrigid = true\n\n[[contact]]");
  text = edited(text, "CONTACT",
                "friction = 0.3\n\n[[contact]]\nmaterials = [\"glass\", \"floor\"]\nfriction = 0.3\n\n"
                "[[wall]]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 1.0, 0.0]\nmaterial = \"floor\"");
  return edited(text, "position = [0.0, 0.0, 0.0]", "position = [0.0, 0.002, 0.0]");
}

// Line (1-based) of the first occurrence of `fragment` in `text`.
inline int line_of(const std::string& text, const std::string& fragment) {
  const size_t at = text.find(fragment);
  EXPECT_NE(at, std::string::npos) << fragment;
  int line = 1;
  for (size_t k = 0; k < at && k < text.size(); ++k) line += text[k] == '\n';
  return line;
}

// Loading `text` as FILE fails with one line containing every fragment.
inline void expect_scenario_error(const std::string& text, const std::string& file,
                                  std::initializer_list<std::string> fragments) {
  try {
    parse_scenario(text, file);
    ADD_FAILURE() << "no error; expected: " << *fragments.begin();
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    EXPECT_EQ(msg.rfind(file + ":", 0), 0u) << msg;
    for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << "missing '" << f << "' in: " << msg;
  }
}

// The Table 6.2 spray (Bhimji 2009), with the source 2 mm above the capped
// drum's axis, switched on at 0.4 s.
inline const std::string table62_spray = R"(
[[spray]]
source = [0.0, 0.002, 0.002]
tilt = 50.0
cone_angle = 80.0
height = 0.0075
max_energy = 1.0
dry_out_factor = 5.0
max_dry_time = 0.157
start = 0.4
)";

// capped_drum with the glass beads' contact made JKR (dry: surface energy 0)
// with Thornton's adhesive friction, as a spray needs (a bond pulls through
// its contact's surface energy), and `spray` appended.
inline std::string wet_capped_drum(const std::string& spray = table62_spray) {
  return edited(capped_drum, "materials = [\"glass\", \"glass\"]\nfriction = 0.35",
                "materials = [\"glass\", \"glass\"]\nnormal = \"jkr\"\nsurface_energy = 0.0\n"
                "tangential = \"thornton_adhesive\"\nfriction = 0.35") +
         spray;
}

// periodic_slice with JKR beads (dry: surface energy 0) and Thornton's
// adhesive friction under a spray on from the start, straight down over the
// whole bed: the beads wet as they fall and bond where they land.
inline std::string wet_periodic_slice() {
  return edited(periodic_slice, "normal = \"thornton\"\nyield_pressure = 3.0e28\ntangential = \"mindlin_deresiewicz\"",
                "normal = \"jkr\"\nsurface_energy = 0.0\ntangential = \"thornton_adhesive\"") +
         R"(
[[spray]]
source = [0.0081, 0.0140, 0.0015]
axis = [0.0, -1.0, 0.0]
cone_angle = 120.0
height = 0.012
max_energy = 1.0
dry_out_factor = 5.0
max_dry_time = 0.157
wetting_time = 1e-3
bond_drying_time = 0.01
)";
}

}  // namespace drumdem::test
