#include "contact/pair_driver.hpp"

namespace drumdem {

void other_pair_contact(const PairParams& pp, const ContactGeometry& geo, double dt, PairList& L, int64_t sl) {
  const ContactForce cf = contact_force(pp, geo, dt, L.history[sl]);
  L.active[sl] = cf.open;
  L.output[sl] = cf.open ? PairOutput{cf.force, -cross(geo.normal, cf.tangential), cf.rolling} : PairOutput{};
}

}  // namespace drumdem
