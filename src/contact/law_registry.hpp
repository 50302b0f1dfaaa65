// The registry of contact laws: one list per slot (normal, tangential,
// damping). A law's id is its place in its list; its declaration (name,
// parameters, history, reach) is in the law's struct (contact/law_info.hpp).
// Adding a law is writing its struct and adding it to its list here: the
// scenario parser, the dispatch of the pair loop, walls and drum, and the
// renderer read the lists and nothing law-specific.
#pragma once
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <tuple>

#include "contact/dashpot.hpp"
#include "contact/law_info.hpp"
#include "contact/normal_law.hpp"
#include "contact/rolling_law.hpp"
#include "contact/tangential_law.hpp"
#include "model/material.hpp"
#include "model/model.hpp"

namespace drumdem {

template <class... L>
struct LawList {
  static constexpr size_t size = sizeof...(L);
  template <size_t I>
  using at = std::tuple_element_t<I, std::tuple<L...>>;
  static constexpr LawInfo infos[] = {L::info...};
};

using NormalLaws = LawList<Hertz, Thornton1997, Jkr>;
using TangentialLaws = LawList<MindlinDeresiewicz, MindlinNoSlip, NoTangential, ThorntonAdhesive>;
using DampingLaws = LawList<CriticalRatioDashpot, NoDashpot>;
using RollingLaws = LawList<NoRolling, ConstantTorqueRolling, ViscousRolling, EpsdRolling>;

namespace law_detail {
template <class L, class... Ls>
constexpr LawId index_in(LawList<Ls...>) {
  LawId k = 0, found = 0;
  ((std::is_same_v<L, Ls> ? (found = k, ++k) : ++k), ...);
  return found;
}
template <LawSlot S>
struct list_of;
template <>
struct list_of<LawSlot::normal> {
  using type = NormalLaws;
};
template <>
struct list_of<LawSlot::tangential> {
  using type = TangentialLaws;
};
template <>
struct list_of<LawSlot::damping> {
  using type = DampingLaws;
};
template <>
struct list_of<LawSlot::rolling> {
  using type = RollingLaws;
};
}  // namespace law_detail

// The id of law L in its slot's list.
template <class L>
inline constexpr LawId law_id = law_detail::index_in<L>(typename law_detail::list_of<L::info.slot>::type{});

// A choice by types, for code that builds models directly (tests, benches).
template <class Normal, class Tangential, class Damping = CriticalRatioDashpot, class Rolling = NoRolling>
inline constexpr LawChoice laws_of{law_id<Normal>, law_id<Tangential>, law_id<Damping>, law_id<Rolling>};

// The declarations of a slot, in id order.
std::span<const LawInfo> laws_in(LawSlot slot);
const LawInfo& law_info(LawSlot slot, LawId id);
std::optional<LawId> find_law(LawSlot slot, std::string_view name);
std::string_view slot_name(LawSlot slot);  // "normal", "tangential", "damping", "rolling": the scenario key
// Whether any pair of the model resists rolling (the step sums rolling torques only then).
bool has_rolling(const Model& model);
// Why the laws of `choice` cannot be combined, or "" if they can.
std::string incompatibility(const LawChoice& choice);
// Per-contact history the laws of `choice` keep, B.
size_t history_bytes(const LawChoice& choice);

// A pair's parameters from its two materials, its laws and their
// parameters (those a law does not declare are ignored).
PairParams make_pair_params(const Material& a, const Material& b, LawChoice laws, double friction, double damping_ratio,
                            double yield_pressure);

// f.template operator()<Law>() for the law of `id` in List (the last law if
// id is out of range). Inlined: one compare per law before it.
template <class List, size_t I = 0, class F>
[[gnu::always_inline]] inline decltype(auto) with_law(LawId id, F&& f) {
  using L = typename List::template at<I>;
  if constexpr (I + 1 == List::size) {
    return f.template operator()<L>();
  } else {
    if (id == I) return f.template operator()<L>();
    return with_law<List, I + 1>(id, static_cast<F&&>(f));
  }
}

// f.template operator()<Normal, Tangential>() for the laws of a pair.
template <class F>
[[gnu::always_inline]] inline decltype(auto) with_laws(const PairParams& p, F&& f) {
  return with_law<NormalLaws>(
      p.laws.normal, [&]<class NL>() __attribute__((always_inline))->decltype(auto) {
        return with_law<TangentialLaws>(
            p.laws.tangential, [&]<class TL>() __attribute__((always_inline))->decltype(auto) {
              return f.template operator()<NL, TL>();
            });
      });
}

// The rolling resistance torque on body 1 of one contact (D = double) or of
// a batch (D = Lanes), each lane by its own law id `law` (RollingLaws; 0:
// none, zero torque): the laws present run over all lanes, each lane keeps
// its own law's torque and spring (contact/rolling_law.hpp).
template <class D, size_t I = 1>
[[gnu::always_inline]] inline V3<D> rolling_torque_of(D law, const RollingInput<D>& in, double dt, V3<D>& spring) {
  if constexpr (I == RollingLaws::size) {
    return V3<D>{D{}, D{}, D{}};
  } else {
    using RL = typename RollingLaws::template at<I>;
    V3<D> torque = rolling_torque_of<D, I + 1>(law, in, dt, spring);
    const auto is = law == static_cast<double>(I);
    if (any_of(is)) {
      V3<D> kept = spring;
      torque = select(is, RL::template torque<D>(in, dt, kept), torque);
      if constexpr (RL::info.history_bytes > 0) spring = select(is, kept, spring);
    }
    return torque;
  }
}

// The rolling law's input for one contact of pair p.
inline RollingInput<double> rolling_input(const PairParams& p, const ContactGeometry& g, const NormalStep& ns) {
  const Vec3 n = g.normal, w = g.relative_spin;
  return {{n.x, n.y, n.z},   {w.x, w.y, w.z},     g.effective_radius, g.rolling_inertia,   ns.force,
          ns.contact_radius, p.effective_modulus, p.rolling_friction, p.rolling_viscosity, p.rolling_stiffness,
          p.rolling_damping};
}

// The rolling resistance torque on body 1 of one contact, its spring in h:
// the law of p alone (the same bits as its lane in rolling_torque_of).
[[gnu::always_inline]] inline Vec3 rolling_torque(const PairParams& p, const ContactGeometry& g, const NormalStep& ns,
                                                  double dt, ContactHistory& h) {
  return with_law<RollingLaws>(p.laws.rolling, [&]<class RL>() {
    V3<double> spring{h.rolling[0], h.rolling[1], h.rolling[2]};
    const V3<double> m = RL::template torque<double>(rolling_input(p, g, ns), dt, spring);
    if constexpr (RL::info.history_bytes > 0) {
      h.rolling[0] = spring.x;
      h.rolling[1] = spring.y;
      h.rolling[2] = spring.z;
    }
    return Vec3{m.x, m.y, m.z};
  });
}

// Whether the normal law NL holds the contact open at g.overlap: touching,
// or (a law that reaches beyond contact) an open contact it has not closed.
template <class NL>
[[gnu::always_inline]] inline bool contact_holds(const PairParams& p, const ContactGeometry& g,
                                                 const ContactHistory& h) {
  if constexpr (NL::info.beyond_contact)
    return NL::holds(p, g, h);
  else
    return g.overlap > 0.0;
}

// Whether the contacts of pair p carry their own surface energy
// (ContactHistory::surface_energy, JKR). A pass over the open contacts (a
// PairList slot that names an open contact, a wall or drum history with its
// active flag) may read and rewrite it between steps, as granulation bonds
// do; the value must stay within [0, p.max_surface_energy], which the model
// builder raises to the largest energy it will write (the neighbour list's
// reach follows it).
inline bool has_surface_energy(const PairParams& p) { return p.laws.normal == law_id<Jkr>; }

// A contact history that another law may have kept (a state started from
// another scenario's checkpoint): its normal part made what p's normal law
// keeps. A law that keeps less clears the rest; JKR takes the pair's
// surface energy, not the F* that Thornton (1997) left in the same bytes.
void carried_history(const PairParams& p, ContactHistory& h);

// The largest distance beyond touching at which a contact of two particles
// no larger than max_radius can stay open, over the model's pairs, m (0
// without adhesion): the neighbour list reaches this much further.
double beyond_contact_reach(const Model& model, double max_radius);

// The elastic normal force of a fresh contact at `overlap`, with no history
// (renderings of a frame that has none), N.
double fresh_normal_force(const PairParams& p, double effective_radius, double overlap);

}  // namespace drumdem
