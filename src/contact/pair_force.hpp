// Composition of a normal law, a tangential law and the dashpot into one
// contact force (thesis A.3, A.6). The law pair is a template parameter so
// the pair loop has no virtual call; contact_force() dispatches once per
// contact on the pair's law ids (contact/law_registry.hpp) between the
// instantiations. Mindlin-Deresiewicz contacts can also be queued into an
// MdBatch and evaluated several at once in vector lanes.
#pragma once
#include <cmath>

#include "contact/law_registry.hpp"
#include "model/contact_model.hpp"
#include "state/pair_list.hpp"

namespace drumdem {

// Up to kLanes Mindlin-Deresiewicz contacts (dry, or Thornton's 1991
// adhesive form with the pull-off of their normal step) queued by the pair
// loop after their normal step, stored lane by lane as the kernel reads them.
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
  Lanes in[fields];
  ContactHistory* history[kLanes];
  PairOutput* output[kLanes];
  int count = 0;

  void add(const PairParams& p, ContactHistory& h, PairOutput& out, Vec3 n, Vec3 relative_velocity,
           double effective_mass, const NormalStep& ns) {
    const int k = count++;
    const double v[fields] = {n.x,
                              n.y,
                              n.z,
                              relative_velocity.x,
                              relative_velocity.y,
                              relative_velocity.z,
                              effective_mass,
                              ns.force,
                              ns.increment,
                              ns.pull_off,
                              ns.contact_radius,
                              p.effective_modulus,
                              p.effective_shear_modulus,
                              p.friction,
                              p.damping_ratio,
                              p.stiffness_ratio_sqrt,
                              h.tangential[0],
                              h.tangential[1],
                              h.tangential[2],
                              h.direction[0],
                              h.direction[1],
                              h.direction[2],
                              h.turn_unload,
                              h.turn_reload,
                              static_cast<double>(h.path),
                              static_cast<double>(h.sliding)};
    for (int f = 0; f < fields; ++f) in[f][k] = v[f];
    history[k] = &h;
    output[k] = &out;
  }
};

// The batch's contacts as D: all lanes (D = Lanes, at(f) = in[f]) or one
// (D = double, at(f) = in[f][k]). Updates md and gives the total force on
// body 1 and the moment -n x T_total.
template <class D, class Get>
[[gnu::always_inline]] inline void md_batch_contacts(Get at, double dt, MdState<D>& md, V3<D>& force,
                                                     V3<D>& moment) {
  using F = MdBatch::Field;
  md = {{at(F::Tx), at(F::Ty), at(F::Tz)}, {at(F::ux), at(F::uy), at(F::uz)}, at(F::turn_unload),
        at(F::turn_reload), at(F::path), at(F::sliding)};
  const V3<D> n{at(F::nx), at(F::ny), at(F::nz)};
  V3<D> tangential;
  D normal_total;
  md_contact<D>(n, {at(F::vx), at(F::vy), at(F::vz)}, at(F::mass), at(F::force), at(F::increment), at(F::pull_off),
                at(F::radius), at(F::modulus), at(F::shear), at(F::friction), at(F::damping), at(F::ratio), dt, md,
                force, tangential, normal_total);
  moment = {tangential.y * n.z - tangential.z * n.y, tangential.z * n.x - tangential.x * n.z,
            tangential.x * n.y - tangential.y * n.x};
}

// Evaluates a full batch, all lanes at once, into the contacts' histories
// and outputs.
inline void md_contact_batch(const MdBatch& b, double dt) {
  MdState<Lanes> md;
  V3<Lanes> force, moment;
  md_batch_contacts<Lanes>([&](int f) { return b.in[f]; }, dt, md, force, moment);
  for (int k = 0; k < kLanes; ++k) {
    store(MdState<double>{{md.T.x[k], md.T.y[k], md.T.z[k]}, {md.u.x[k], md.u.y[k], md.u.z[k]},
                          md.turn_unload[k], md.turn_reload[k], md.path[k], md.sliding[k]},
          *b.history[k]);
    b.output[k]->force = {force.x[k], force.y[k], force.z[k]};  // rolling: set when queued
    b.output[k]->moment = {moment.x[k], moment.y[k], moment.z[k]};
  }
}

// Lane k alone (a batch left short): the same bits as in a full batch.
inline void md_contact_lane(const MdBatch& b, int k, double dt) {
  MdState<double> md;
  V3<double> force, moment;
  md_batch_contacts<double>([&](int f) { return b.in[f][k]; }, dt, md, force, moment);
  store(md, *b.history[k]);
  b.output[k]->force = {force.x, force.y, force.z};
  b.output[k]->moment = {moment.x, moment.y, moment.z};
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
