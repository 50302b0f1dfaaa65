// Tangential contact laws as stateless kernels on the history struct.
//
// Mindlin-Deresiewicz is a template on its number type D (core/lanes.hpp):
// double for one contact, Lanes for two at once. Its path logic is written
// with selects, not branches: in a resting bed the increments change sign
// every few steps, which no predictor follows. What is rarely needed (a new
// contact's direction, the sliding cap, a re-based direction) stays behind a
// branch on "any lane needs it", so the common case does not wait for it.
//
// Each law is a struct with its declaration (contact/law_info.hpp) and
// compose(), which joins it to the normal step and the dashpot for one
// contact; Mindlin-Deresiewicz and the no-slip spring are also evaluated in
// lanes (MdBatch, contact/pair_force.hpp).
#pragma once
#include <cmath>
#include <cstdint>
#include <limits>

#include "contact/dashpot.hpp"
#include "contact/law_info.hpp"
#include "core/fast_math.hpp"
#include "core/lanes.hpp"
#include "core/vec3.hpp"
#include "state/contact_history.hpp"

namespace drumdem {

// Which lane kernel evaluates a tangential law's contacts in the pair loop
// (MdBatch, contact/pair_force.hpp); none: one contact at a time.
enum class LaneKernel : uint8_t { none, mindlin_deresiewicz, no_slip };

// Rotate a stored in-plane vector into the current contact plane, keeping its
// magnitude (thesis decision 4): drop the normal component, restore the length.
template <class D>
inline V3<D> rotate_into_plane(V3<D> v, V3<D> n) {
  const D m2 = dot(v, v), vn = dot(v, n);
  const D x = vn * vn / select(m2 == 0.0, lanes_of<D>(1.0), m2);  // share of |v|^2 along n
  const V3<D> p = length_restore(x) * (v - vn * n);
  return select(m2 == 0.0, v, select(x < 1.0, p, V3<D>{}));  // v along n: no in-plane direction left
}
inline Vec3 rotate_into_plane(Vec3 v, Vec3 n) {
  const V3<double> r = rotate_into_plane(V3<double>{v.x, v.y, v.z}, V3<double>{n.x, n.y, n.z});
  return {r.x, r.y, r.z};
}

// The same for a unit vector (|v|^2 = 1 to rounding, or 0): no division.
template <class D>
inline V3<D> rotate_unit_into_plane(V3<D> v, V3<D> n) {
  const D vn = dot(v, n), x = vn * vn;
  const V3<D> p = length_restore(x) * (v - vn * n);
  return select(dot(v, v) == 0.0, v, select(x < 1.0, p, V3<D>{}));
}

// The Mindlin-Deresiewicz part of a contact's history, as D.
template <class D>
struct MdState {
  V3<D> T;  // elastic tangential force on body 2, N
  V3<D> u;  // reference direction (unit, in the contact plane), -
  D turn_unload, turn_reload;  // T_1, T_2 signed along u, N
  D path;     // k: 0 loading, 1 unloading, 2 reloading
  D sliding;  // 1 while |T| is capped at mu N
};

inline MdState<double> md_state(const ContactHistory& h) {
  return {{h.tangential[0], h.tangential[1], h.tangential[2]},
          {h.direction[0], h.direction[1], h.direction[2]},
          h.turn_unload, h.turn_reload, static_cast<double>(h.path), static_cast<double>(h.sliding)};
}
inline void store(const MdState<double>& s, ContactHistory& h) {
  h.tangential[0] = s.T.x; h.tangential[1] = s.T.y; h.tangential[2] = s.T.z;
  h.direction[0] = s.u.x; h.direction[1] = s.u.y; h.direction[2] = s.u.z;
  h.turn_unload = s.turn_unload;
  h.turn_reload = s.turn_reload;
  h.path = static_cast<int32_t>(s.path);
  h.sliding = static_cast<int32_t>(s.sliding);
}

// Mindlin-Deresiewicz, vectorial (thesis decision 4), by Thornton's incremental
// scheme along the reference direction u (thesis A.10-A.12 with thesis decision
// 1): T along u is signed, virgin loading positive; the part across u is
// elastic with the same slip factor theta. displacement is the tangential
// displacement increment of body 1 relative to body 2 this step,
// normal_force N after this step, normal_increment Delta N, stiffness
// 8 G* a. Returns the elastic tangential force on body 2 and updates h.
template <class D>
[[gnu::always_inline]] inline V3<D> mindlin_deresiewicz(V3<D> n, V3<D> displacement, D normal_force,
                                                        D normal_increment, D friction, D stiffness, MdState<D>& h) {
  const D one = lanes_of<D>(1.0), zero{}, minus_one = lanes_of<D>(-1.0);
  const V3<D> T_in_plane = rotate_into_plane(h.T, n);
  V3<D> u = rotate_unit_into_plane(h.u, n);
  // A contact without a direction takes the displacement's; with no
  // displacement either, it keeps its state this step ("idle").
  const auto no_direction = dot(u, u) == 0.0;
  auto idle = no_direction & (one == zero);  // false
  D path = h.path;
  if (any_of(no_direction)) {
    const D travel = lane_sqrt(dot(displacement, displacement));
    idle = no_direction & (travel == 0.0);
    u = select(no_direction, (1.0 / select(travel == 0.0, one, travel)) * displacement, u);
    path = select(no_direction, zero, path);
  }

  D Ts = dot(T_in_plane, u);
  V3<D> Tp = T_in_plane - Ts * u;
  D ds = dot(displacement, u);
  const V3<D> dp = displacement - ds * u;
  // Virgin loading that starts in the -u sense: reverse u.
  const D start_sign = select((path == 0.0) & (Ts <= 0.0) & (ds < 0.0), minus_one, one);
  u = start_sign * u; Ts *= start_sign; ds *= start_sign;

  // Path from the sign of the increment relative to the stored force:
  // loading or reloading with ds < 0 starts unloading (T_1 = T), unloading
  // with ds > 0 starts reloading (T_2 = T).
  const D mu_n = friction * normal_force, mu_dn = friction * normal_increment;
  const auto to_unload = (ds < 0.0) & (path != 1.0), to_reload = (ds > 0.0) & (path == 1.0);
  D turn_unload = select(to_unload, Ts, h.turn_unload), turn_reload = select(to_reload, Ts, h.turn_reload);
  path = select(to_unload, one, select(to_reload, lanes_of<D>(2.0), path));
  // Turning points follow the normal force. A.12 shifts them by -(-1)^k mu dN,
  // right for a turning point at full sliding (|T_k| = mu N) but an O(mu) drift
  // for a partly stuck one: it broke the no-slip limit (loading and unloading
  // along T = N tan(alpha) < mu N must be reversible and slip-free) and let
  // undamped oblique impacts gain energy at large mu. Scale them with N
  // instead: the same shift at |T_k| = mu N, none as mu -> infinity.
  const D previous_normal = normal_force - normal_increment;
  const D scale = select((path != 0.0) & (previous_normal > 0.0),
                         normal_force / select(previous_normal > 0.0, previous_normal, one), one);
  turn_unload *= scale;
  turn_reload *= scale;
  // A turning point never lies beyond the force on its own path (a falling N
  // can carry it there); the reversal then restarts from T.
  turn_unload = select((path == 1.0) & (turn_unload < Ts), Ts, turn_unload);
  turn_reload = select((path == 2.0) & (turn_reload > Ts), Ts, turn_reload);
  // A.11: theta = 1 (no new slip) while the normal increase dominates;
  // theta <= 1: a partly slipping contact is never stiffer than a stuck one.
  const auto slips = (lane_abs(stiffness * ds) >= mu_dn) & (mu_n > 0.0);
  const D excess = select(path == 0.0, Ts + mu_dn,
                          select(path == 1.0, (turn_unload - Ts) + 2.0 * mu_dn, (Ts - turn_reload) + 2.0 * mu_dn));
  const D span = select(path == 0.0, one, lanes_of<D>(2.0)) * select(mu_n > 0.0, mu_n, one);
  const D arg = 1.0 - excess / span;
  const D root = cube_root(select((arg > 0.0) & (arg < 1.0), arg, one));
  const D theta = select(slips & (arg < 1.0), select(arg > 0.0, root, zero), one);
  const D sign_k = select(path == 1.0, minus_one, one);  // (-1)^k
  Ts += stiffness * theta * ds + sign_k * mu_dn * (1.0 - theta);
  path = select((path == 2.0) & (Ts >= turn_unload), zero, path);  // reloading rejoins the virgin curve
  const auto reversed = (path == 1.0) & (Ts <= -turn_unload);      // fully reversed: virgin loading the other way
  path = select(reversed, zero, path);
  const D flip_sign = select(reversed, minus_one, one);
  u = flip_sign * u; Ts *= flip_sign;

  Tp = Tp + (stiffness * theta) * dp;
  V3<D> T = Ts * u + Tp;
  // Sliding: cap |T| at mu N (T = Ts u + Tp scales as a whole).
  const D limit = friction * normal_force, mag2 = dot(T, T);
  const auto sliding = mag2 > limit * limit;
  if (any_of(sliding)) {
    const D cap = select(sliding, select(mag2 > 0.0, limit / lane_sqrt(select(mag2 > 0.0, mag2, one)), zero), one);
    T = cap * T; Ts *= cap; Tp = cap * Tp;
  }
  // The force turned away from u by more than 45 degrees: re-base the scheme
  // on the force direction and continue on the virgin curve from |T|.
  const auto rebase = (dot(Tp, Tp) > Ts * Ts) & (mag2 > 0.0);
  if (any_of(rebase)) {
    u = select(rebase, (1.0 / lane_sqrt(select(rebase, dot(T, T), one))) * T, u);
    path = select(rebase, zero, path);
  }

  if (!any_of(idle)) {
    h.T = T;
    h.u = u;
    h.turn_unload = turn_unload;
    h.turn_reload = turn_reload;
    h.path = path;
    h.sliding = select(sliding, one, zero);
    return T;
  }
  h.T = select(idle, h.T, T);
  h.u = select(idle, h.u, u);
  h.turn_unload = select(idle, h.turn_unload, turn_unload);
  h.turn_reload = select(idle, h.turn_reload, turn_reload);
  h.path = select(idle, h.path, path);
  h.sliding = select(idle, h.sliding, select(sliding, one, zero));
  return select(idle, T_in_plane, T);
}

// The same for one contact on its history struct.
inline Vec3 mindlin_deresiewicz(Vec3 n, Vec3 displacement, double normal_force, double normal_increment,
                                double friction, double stiffness, ContactHistory& h) {
  MdState<double> s = md_state(h);
  const V3<double> T = mindlin_deresiewicz<double>({n.x, n.y, n.z}, {displacement.x, displacement.y, displacement.z},
                                                   normal_force, normal_increment, friction, stiffness, s);
  store(s, h);
  return {T.x, T.y, T.z};
}

// Thornton (1991) adhesive tangential law, its peeling stage (Savkoor &
// Briggs 1977; thesis A.20-A.23). A contact with adhesion (pull-off N_c > 0)
// that has not yet peeled is stuck: T follows the no-slip spring 8 G* a
// (A.20, A.21) until |T| reaches T_C = 4 sqrt(G*/E* (N N_c + N_c^2)) (A.23).
// There peeling ends: T = T_C, or the sliding force mu (N + 2 N_c) if that
// is lower (Thornton 1991), and the Mindlin-Deresiewicz scheme takes over
// on N + 2 N_c from virgin loading along T. MdState::sliding carries the
// stage: + 2 once peeled. `md` is the Mindlin-Deresiewicz result for the
// same step, replaced in the lanes still peeling or peeling off now.
template <class D>
[[gnu::always_inline]] inline void savkoor_briggs_peeling(V3<D> n, V3<D> displacement, D normal_force, D pull_off,
                                                          D friction, D stiffness, D stiffness_ratio_sqrt,
                                                          const MdState<D>& before, MdState<D>& md, V3<D>& elastic) {
  const D one = lanes_of<D>(1.0), zero{};
  const auto peeling = (pull_off > 0.0) & (before.sliding < 2.0);
  const V3<D> T = rotate_into_plane(before.T, n) + stiffness * displacement;
  // T_C^2 = 16 (G*/E*) N_c (N + N_c), G*/E* = stiffness_ratio_sqrt^2 / 4; N >= -N_c on the JKR curve.
  const D held = normal_force + pull_off;
  const D tc2 = (4.0 * stiffness_ratio_sqrt * stiffness_ratio_sqrt) * pull_off * select(held > 0.0, held, zero);
  const D mag2 = dot(T, T);
  const auto ends = peeling & (mag2 >= tc2);
  const D sliding_force = friction * (normal_force + 2.0 * pull_off);
  const D tc = lane_sqrt(tc2);
  const auto falls = tc > sliding_force;  // T_C above the sliding force: it falls to it
  const D target = select(falls, sliding_force, tc);
  const D mag = lane_sqrt(mag2);
  const D scale = select(ends, select(mag > 0.0, target / select(mag > 0.0, mag, one), zero), one);
  const V3<D> Tp = scale * T;
  const D size = scale * mag;
  const V3<D> u = select(ends & (size > 0.0), (1.0 / select(size > 0.0, size, one)) * Tp, V3<D>{});
  md.T = select(peeling, Tp, md.T);
  md.u = select(peeling, u, md.u);
  md.turn_unload = select(peeling, zero, md.turn_unload);
  md.turn_reload = select(peeling, zero, md.turn_reload);
  md.path = select(peeling, zero, md.path);
  md.sliding = select(ends, select(falls, lanes_of<D>(3.0), lanes_of<D>(2.0)), select(peeling, zero, md.sliding));
  elastic = select(peeling, Tp, elastic);
}

// Dashpots, Mindlin-Deresiewicz and the Coulomb cap of one contact (D =
// double) or several (D = Lanes), after the normal step; with an adhesive
// normal law (pull-off N_c > 0) Thornton's (1991) adhesive law: peeling
// first, then Mindlin-Deresiewicz with N replaced by N + 2 N_c, sliding at
// mu (N + 2 N_c) (thesis A.2.2). N_c = 0 is the dry law, bit for bit. Sets
// the total force on body 1, the total tangential force on body 2 and the
// total normal force.
template <class D>
[[gnu::always_inline]] inline void md_contact(V3<D> n, V3<D> relative_velocity, D effective_mass, D normal_force,
                                              D normal_increment, D pull_off, D contact_radius, D modulus,
                                              D shear_modulus, D friction, D damping_ratio, D stiffness_ratio_sqrt,
                                              double dt, MdState<D>& h, V3<D>& force, V3<D>& tangential,
                                              D& normal_total) {
  const D approach_rate = dot(relative_velocity, n);  // > 0 approaching (thesis decision 2)
  const V3<D> slip_rate = relative_velocity - approach_rate * n;
  const D normal_dashpot_coefficient = normal_dashpot(damping_ratio, effective_mass, modulus, contact_radius);
  normal_total = normal_force + normal_dashpot_coefficient * approach_rate;
  const D stiffness = 8.0 * shear_modulus * contact_radius;  // Mindlin k_t = 8 G* a
  const V3<D> displacement = lanes_of<D>(dt) * slip_rate;
  // The tangential law's normal force: N + 2 N_c (N alone without adhesion).
  const D effective_normal = normal_force + 2.0 * pull_off;
  const bool adhesive = any_of(pull_off > 0.0);
  const MdState<D> before = h;
  // Contacts still peeling (the common case in a resting wet bed) need no
  // Mindlin-Deresiewicz step: skipped when no lane needs it.
  V3<D> elastic{};
  if (!adhesive || !all_of((pull_off > 0.0) & (before.sliding < 2.0)))
    elastic = mindlin_deresiewicz(n, displacement, effective_normal, normal_increment, friction, stiffness, h);
  D limit = friction * lane_abs(effective_normal);
  if (adhesive) {
    // The stage mark (+ 2 once peeled) survives the scheme's own sliding flag.
    const D peeled = select((pull_off > 0.0) & (before.sliding >= 2.0), lanes_of<D>(2.0), D{});
    h.sliding = select(h.sliding >= 2.0, h.sliding - 2.0, h.sliding) + peeled;
    const auto peeling = (pull_off > 0.0) & (before.sliding < 2.0);
    if (any_of(peeling)) {
      savkoor_briggs_peeling(n, displacement, normal_force, pull_off, friction, stiffness, stiffness_ratio_sqrt, before,
                             h, elastic);
      // Friction does not limit a contact still peeling (T_C may exceed mu (N + 2 N_c)).
      limit = select(peeling & (h.sliding < 2.0), lanes_of<D>(std::numeric_limits<double>::infinity()), limit);
    }
  }
  // sqrt(m* k_t) = sqrt(m* k_n) sqrt(k_t / k_n)
  const V3<D> dashpot = (normal_dashpot_coefficient * stiffness_ratio_sqrt) * slip_rate;
  tangential = elastic + dashpot;
  const D mag2 = dot(tangential, tangential);
  const auto over = mag2 > limit * limit;
  if (any_of(over))
    tangential = select(over, limit / lane_sqrt(select(over, mag2, lanes_of<D>(1.0))), lanes_of<D>(1.0)) * tangential;
  force = (-normal_total) * n - tangential;
}

// The linear "no-slip" Mindlin spring k_t = 8 G* a, incremental, as in the
// LIGGGHTS/EDEM Hertz-Mindlin model, of one contact (D = double) or several
// (D = Lanes), after the normal step. The spring is rotated into the contact
// plane, loaded by this step's displacement and capped at mu |N|: beyond it
// the contact slides and the spring keeps its capped elastic part. Storing
// the capped total less the dashpot instead (as LIGGGHTS and LAMMPS do)
// turns the spring against the slip once the dashpot exceeds mu N, as it
// does when N fades at the end of a damped contact: friction then drives
// the slip. The elastic plus damping force is capped at mu |N| too.
// spring: the stored spring in, the new one out; sliding: 1 where either
// cap acted. Sets the total force on body 1, the total tangential force on
// body 2 and the total normal force.
template <class D>
[[gnu::always_inline]] inline void no_slip_contact(V3<D> n, V3<D> relative_velocity, D effective_mass, D normal_force,
                                                   D contact_radius, D modulus, D shear_modulus, D friction,
                                                   D damping_ratio, D stiffness_ratio_sqrt, double dt, V3<D>& spring,
                                                   D& sliding, V3<D>& force, V3<D>& tangential, D& normal_total) {
  const D one = lanes_of<D>(1.0), zero{};
  const D approach_rate = dot(relative_velocity, n);  // > 0 approaching (thesis decision 2)
  const V3<D> slip_rate = relative_velocity - approach_rate * n;
  const D normal_dashpot_coefficient = normal_dashpot(damping_ratio, effective_mass, modulus, contact_radius);
  normal_total = normal_force + normal_dashpot_coefficient * approach_rate;
  const D stiffness = 8.0 * shear_modulus * contact_radius;  // Mindlin k_t = 8 G* a
  const D limit = friction * lane_abs(normal_force);
  V3<D> elastic = rotate_into_plane(spring, n) + stiffness * (lanes_of<D>(dt) * slip_rate);
  const D e2 = dot(elastic, elastic);
  const auto spring_capped = e2 > limit * limit;
  if (any_of(spring_capped))
    elastic = select(spring_capped, (limit / lane_sqrt(select(spring_capped, e2, one))) * elastic, elastic);
  spring = elastic;
  // sqrt(m* k_t) = sqrt(m* k_n) sqrt(k_t / k_n)
  const V3<D> dashpot = (normal_dashpot_coefficient * stiffness_ratio_sqrt) * slip_rate;
  tangential = elastic + dashpot;
  const D mag2 = dot(tangential, tangential);
  const auto total_capped = mag2 > limit * limit;
  if (any_of(total_capped))
    tangential = select(total_capped, (limit / lane_sqrt(select(total_capped, mag2, one))) * tangential, tangential);
  sliding = select(spring_capped | total_capped, one, zero);  // the spring or the whole force at mu N
  force = (-normal_total) * n - tangential;
}

// The no-slip law's part of a contact's history: its spring and whether it slid.
inline void store_no_slip(double sx, double sy, double sz, double sliding, ContactHistory& h) {
  h.tangential[0] = sx;
  h.tangential[1] = sy;
  h.tangential[2] = sz;
  h.sliding = static_cast<int32_t>(sliding);
}

inline constexpr ParamSpec friction_param[] = {
    {"friction", "-", "sliding friction coefficient mu", ParamRule::non_negative, true,
     [](PairParams& p, double v) { p.friction = v; }}};

struct MindlinDeresiewicz {
  static constexpr LawInfo info{LawSlot::tangential, "mindlin_deresiewicz",
                                "Mindlin & Deresiewicz (1953) by Thornton's incremental scheme, thesis A.10-A.12",
                                friction_param, 72, false, false, true};
  // The pair loop evaluates it kLanes contacts at a time (MdBatch).
  static constexpr LaneKernel lane_kernel = LaneKernel::mindlin_deresiewicz;
  static ContactForce compose(const PairParams& p, const ContactGeometry& g, const NormalStep& ns, double dt,
                              ContactHistory& h) {
    const Vec3 n = g.normal;
    MdState<double> md = md_state(h);
    V3<double> force, tangential;
    double normal_total;
    md_contact<double>({n.x, n.y, n.z}, {g.relative_velocity.x, g.relative_velocity.y, g.relative_velocity.z},
                       g.effective_mass, ns.force, ns.increment, ns.pull_off, ns.contact_radius, p.effective_modulus,
                       p.effective_shear_modulus, p.friction, p.damping_ratio, p.stiffness_ratio_sqrt, dt, md, force,
                       tangential, normal_total);
    store(md, h);
    return {{force.x, force.y, force.z},
            {tangential.x, tangential.y, tangential.z},
            normal_total,
            ns.contact_radius,
            true,
            {}};
  }
};

// Thornton (1991): the same kernel (md_contact) with the pull-off force of
// an adhesive normal law; in lanes with Mindlin-Deresiewicz (MdBatch).
struct ThorntonAdhesive {
  static constexpr LawInfo info{LawSlot::tangential,
                                "thornton_adhesive",
                                "Thornton (1991): Savkoor-Briggs peeling, then Mindlin-Deresiewicz on N + 2 N_c, "
                                "thesis A.20-A.24",
                                friction_param,
                                72,
                                false,
                                true,
                                false};
  static constexpr LaneKernel lane_kernel = LaneKernel::mindlin_deresiewicz;
  static ContactForce compose(const PairParams& p, const ContactGeometry& g, const NormalStep& ns, double dt,
                              ContactHistory& h) {
    return MindlinDeresiewicz::compose(p, g, ns, dt, h);  // N_c comes with the normal step
  }
};

struct MindlinNoSlip {
  static constexpr LawInfo info{LawSlot::tangential, "mindlin_no_slip",
                                "linear spring 8 G* a with a Coulomb cap (the LIGGGHTS/EDEM Hertz-Mindlin)",
                                friction_param, 28, false, false, true};
  static constexpr LaneKernel lane_kernel = LaneKernel::no_slip;  // in lanes too (MdBatch)
  // History: tangential (the spring), sliding.
  static ContactForce compose(const PairParams& p, const ContactGeometry& g, const NormalStep& ns, double dt,
                              ContactHistory& h) {
    const Vec3 n = g.normal, v = g.relative_velocity;
    V3<double> spring{h.tangential[0], h.tangential[1], h.tangential[2]}, force, tangential;
    double sliding, normal_total;
    no_slip_contact<double>({n.x, n.y, n.z}, {v.x, v.y, v.z}, g.effective_mass, ns.force, ns.contact_radius,
                            p.effective_modulus, p.effective_shear_modulus, p.friction, p.damping_ratio,
                            p.stiffness_ratio_sqrt, dt, spring, sliding, force, tangential, normal_total);
    store_no_slip(spring.x, spring.y, spring.z, sliding, h);
    return {{force.x, force.y, force.z},
            {tangential.x, tangential.y, tangential.z},
            normal_total,
            ns.contact_radius,
            true,
            {}};
  }
};

// Frictionless: the normal force and its dashpot only.
struct NoTangential {
  static constexpr LawInfo info{LawSlot::tangential, "none", "frictionless", {}, 0};
  static constexpr LaneKernel lane_kernel = LaneKernel::none;
  static ContactForce compose(const PairParams& p, const ContactGeometry& g, const NormalStep& ns, double,
                              ContactHistory&) {
    const Vec3 n = g.normal;
    const double approach_rate = dot(g.relative_velocity, n);  // > 0 approaching (thesis decision 2)
    const double normal_total =
        ns.force + normal_dashpot(p.damping_ratio, g.effective_mass, p.effective_modulus, ns.contact_radius) *
                       approach_rate;
    const Vec3 tangential;
    return {-normal_total * n - tangential, tangential, normal_total, ns.contact_radius, true, {}};
  }
};

}  // namespace drumdem
