// The law registry (contact/law_registry.hpp): declarations are complete and
// consistent, ids round-trip through names, the dispatch reaches each law, and
// the scenario parser reads [[contact]] tables from the declarations alone.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <set>
#include <string>

#include "contact/law_registry.hpp"
#include "contact/pair_force.hpp"
#include "core/error.hpp"
#include "scenario/scenario.hpp"
#include "state/contact_history.hpp"
#include "support/scenario_texts.hpp"
#include "support/scenes.hpp"

namespace drumdem {
namespace {

constexpr LawSlot kSlots[] = {LawSlot::normal, LawSlot::tangential, LawSlot::damping};

TEST(LawRegistry, NamesUniqueAndIdsRoundTrip) {
  for (LawSlot slot : kSlots) {
    std::set<std::string_view> names;
    const auto laws = laws_in(slot);
    ASSERT_FALSE(laws.empty());
    for (size_t k = 0; k < laws.size(); ++k) {
      EXPECT_EQ(laws[k].slot, slot);
      EXPECT_TRUE(names.insert(laws[k].name).second) << laws[k].name;
      ASSERT_TRUE(find_law(slot, laws[k].name).has_value());
      EXPECT_EQ(*find_law(slot, laws[k].name), k);
      EXPECT_FALSE(laws[k].summary.empty());
      for (const ParamSpec& p : laws[k].params) {
        EXPECT_FALSE(p.unit.empty()) << p.key;
        EXPECT_NE(p.set, nullptr) << p.key;
      }
    }
    EXPECT_FALSE(find_law(slot, "no_such_law").has_value());
  }
  EXPECT_EQ(law_id<Hertz>, *find_law(LawSlot::normal, "hertz"));
  EXPECT_EQ(law_id<Thornton1997>, *find_law(LawSlot::normal, "thornton"));
  EXPECT_EQ(law_id<MindlinNoSlip>, *find_law(LawSlot::tangential, "mindlin_no_slip"));
  EXPECT_EQ(law_id<NoDashpot>, *find_law(LawSlot::damping, "none"));
}

// Each law's declared history fits the part of ContactHistory it owns.
TEST(LawRegistry, DeclaredHistoryFitsItsPart) {
  constexpr size_t normal_part = offsetof(ContactHistory, tangential);
  constexpr size_t rolling_part = sizeof(ContactHistory) - offsetof(ContactHistory, rolling);
  constexpr size_t tangential_part = offsetof(ContactHistory, rolling) - normal_part;
  static_assert(normal_part == 24 && tangential_part == 72 && rolling_part == 24);
  for (const LawInfo& l : laws_in(LawSlot::normal)) EXPECT_LE(l.history_bytes, normal_part) << l.name;
  for (const LawInfo& l : laws_in(LawSlot::tangential)) EXPECT_LE(l.history_bytes, tangential_part) << l.name;
  for (const LawInfo& l : laws_in(LawSlot::damping)) EXPECT_EQ(l.history_bytes, 0u) << l.name;
  for (const LawInfo& l : laws_in(LawSlot::rolling)) EXPECT_LE(l.history_bytes, rolling_part) << l.name;
  EXPECT_EQ(history_bytes(laws_of<Hertz, MindlinNoSlip, CriticalRatioDashpot, EpsdRolling>), 16u + 28u + 24u);
  EXPECT_EQ(history_bytes(laws_of<Hertz, MindlinNoSlip>), 16u + 28u);
  EXPECT_EQ(history_bytes(laws_of<Thornton1997, MindlinDeresiewicz>), 96u);
}

// The dispatch reaches the law the id names: a contact through contact_force
// equals the same contact through the law pair's template.
TEST(LawRegistry, DispatchReachesEachLawPair) {
  const Material g = test::glass();
  ContactGeometry geo;
  geo.normal = {0, 0, 1};
  geo.overlap = 2e-7;
  geo.relative_velocity = {0.01, 0.0, 0.02};
  geo.effective_radius = 5e-4;
  geo.effective_mass = 1e-6;
  for (size_t n = 0; n < NormalLaws::size; ++n)
    for (size_t t = 0; t < TangentialLaws::size; ++t) {
      const PairParams p = make_pair_params(g, g, {static_cast<LawId>(n), static_cast<LawId>(t), 0}, 0.3, 0.1, 1e8);
      ContactHistory a, b;
      const ContactForce via_id = contact_force(p, geo, 1e-8, a);
      const ContactForce via_type = with_law<NormalLaws>(static_cast<LawId>(n), [&]<class NL>() {
        return with_law<TangentialLaws>(static_cast<LawId>(t),
                                        [&]<class TL>() { return contact_force_of<NL, TL>(p, geo, 1e-8, b); });
      });
      EXPECT_EQ(via_id.normal, via_type.normal);
      EXPECT_TRUE(via_id.open);
      EXPECT_GT(via_id.normal, 0.0);
      EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0);
    }
}

TEST(LawRegistry, DryLawsReachNotBeyondContact) {
  Model m = test::uniform_model({test::glass()}, laws_of<Thornton1997, MindlinDeresiewicz>, 0.3, 0.1, 1e8);
  EXPECT_EQ(beyond_contact_reach(m, 1e-3), 0.0);
  EXPECT_FALSE(m.pair(0, 0).beyond_contact);
  ContactHistory h;
  ContactGeometry geo;
  geo.overlap = -1e-9;
  geo.effective_radius = 1e-3;
  EXPECT_FALSE(contact_force(m.pair(0, 0), geo, 1e-8, h).open);
}

// make_pair_params sets only what the chosen laws declare.
TEST(LawRegistry, PairParamsTakeOnlyDeclaredParameters) {
  const Material g = test::glass();
  const PairParams frictionless = make_pair_params(g, g, laws_of<Hertz, NoTangential>, 0.5, 0.2, 1e8);
  EXPECT_EQ(frictionless.friction, 0.0);
  EXPECT_EQ(frictionless.yield_pressure, 0.0);
  EXPECT_EQ(frictionless.damping_ratio, 0.2);
  const PairParams undamped =
      make_pair_params(g, g, laws_of<Thornton1997, MindlinDeresiewicz, NoDashpot>, 0.5, 0.2, 1e8);
  EXPECT_EQ(undamped.damping_ratio, 0.0);
  EXPECT_EQ(undamped.friction, 0.5);
  EXPECT_EQ(undamped.yield_pressure, 1e8);
}

std::string with_contact(const std::string& keys) {
  std::string s = test::glass_sphere;
  return s.replace(s.find("CONTACT"), 7, keys);
}

std::string error_of(const std::string& keys) {
  try {
    parse_scenario(with_contact(keys), "c.toml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(LawRegistry, ParserReadsDeclaredParameters) {
  const Scenario sc = parse_scenario(
      with_contact("normal = \"thornton\"\nyield_pressure = 2e8\ntangential = \"mindlin_no_slip\"\nfriction = 0.4\n"
                   "damping = \"none\""),
      "c.toml");
  const PairParams& p = sc.model().pair(0, 0);
  EXPECT_EQ(p.laws.normal, law_id<Thornton1997>);
  EXPECT_EQ(p.laws.tangential, law_id<MindlinNoSlip>);
  EXPECT_EQ(p.laws.damping, law_id<NoDashpot>);
  EXPECT_EQ(p.yield_pressure, 2e8);
  EXPECT_EQ(p.friction, 0.4);
  EXPECT_EQ(p.damping_ratio, 0.0);
}

TEST(LawRegistry, ParserRefusesKeysOfLawsNotChosen) {
  const std::string e = error_of("damping = \"none\"\ndamping_ratio = 0.1\nfriction = 0.3");
  EXPECT_NE(e.find("c.toml:16: key 'contact[0].damping_ratio'"), std::string::npos) << e;
  EXPECT_NE(e.find("damping = \"critical_ratio\""), std::string::npos) << e;
  const std::string f = error_of("tangential = \"none\"\nfriction = 0.3");
  EXPECT_NE(f.find("contact[0].friction"), std::string::npos) << f;
  EXPECT_NE(f.find("tangential = \"mindlin_deresiewicz\""), std::string::npos) << f;
  const std::string g = error_of("damping = \"stokes\"\nfriction = 0.3");
  EXPECT_NE(g.find("'stokes' is not a known law (known: critical_ratio, none)"), std::string::npos) << g;
  const std::string h = error_of("friction = -0.3");
  EXPECT_NE(h.find("contact[0].friction' must be >= 0"), std::string::npos) << h;
}

TEST(LawRegistry, ParserReadsJkr) {
  const Scenario sc =
      parse_scenario(with_contact("normal = \"jkr\"\nsurface_energy = 0.25\ntangential = \"none\""), "c.toml");
  const PairParams& p = sc.model().pair(0, 0);
  EXPECT_EQ(p.laws.normal, law_id<Jkr>);
  EXPECT_TRUE(p.beyond_contact);
  EXPECT_EQ(p.surface_energy, 0.25);
  EXPECT_EQ(p.max_surface_energy, 0.25);
  EXPECT_GT(beyond_contact_reach(sc.model(), 1e-3), 0.0);
  // Zero is allowed: no adhesion until a granulation bond sets a contact's energy.
  EXPECT_EQ(error_of("normal = \"jkr\"\nsurface_energy = 0.0\ntangential = \"none\""), "");
}

TEST(LawRegistry, ParserReadsThorntonAdhesive) {
  const Scenario sc = parse_scenario(
      with_contact("normal = \"jkr\"\nsurface_energy = 0.25\ntangential = \"thornton_adhesive\"\nfriction = 0.4"),
      "c.toml");
  const PairParams& p = sc.model().pair(0, 0);
  EXPECT_EQ(p.laws.tangential, law_id<ThorntonAdhesive>);
  EXPECT_EQ(p.friction, 0.4);
  // The adhesive friction law needs the pull-off of an adhesive normal law.
  const std::string e = error_of("tangential = \"thornton_adhesive\"\nfriction = 0.4");
  EXPECT_NE(e.find("contact[0].tangential"), std::string::npos) << e;
  EXPECT_NE(e.find("\"thornton_adhesive\" needs an adhesive normal law (normal = \"jkr\")"), std::string::npos) << e;
}

TEST(LawRegistry, ParserRefusesBadJkr) {
  const std::string missing = error_of("normal = \"jkr\"\ntangential = \"none\"");
  EXPECT_NE(missing.find("c.toml:13: key 'contact[0].surface_energy'"), std::string::npos) << missing;
  EXPECT_NE(missing.find("required"), std::string::npos) << missing;
  const std::string negative = error_of("normal = \"jkr\"\nsurface_energy = -0.1\ntangential = \"none\"");
  EXPECT_NE(negative.find("c.toml:16: key 'contact[0].surface_energy' must be >= 0"), std::string::npos) << negative;
  // Friction capped at mu N cannot follow adhesive tension.
  const std::string md = error_of("normal = \"jkr\"\nsurface_energy = 0.1\nfriction = 0.3");
  EXPECT_NE(md.find("contact[0].tangential"), std::string::npos) << md;
  EXPECT_NE(md.find("\"mindlin_deresiewicz\" slides at mu N"), std::string::npos) << md;
  // A dry law given a surface energy.
  const std::string dry = error_of("surface_energy = 0.1\nfriction = 0.3");
  EXPECT_NE(dry.find("contact[0].surface_energy' is used only by normal = \"jkr\""), std::string::npos) << dry;
}

}  // namespace
}  // namespace drumdem
