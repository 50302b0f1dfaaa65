#include "contact/pair_driver.hpp"

namespace drumdem {

bool other_pair_contact(const PairParams& pp, const ContactGeometry& geo, double dt, ContactHistory& h,
                        PairOutput& out) {
  const ContactForce cf = contact_force(pp, geo, dt, h);
  if (cf.open) out = PairOutput{cf.force, -cross(geo.normal, cf.tangential), cf.rolling};
  return cf.open;
}

}  // namespace drumdem
