// Composition of a normal law, a tangential law and the dashpot into one
// contact force (thesis A.3, A.6). The law pair is a template parameter so
// the pair loop has no virtual call; contact_force() dispatches once per
// contact on the pair's law ids (contact/law_registry.hpp) between the
// instantiations. Mindlin-Deresiewicz and no-slip contacts can also be
// queued into an MdBatch and evaluated several at once in vector lanes.
#pragma once
#include <cmath>

#include "contact/law_registry.hpp"
#include "model/contact_model.hpp"
#include "state/pair_list.hpp"

namespace drumdem {

// Up to kLanes contacts of one tangential lane kernel (`kernel`):
// Mindlin-Deresiewicz (dry, or Thornton's 1991 adhesive form with the
// pull-off of their normal step) or the no-slip spring, queued by the pair
// loop after their normal step, stored lane by lane as the kernel reads them
// (the no-slip kernel reads the spring from Tx..Tz and ignores the scheme's
// bookkeeping); those that resist rolling also with their rolling law's input
// (add_rolling), evaluated in the same lanes (rolling_torque_of).
struct MdBatch {
  enum Field {
    nx,
    ny,
    nz,
    vx,
    vy,
    vz,
    mass,
    force,
    increment,
    pull_off,
    radius,
    modulus,
    shear,
    friction,
    damping,
    ratio,
    Tx,
    Ty,
    Tz,
    ux,
    uy,
    uz,
    turn_unload,
    turn_reload,
    path,
    sliding,
    fields
  };
  // The rolling law's input beyond in[]: relative spin, R*, I_r, the pair's
  // mu_r, mu_v, c_r, eta_r, the stored spring and the law id (0 in a lane
  // that does not resist rolling). Zeroed once: a lane left from an earlier
  // contact holds finite numbers that its law id 0 discards.
  enum RollingField {
    spin_x,
    spin_y,
    spin_z,
    effective_radius,
    rolling_inertia,
    rolling_friction,
    rolling_viscosity,
    rolling_stiffness,
    rolling_damping,
    spring_x,
    spring_y,
    spring_z,
    rolling_law,
    rolling_fields
  };
  Lanes in[fields];
  Lanes roll[rolling_fields] = {};
  ContactHistory* history[kLanes];
  PairOutput* output[kLanes];
  int count = 0;
  uint32_t rolling_lanes = 0;  // bit k: lane k resists rolling
  // The tangential law's kernel of every lane.
  LaneKernel kernel = LaneKernel::mindlin_deresiewicz;

  // Both adds inlined by force: the compiler called them out of line from
  // the loops with rolling code, the contact's geometry written to memory
  // for the call (docs/performance.md, "The motion update in lanes, and
  // calls the compiler left out of line").
  [[gnu::always_inline]] void add(const PairParams& p, ContactHistory& h, PairOutput& out, Vec3 n,
                                  Vec3 relative_velocity, double effective_mass, const NormalStep& ns) {
    // Each value straight into its lane: through an array on the stack it
    // cost some 30 instructions a contact more (docs/performance.md).
    const int k = count++;
    in[nx][k] = n.x;
    in[ny][k] = n.y;
    in[nz][k] = n.z;
    in[vx][k] = relative_velocity.x;
    in[vy][k] = relative_velocity.y;
    in[vz][k] = relative_velocity.z;
    in[mass][k] = effective_mass;
    in[force][k] = ns.force;
    in[increment][k] = ns.increment;
    in[pull_off][k] = ns.pull_off;
    in[radius][k] = ns.contact_radius;
    in[modulus][k] = p.effective_modulus;
    in[shear][k] = p.effective_shear_modulus;
    in[friction][k] = p.friction;
    in[damping][k] = p.damping_ratio;
    in[ratio][k] = p.stiffness_ratio_sqrt;
    in[Tx][k] = h.tangential[0];
    in[Ty][k] = h.tangential[1];
    in[Tz][k] = h.tangential[2];
    in[ux][k] = h.direction[0];
    in[uy][k] = h.direction[1];
    in[uz][k] = h.direction[2];
    in[turn_unload][k] = h.turn_unload;
    in[turn_reload][k] = h.turn_reload;
    in[path][k] = static_cast<double>(h.path);
    in[sliding][k] = static_cast<double>(h.sliding);
    history[k] = &h;
    output[k] = &out;
  }

