// Per-contact history, one plain struct per contact (particle pair or
// particle-wall). Zero means "no contact": a contact that opens is reset.
// 120 bytes: the normal law's part (24 B), the tangential law's (72 B) and the
// rolling law's (24 B).
// Each law declares how much of its part it uses (LawInfo::history_bytes,
// contact/law_info.hpp): Hertz 16 B, Thornton (1997) and JKR 24 B, Mindlin-Deresiewicz
// 72 B, the no-slip spring 28 B; a layout per law can shrink to that.
#pragma once
#include <cstdint>

namespace drumdem {

struct ContactHistory {
  // Normal law's part.
  double normal_force = 0.0;  // elastic normal force N at the last step, N (dashpot excluded)
  double max_overlap = 0.0;   // delta*: largest overlap so far, m (Thornton 1997 unloading)
  union {
    double max_force = 0.0;  // F*: elastic normal force at delta*, N (Thornton 1997)
    // gamma of this contact, J/m^2 (JKR): set from the pair's surface_energy
    // when the contact forms; a pass over the contacts may rewrite it while
    // the contact is open (a granulation bond's energy). Zero: no adhesion.
    double surface_energy;
  };
  // Tangential law's part.
  double tangential[3] = {0, 0, 0};  // elastic tangential force T on the second body, N (in contact plane)
  // Mindlin-Deresiewicz bookkeeping (thesis A.10-A.12): reference direction u
  // in the contact plane along which virgin loading is positive, the turning
  // point forces T_1 (unloading began) and T_2 (reloading began), signed along u.
  double direction[3] = {0, 0, 0};
  double turn_unload = 0.0;   // T_1, N
  double turn_reload = 0.0;   // T_2, N
  int32_t path = 0;           // k: 0 loading, 1 unloading, 2 reloading
  int32_t sliding = 0;        // 1 while |T| is capped at mu N (diagnostic)
  // Rolling law's part: the EPSD spring torque M_k on body 1 (contact/rolling_law.hpp), N m.
  double rolling[3] = {0, 0, 0};
};

}  // namespace drumdem
