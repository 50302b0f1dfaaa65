#include "contact/law_registry.hpp"

#include <algorithm>
#include <cstddef>
#include <fmt/format.h>

namespace drumdem {
namespace {

// Names of the laws of `slot` with the given adhesive flag, as "\"a\", \"b\"".
std::string names_where(LawSlot slot, bool adhesive) {
  std::string out;
  for (const LawInfo& l : laws_in(slot))
    if (l.adhesive == adhesive) out += fmt::format("{}\"{}\"", out.empty() ? "" : ", ", l.name);
  return out;
}

bool declares(const LawInfo& law, std::string_view key) {
  return std::any_of(law.params.begin(), law.params.end(), [&](const ParamSpec& s) { return s.key == key; });
}

}  // namespace

std::span<const LawInfo> laws_in(LawSlot slot) {
  switch (slot) {
    case LawSlot::normal:
      return NormalLaws::infos;
    case LawSlot::tangential:
      return TangentialLaws::infos;
    case LawSlot::damping:
      return DampingLaws::infos;
    case LawSlot::rolling:
      break;
  }
  return RollingLaws::infos;
}

const LawInfo& law_info(LawSlot slot, LawId id) {
  const auto all = laws_in(slot);
  return all[std::min<size_t>(id, all.size() - 1)];
}

std::optional<LawId> find_law(LawSlot slot, std::string_view name) {
  const auto all = laws_in(slot);
  for (size_t k = 0; k < all.size(); ++k)
    if (all[k].name == name) return static_cast<LawId>(k);
  return std::nullopt;
}

std::string_view slot_name(LawSlot slot) {
  switch (slot) {
    case LawSlot::normal:
      return "normal";
    case LawSlot::tangential:
      return "tangential";
    case LawSlot::damping:
      return "damping";
    case LawSlot::rolling:
      break;
  }
  return "rolling";
}

std::string incompatibility(const LawChoice& c) {
  const LawInfo &normal = law_info(LawSlot::normal, c.normal),
                &tangential = law_info(LawSlot::tangential, c.tangential);
  if (tangential.adhesive && !normal.adhesive)
    return fmt::format("\"{}\" needs an adhesive normal law (normal = {}), not normal = \"{}\"", tangential.name,
                       names_where(LawSlot::normal, true), normal.name);
  if (normal.adhesive && tangential.caps_at_mu_n)
    return fmt::format(
        "\"{}\" slides at mu N, which the tension of normal = \"{}\" makes negative; use {} or "
        "\"none\"",
        tangential.name, normal.name, names_where(LawSlot::tangential, true));
  return "";
}

size_t history_bytes(const LawChoice& c) {
  return law_info(LawSlot::normal, c.normal).history_bytes + law_info(LawSlot::tangential, c.tangential).history_bytes +
         law_info(LawSlot::damping, c.damping).history_bytes + law_info(LawSlot::rolling, c.rolling).history_bytes;
}

bool has_rolling(const Model& model) {
  for (const PairParams& p : model.pair_params)
    if (p.laws.rolling != 0) return true;
  return false;
}

PairParams make_pair_params(const Material& a, const Material& b, LawChoice laws, double friction, double damping_ratio,
                            double yield_pressure) {
  PairParams p = elastic_pair_params(a, b);
  p.laws = laws;
  const LawInfo &normal = law_info(LawSlot::normal, laws.normal),
                &tangential = law_info(LawSlot::tangential, laws.tangential),
                &damping = law_info(LawSlot::damping, laws.damping);
  p.beyond_contact = normal.beyond_contact;
  if (declares(tangential, "friction")) p.friction = friction;
  if (declares(damping, "damping_ratio")) p.damping_ratio = damping_ratio;
  if (declares(normal, "yield_pressure")) p.yield_pressure = yield_pressure;
  derive_yield_constants(p);
  return p;
}

double beyond_contact_reach(const Model& model, double max_radius) {
  double reach = 0.0;
  for (const PairParams& p : model.pair_params) {
    if (!p.beyond_contact) continue;
    reach = std::max(reach, with_law<NormalLaws>(p.laws.normal, [&]<class NL>() {
                       if constexpr (NL::info.beyond_contact)
                         return NL::reach(p, 0.5 * max_radius);
                       else
                         return 0.0;
                     }));
  }
  return reach;
}

void carried_history(const PairParams& p, ContactHistory& h) {
  with_law<NormalLaws>(p.laws.normal, [&]<class NL>() {
    if constexpr (requires { NL::carry(p, h); })
      NL::carry(p, h);
    else if (NL::info.history_bytes <= offsetof(ContactHistory, max_force))
      h.max_force = 0.0;
  });
}

double fresh_normal_force(const PairParams& p, double effective_radius, double overlap) {
  return with_law<NormalLaws>(p.laws.normal, [&]<class NL>() {
    ContactHistory fresh;
    ContactGeometry g;
    g.overlap = overlap;
    g.effective_radius = effective_radius;
    g.effective_mass = 0.0;
    return NL::step(p, g, fresh).force;
  });
}

}  // namespace drumdem