  // The rolling law of the contact just added (p.laws.rolling != 0; g with
  // its relative spin and rolling inertia).
  [[gnu::always_inline]] void add_rolling(const PairParams& p, const ContactGeometry& g, const ContactHistory& h) {
    const int k = count - 1;
    roll[spin_x][k] = g.relative_spin.x;
    roll[spin_y][k] = g.relative_spin.y;
    roll[spin_z][k] = g.relative_spin.z;
    roll[effective_radius][k] = g.effective_radius;
    roll[rolling_inertia][k] = g.rolling_inertia;
    roll[rolling_friction][k] = p.rolling_friction;
    roll[rolling_viscosity][k] = p.rolling_viscosity;
    roll[rolling_stiffness][k] = p.rolling_stiffness;
    roll[rolling_damping][k] = p.rolling_damping;
    roll[spring_x][k] = h.rolling[0];
    roll[spring_y][k] = h.rolling[1];
    roll[spring_z][k] = h.rolling[2];
    roll[rolling_law][k] = static_cast<double>(p.laws.rolling);
    rolling_lanes |= 1u << k;
  }
};

// The lane kernel of a pair's tangential law (none: one contact at a time).
inline LaneKernel lane_kernel_of(const PairParams& p) {
  return with_law<TangentialLaws>(p.laws.tangential, []<class TL>() { return TL::lane_kernel; });
}

// The moment -n x T of a tangential force T on body 2, as the lanes form it.
template <class D>
[[gnu::always_inline]] inline V3<D> moment_of(V3<D> tangential, V3<D> n) {
  return {tangential.y * n.z - tangential.z * n.y, tangential.z * n.x - tangential.x * n.z,
          tangential.x * n.y - tangential.y * n.x};
}

// Whether some pair of the model has a tangential law with this lane kernel.
inline bool has_lane_kernel(const Model& model, LaneKernel kernel) {
  for (const PairParams& p : model.pair_params)
    if (lane_kernel_of(p) == kernel) return true;
  return false;
}

// The batch's contacts as D: all lanes (D = Lanes, at(f) = in[f]) or one
// (D = double, at(f) = in[f][k]). Updates md and gives the total force on
// body 1 and the moment -n x T_total.
template <class D, class Get>
[[gnu::always_inline]] inline void md_batch_contacts(Get at, double dt, MdState<D>& md, V3<D>& force, V3<D>& moment) {
  using F = MdBatch::Field;
  md = {{at(F::Tx), at(F::Ty), at(F::Tz)},
        {at(F::ux), at(F::uy), at(F::uz)},
        at(F::turn_unload),
        at(F::turn_reload),
        at(F::path),
        at(F::sliding)};
  const V3<D> n{at(F::nx), at(F::ny), at(F::nz)};
  V3<D> tangential;
  D normal_total;
  md_contact<D>(n, {at(F::vx), at(F::vy), at(F::vz)}, at(F::mass), at(F::force), at(F::increment), at(F::pull_off),
                at(F::radius), at(F::modulus), at(F::shear), at(F::friction), at(F::damping), at(F::ratio), dt, md,
                force, tangential, normal_total);
  moment = moment_of(tangential, n);
}

// The rolling torque of the batch's contacts as D (all lanes or one, as in
// md_batch_contacts; roll(f) reads MdBatch::roll), and their springs.
template <class D, class Get, class GetRolling>
[[gnu::always_inline]] inline V3<D> rolling_batch_torque(Get at, GetRolling roll, double dt, V3<D>& spring) {
  using F = MdBatch::Field;
  using R = MdBatch::RollingField;
  const RollingInput<D> in{{at(F::nx), at(F::ny), at(F::nz)},
                           {roll(R::spin_x), roll(R::spin_y), roll(R::spin_z)},
                           roll(R::effective_radius),
                           roll(R::rolling_inertia),
                           at(F::force),
                           at(F::radius),
                           at(F::modulus),
                           roll(R::rolling_friction),
                           roll(R::rolling_viscosity),
                           roll(R::rolling_stiffness),
                           roll(R::rolling_damping)};
  spring = {roll(R::spring_x), roll(R::spring_y), roll(R::spring_z)};
  return rolling_torque_of<D>(roll(R::rolling_law), in, dt, spring);
}

// The batch's no-slip contacts as D (all lanes or one, as in
// md_batch_contacts): their springs and sliding flags, the total force on
// body 1 and the moment -n x T_total.
template <class D, class Get>
[[gnu::always_inline]] inline void no_slip_batch_contacts(Get at, double dt, V3<D>& spring, D& sliding, V3<D>& force,
                                                          V3<D>& moment) {
  using F = MdBatch::Field;
  const V3<D> n{at(F::nx), at(F::ny), at(F::nz)};
  spring = {at(F::Tx), at(F::Ty), at(F::Tz)};
  V3<D> tangential;
  D normal_total;
  no_slip_contact<D>(n, {at(F::vx), at(F::vy), at(F::vz)}, at(F::mass), at(F::force), at(F::radius), at(F::modulus),
                     at(F::shear), at(F::friction), at(F::damping), at(F::ratio), dt, spring, sliding, force,
                     tangential, normal_total);
  moment = moment_of(tangential, n);
}

// What a full batch does with lane k's force on body 1 and moment -n x T
// (called lane by lane, in lane order, after the lane's history is stored):
// by default, into the lane's output.
struct IntoOutputs {
  const MdBatch& b;
  void operator()(int k, Vec3 force, Vec3 moment) const {
    b.output[k]->force = force;
    b.output[k]->moment = moment;
  }
};

// A full batch of no-slip contacts, all lanes at once.
template <class Sink>
inline void no_slip_contact_batch(const MdBatch& b, double dt, Sink&& sink) {
  V3<Lanes> spring, force, moment;
  Lanes sliding;
  no_slip_batch_contacts<Lanes>([&](int f) { return b.in[f]; }, dt, spring, sliding, force, moment);
  for (int k = 0; k < kLanes; ++k) {
    store_no_slip(spring.x[k], spring.y[k], spring.z[k], sliding[k], *b.history[k]);
    sink(k, Vec3{force.x[k], force.y[k], force.z[k]}, Vec3{moment.x[k], moment.y[k], moment.z[k]});
  }
}

// Evaluates a full batch, all lanes at once, into the contacts' histories
// and, through sink, their forces (the rolling lanes: rolling_contact_batch).
template <class Sink>
inline void md_contact_batch(const MdBatch& b, double dt, Sink&& sink) {
  if (b.kernel == LaneKernel::no_slip) {
    no_slip_contact_batch(b, dt, sink);
    return;
  }
  MdState<Lanes> md;
  V3<Lanes> force, moment;
  md_batch_contacts<Lanes>([&](int f) { return b.in[f]; }, dt, md, force, moment);
  for (int k = 0; k < kLanes; ++k) {
    store(MdState<double>{{md.T.x[k], md.T.y[k], md.T.z[k]},
                          {md.u.x[k], md.u.y[k], md.u.z[k]},
                          md.turn_unload[k],
                          md.turn_reload[k],
                          md.path[k],
                          md.sliding[k]},
          *b.history[k]);
    sink(k, Vec3{force.x[k], force.y[k], force.z[k]}, Vec3{moment.x[k], moment.y[k], moment.z[k]});
  }
}
inline void md_contact_batch(const MdBatch& b, double dt) { md_contact_batch(b, dt, IntoOutputs{b}); }

// Lane k alone (a batch left short): the same bits as in a full batch.
inline void md_contact_lane(const MdBatch& b, int k, double dt) {
  V3<double> force, moment;
  if (b.kernel == LaneKernel::no_slip) {
    V3<double> spring;
    double sliding;
    no_slip_batch_contacts<double>([&](int f) { return b.in[f][k]; }, dt, spring, sliding, force, moment);
    store_no_slip(spring.x, spring.y, spring.z, sliding, *b.history[k]);
    b.output[k]->force = {force.x, force.y, force.z};
    b.output[k]->moment = {moment.x, moment.y, moment.z};
    return;
  }
  MdState<double> md;
  md_batch_contacts<double>([&](int f) { return b.in[f][k]; }, dt, md, force, moment);
  store(md, *b.history[k]);
  b.output[k]->force = {force.x, force.y, force.z};
  b.output[k]->moment = {moment.x, moment.y, moment.z};
}

// The rolling lanes of a full batch (those queued with add_rolling), all at
// once, into their histories and outputs; then the batch has none.
inline void rolling_contact_batch(MdBatch& b, double dt) {
  if (b.rolling_lanes == 0) return;
  V3<Lanes> spring;
  const V3<Lanes> torque =
      rolling_batch_torque<Lanes>([&](int f) { return b.in[f]; }, [&](int f) { return b.roll[f]; }, dt, spring);
  for (int k = 0; k < kLanes; ++k) {
    if (!(b.rolling_lanes >> k & 1u)) continue;
    b.output[k]->rolling = {torque.x[k], torque.y[k], torque.z[k]};
    double* h = b.history[k]->rolling;
    h[0] = spring.x[k];
    h[1] = spring.y[k];
    h[2] = spring.z[k];
  }
  b.rolling_lanes = 0;
  b.roll[MdBatch::rolling_law] = Lanes{};
}

// Lane k's rolling alone, if it resists rolling: the same bits as in a full batch.
inline void rolling_contact_lane(const MdBatch& b, int k, double dt) {
  if (!(b.rolling_lanes >> k & 1u)) return;
  V3<double> spring;
  const V3<double> torque =
      rolling_batch_torque<double>([&](int f) { return b.in[f][k]; }, [&](int f) { return b.roll[f][k]; }, dt, spring);
  b.output[k]->rolling = {torque.x, torque.y, torque.z};
  double* h = b.history[k]->rolling;
  h[0] = spring.x;
  h[1] = spring.y;
  h[2] = spring.z;
}

// One contact through the laws NL and TL: closes the contact (history reset,
// open = false) if NL does not hold it at this overlap.
template <class NL, class TL>
inline ContactForce contact_force_of(const PairParams& p, const ContactGeometry& g, double dt, ContactHistory& h) {
  if (!contact_holds<NL>(p, g, h)) {
    h = ContactHistory{};
    return {};
  }
  const NormalStep ns = NL::step(p, g, h);
  ContactForce c = TL::compose(p, g, ns, dt, h);
  if (p.laws.rolling != 0) c.rolling = rolling_torque(p, g, ns, dt, h);
  return c;
}

inline ContactForce contact_force(const PairParams& p, const ContactGeometry& g, double dt, ContactHistory& h) {
  return with_laws(p, [&]<class NL, class TL>() { return contact_force_of<NL, TL>(p, g, dt, h); });
}

}  // namespace drumdem
