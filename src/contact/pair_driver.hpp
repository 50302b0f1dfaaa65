// The pair driver: every listed pair of a block of particles through its
// contact laws (thesis A.3), the Mindlin-Deresiewicz contacts batched into
// vector lanes (MdBatch, contact/pair_force.hpp) and the others evaluated at
// once. The step (sim/step.cpp) calls it block by block on each thread's
// range; the driver owns the distance test, the contact frame, the batching
// and the dispatch on each pair's law ids (contact/law_registry.hpp).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "contact/pair_force.hpp"
#include "core/periodic.hpp"
#include "model/model.hpp"
#include "state/pair_list.hpp"
#include "state/particles.hpp"

namespace drumdem {

// A pair contact that opens: history and output zeroed once.
inline void close_pair_contact(PairList& L, int64_t sl) {
  L.history[sl] = ContactHistory{};
  L.output[sl] = PairOutput{};
  L.active[sl] = 0;
}

// A pair contact whose laws do not run in lanes, through contact_force: out
// of line, so that the lanes' path stays small.
[[gnu::noinline]] void other_pair_contact(const PairParams& pp, const ContactGeometry& geo, double dt, PairList& L,
                                          int64_t sl);

// The pair contacts of particles [lo, hi): every slot (i, j) of their half
// lists, in slot order. A slot whose contact is open (touching, or held
// beyond touching by an adhesive law) gets its force in output[slot] and
// active = 1; one apart and not open is skipped after the distance test
// (history and output are zeroed once, when the contact closes). The laws
// are dispatched on the pair's ids (contact/law_registry.hpp); those that
// run in lanes (Mindlin-Deresiewicz) are queued and evaluated kLanes at a
// time (contact/pair_force.hpp), the others at once. Then each particle's
// sum over its own slots, in slot order, goes to its force and torque
// accumulators (the step's gather adds the slots where it is the partner).
// `deep` gets the smallest i of a contact overlapping beyond the smaller
// radius. Rolling: some pair of the model resists rolling (without, the loop
// has no rolling code at all). layer: particles may be beads of a drum's
// wall layer (Particles::fixed, boundary/wall_layer.hpp).
template <bool Rolling>
void pair_contacts(const Model& model, const PeriodicImage& image, double dt, Particles& p, PairList& L, int64_t lo,
                   int64_t hi, bool layer, int64_t& deep) {
  MdBatch batch;
  for (int64_t i = lo; i < hi; ++i) {
    const double xi = p.x[i], yi = p.y[i], zi = p.z[i], ri = p.radius[i], mass_i = p.mass[i];
    const bool fixed_i = layer && p.fixed(i);
    const Vec3 vi = p.velocity(i), wi = p.spin(i);
    const int32_t mi = p.material[i];
    for (int64_t sl = L.start[i]; sl < L.start[i + 1]; ++sl) {
      const int32_t j = L.partner[sl];
      const double dx = image.fold(0, p.x[j] - xi), dy = image.fold(1, p.y[j] - yi), dz = image.fold(2, p.z[j] - zi);
      const double d2 = dx * dx + dy * dy + dz * dz, rj = p.radius[j], rsum = ri + rj;
      if (d2 >= rsum * rsum) {
        // Apart. An open contact closes here unless its law holds it beyond
        // touching (adhesion), which the law then decides below.
        if (!L.active[sl]) continue;
        if (!model.pair(mi, p.material[j]).beyond_contact) {
          close_pair_contact(L, sl);
          continue;
        }
      }
      const double d = std::sqrt(d2), inv_d = 1.0 / d;
      if (d < (ri > rj ? ri : rj)) deep = std::min(deep, i);  // overlap beyond the smaller radius
      const Vec3 nrm{dx * inv_d, dy * inv_d, dz * inv_d};
      ContactGeometry geo;
      geo.normal = nrm;
      geo.overlap = rsum - d;
      geo.relative_velocity = vi - p.velocity(j) + cross(ri * wi + rj * p.spin(j), nrm);
      geo.effective_radius = ri * rj / rsum;
      geo.effective_mass = mass_i * p.mass[j] / (mass_i + p.mass[j]);
      const PairParams& pp = model.pair(mi, p.material[j]);
      if (Rolling && pp.laws.rolling != 0) {
        geo.relative_spin = wi - p.spin(j);
        geo.rolling_inertia = pair_rolling_inertia(mass_i, ri, p.inv_inertia[i], p.mass[j], rj, p.inv_inertia[j]);
      }
      if (layer && (fixed_i || p.fixed(j))) [[unlikely]] {
        // A bead of the wall layer is part of the drum: m* and I_r of the
        // free particle alone, as on a wall. Two beads are one rigid body.
        if (fixed_i && p.fixed(j)) continue;
        const int64_t f = fixed_i ? j : i;
        geo.effective_mass = p.mass[f];
        geo.rolling_inertia = wall_rolling_inertia(p.mass[f], p.radius[f], p.inv_inertia[f]);
      }
      ContactHistory& h = L.history[sl];
      // Laws evaluated in lanes are queued after their normal step; the
      // others take the generic path, out of line.
      with_law<TangentialLaws>(pp.laws.tangential, [&]<class TL>() __attribute__((always_inline)) {
        if constexpr (TL::lanes) {
          with_law<NormalLaws>(pp.laws.normal, [&]<class NL>() __attribute__((always_inline)) {
            if (!contact_holds<NL>(pp, geo, h)) {
              close_pair_contact(L, sl);
              return;
            }
            L.active[sl] = 1;
            const NormalStep ns = NL::step(pp, geo, h);
            batch.add(pp, h, L.output[sl], nrm, geo.relative_velocity, geo.effective_mass, ns);
            if (Rolling && pp.laws.rolling != 0) batch.add_rolling(pp, geo, h);  // in the same lanes
            if (batch.count == kLanes) {
              md_contact_batch(batch, dt);
              if constexpr (Rolling) rolling_contact_batch(batch, dt);
              batch.count = 0;
            }
          });
        } else {
          other_pair_contact(pp, geo, dt, L, sl);
        }
      });
    }
  }
  for (int k = 0; k < batch.count; ++k) {
    md_contact_lane(batch, k, dt);
    if constexpr (Rolling) rolling_contact_lane(batch, k, dt);
  }
  for (int64_t i = lo; i < hi; ++i) {
    Vec3 f, t;
    for (int64_t sl = L.start[i]; sl < L.start[i + 1]; ++sl) {
      const PairOutput& o = L.output[sl];  // zero for a pair apart
      f += o.force;
      t += o.moment;
    }
    p.fx[i] = f.x; p.fy[i] = f.y; p.fz[i] = f.z;
    p.tx[i] = t.x; p.ty[i] = t.y; p.tz[i] = t.z;
  }
}

}  // namespace drumdem
