// What every contact law declares (as LAMMPS's granular sub-models declare
// their coefficients, size_history and beyond_contact): its scenario name,
// its parameters with units and rules, the per-contact history it keeps and
// whether a contact can outlive the overlap. The registry
// (contact/law_registry.hpp) lists the laws; the scenario parser, the
// dispatch, the step and the renderer read these declarations and nothing
// law-specific. Also the kernel interface the laws share: the geometry of one
// contact in, the normal step out.
#pragma once
#include <cstdint>
#include <span>
#include <string_view>

#include "core/vec3.hpp"
#include "model/contact_model.hpp"

namespace drumdem {

// The check a parameter's value must pass.
enum class ParamRule : uint8_t {
  positive,      // > 0
  non_negative,  // >= 0
  below_one,     // in [0, 1)
  restitution,   // in (0, 1]
};

// One scenario key of a law, read from its [[contact]] table.
struct ParamSpec {
  std::string_view key;
  std::string_view unit;     // SI unit, "-" if none
  std::string_view meaning;  // what it is (messages, docs)
  ParamRule rule;
  bool required;                     // absent and not required: the field keeps its zero
  void (*set)(PairParams&, double);  // stores the (checked) value, converting if needed
  std::string_view excludes = {};    // another key of the same law that sets the same quantity
};

// Which part of a pair's contact law a law fills.
enum class LawSlot : uint8_t { normal, tangential, damping, rolling };

struct LawInfo {
  LawSlot slot;
  std::string_view name;     // scenario keyword
  std::string_view summary;  // the law and its source
  std::span<const ParamSpec> params;
  // Bytes of the per-contact history (state/contact_history.hpp) the law
  // reads and writes: the normal part holds 24 B, the tangential 72 B, the
  // rolling 24 B.
  uint16_t history_bytes;
  // Normal laws: a contact may stay open at overlap <= 0 (the law closes it).
  bool beyond_contact = false;
  // Normal laws: the law has a pull-off force (adhesion). Tangential laws:
  // the law needs one (its sliding force is mu (N + 2 N_c)).
  bool adhesive = false;
  // Tangential laws: the sliding force is mu N, which an adhesive normal law's
  // tension makes negative (the combination is refused).
  bool caps_at_mu_n = false;
};

// What the kernel needs to know about one contact. Body 1 is particle i, body
// 2 the other particle or the wall; normal points from body 1 to body 2.
struct ContactGeometry {
  Vec3 normal;              // unit, from body 1 to body 2
  double overlap = 0.0;     // delta = R1 + R2 - D (or R - distance to a wall), m; < 0 apart
  Vec3 relative_velocity;   // velocity of body 1's surface minus body 2's at the contact, m/s
  double effective_radius;  // R*, m (R for a wall)
  double effective_mass;    // m*, kg (m for a wall)
  // Read by a rolling law only (set where the pair's law is not "none").
  Vec3 relative_spin;            // omega_1 - omega_2 (a drum wall's omega is the drum's), rad/s
  double rolling_inertia = 0.0;  // I_r: 1/I_r = sum over the bodies of 1/(I + m R^2), kg m^2
};

// The normal law's step: elastic normal force and contact radius, with the
// normal force and its increment kept in the history.
struct NormalStep {
  double force;           // elastic normal force N, N
  double increment;       // N minus its value at the last step, N
  double contact_radius;  // a, m
  double pull_off = 0.0;  // N_c of an adhesive law (3 pi gamma R* for JKR), N; 0 without adhesion
};

// The force of one contact after its laws.
struct ContactForce {
  Vec3 force;                   // total force on body 1, N (body 2 gets the opposite)
  Vec3 tangential;              // total tangential force on body 2, N (torque: -R n x tangential on both)
  double normal = 0.0;          // total normal force, N (> 0 repulsive; the dashpot may make it < 0)
  double contact_radius = 0.0;  // a, m
  bool open = false;            // the contact holds after this step (false: it opened and its history was reset)
  Vec3 rolling;                 // rolling resistance torque on body 1, N m (body 2 gets the opposite)
};

}  // namespace drumdem
