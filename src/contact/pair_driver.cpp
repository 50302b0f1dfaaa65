#include "contact/pair_driver.hpp"

namespace drumdem {

void other_pair_contact(const PairParams& pp, const ContactGeometry& geo, double dt, PairList& L, int64_t sl) {
  const uint32_t c = L.contact[sl];
  const ContactForce cf = contact_force(pp, geo, dt, L.history[c]);
  if (cf.open)
    L.output[c] = PairOutput{cf.force, -cross(geo.normal, cf.tangential), cf.rolling};
  else
    close_pair_contact(L, sl);
}

}  // namespace drumdem
