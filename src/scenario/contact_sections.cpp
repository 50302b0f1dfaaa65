// [[contact]] tables, read from the law declarations of the registry
// (contact/law_registry.hpp): the keys a table may hold, each law's
// parameters and their rules, and the combinations refused all come from
// there, so a new law needs nothing here.
#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

#include "contact/law_registry.hpp"
#include "scenario/sections.hpp"

namespace drumdem::scenario_sections {
namespace {

constexpr LawSlot kSlots[] = {LawSlot::normal, LawSlot::tangential, LawSlot::damping, LawSlot::rolling};
constexpr std::string_view kDefault[] = {"hertz", "mindlin_deresiewicz", "critical_ratio", "none"};

// Every key some law of some slot declares, plus the table's own.
std::vector<std::string_view> known_keys() {
  std::vector<std::string_view> keys{"materials", "normal", "tangential", "damping", "rolling"};
  for (LawSlot slot : kSlots)
    for (const LawInfo& law : laws_in(slot))
      for (const ParamSpec& p : law.params)
        if (std::find(keys.begin(), keys.end(), p.key) == keys.end()) keys.push_back(p.key);
  return keys;
}

LawId read_law(const TableReader& t, LawSlot slot, std::string_view fallback) {
  const std::string_view key = slot_name(slot);
  const std::string name = t.string(key, std::string(fallback));
  if (const auto id = find_law(slot, name)) return *id;
  std::string known;
  for (const LawInfo& law : laws_in(slot)) known += fmt::format("{}{}", known.empty() ? "" : ", ", law.name);
  t.fail(key, fmt::format("'{}' is not a known law (known: {})", name, known));
}

void check_rule(const TableReader& t, const ParamSpec& spec, double v) {
  switch (spec.rule) {
    case ParamRule::positive:
      if (!(v > 0.0)) t.fail(spec.key, fmt::format("must be > 0 (got {})", v));
      break;
    case ParamRule::non_negative:
      if (!(v >= 0.0)) t.fail(spec.key, fmt::format("must be >= 0 (got {})", v));
      break;
    case ParamRule::below_one:
      if (!(v >= 0.0 && v < 1.0)) t.fail(spec.key, fmt::format("must lie in [0, 1) (got {})", v));
      break;
    case ParamRule::restitution:
      if (!(v > 0.0 && v <= 1.0)) t.fail(spec.key, fmt::format("must lie in (0, 1] (got {})", v));
      break;
  }
}

// The laws of other choices that declare `key`, as `normal = "thornton"`.
std::string owners_of(std::string_view key) {
  std::string out;
  for (LawSlot slot : kSlots)
    for (const LawInfo& law : laws_in(slot))
      for (const ParamSpec& p : law.params)
        if (p.key == key) out += fmt::format("{}{} = \"{}\"", out.empty() ? "" : " or ", slot_name(slot), law.name);
  return out;
}

}  // namespace

void read_contacts(const TableReader& root, Model& m, std::vector<bool>& defined) {
  const size_t nm = m.materials.size();
  m.pair_params.assign(nm * nm, PairParams{});
  defined.assign(nm * nm, false);
  const std::vector<std::string_view> keys = known_keys();
  for (const auto& t : tables_of(root, "contact")) {
    for (const auto& [k, v] : t.raw())
      if (std::find(keys.begin(), keys.end(), k.str()) == keys.end()) {
        std::string list;
        for (auto a : keys) list += fmt::format("{}{}", list.empty() ? "" : ", ", a);
        t.fail(k.str(), fmt::format("is not a known key here (known: {})", list));
      }
    const toml::array* pair = t.array("materials");
    if (!pair) t.fail("materials", "is required: [\"material_a\", \"material_b\"]");
    if (pair->size() != 2 || !pair->get(0)->is_string() || !pair->get(1)->is_string())
      t.fail("materials", "must be two material names [\"a\", \"b\"]");
    int ab[2];
    for (size_t k = 0; k < 2; ++k) {
      const std::string name = pair->get(k)->as_string()->get();
      ab[k] = m.material_index(name);
      if (ab[k] < 0) t.fail("materials", fmt::format("names material '{}', which no [[material]] defines", name));
    }
    if (defined[ab[0] * nm + ab[1]])
      t.fail("materials",
             fmt::format("pair {}-{} has a [[contact]] already", m.materials[ab[0]].name, m.materials[ab[1]].name));
    if (m.materials[ab[0]].rigid && m.materials[ab[1]].rigid)
      t.fail("materials", fmt::format("'{}' and '{}' are both rigid: two rigid bodies have no contact stiffness",
                                      m.materials[ab[0]].name, m.materials[ab[1]].name));
    LawChoice choice;
    choice.normal = read_law(t, LawSlot::normal, kDefault[0]);
    choice.tangential = read_law(t, LawSlot::tangential, kDefault[1]);
    choice.damping = read_law(t, LawSlot::damping, kDefault[2]);
    choice.rolling = read_law(t, LawSlot::rolling, kDefault[3]);
    if (const std::string why = incompatibility(choice); !why.empty()) t.fail("tangential", why);

    PairParams p = make_pair_params(m.materials[ab[0]], m.materials[ab[1]], choice, 0.0, 0.0, 0.0);
    std::vector<std::string_view> used{"materials", "normal", "tangential", "damping", "rolling"};
    const LawId ids[] = {choice.normal, choice.tangential, choice.damping, choice.rolling};
    for (size_t s = 0; s < std::size(kSlots); ++s) {
      const LawInfo& law = law_info(kSlots[s], ids[s]);
      for (const ParamSpec& spec : law.params) {
        used.push_back(spec.key);
        if (!spec.excludes.empty() && t.has(spec.key) && t.has(spec.excludes) && spec.key > spec.excludes)
          t.fail(spec.key, fmt::format("and {} both set the same quantity; give one", spec.excludes));
        if (!spec.required && !t.has(spec.key)) continue;
        const double v = t.number(spec.key);
        check_rule(t, spec, v);
        spec.set(p, v);
      }
    }
    for (const auto& [k, v] : t.raw())
      if (std::find(used.begin(), used.end(), k.str()) == used.end())
        t.fail(k.str(), fmt::format("is used only by {}; remove it", owners_of(k.str())));
    m.set_pair(ab[0], ab[1], p);
    defined[ab[0] * nm + ab[1]] = defined[ab[1] * nm + ab[0]] = true;
  }
}

}  // namespace drumdem::scenario_sections
