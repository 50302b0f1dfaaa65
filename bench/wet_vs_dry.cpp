// The cost of the wet contact laws against the dry ones on the same bed:
// the settled bed of bench/scenes.hpp (Thornton 1997 + Mindlin-Deresiewicz)
// stepped with its own laws ("dry"), with Hertz + Mindlin-Deresiewicz
// ("hertz"), or with JKR + Thornton's (1991) adhesive friction at a surface
// energy gamma ("wet"), or with its own laws and rolling resistance
// ("epsd": Ai et al.'s model C, mu_r 0.1, c_r 2.25, eta_r 0.3, on every
// pair and the floor), every other parameter equal, from the same state
// with fresh contact histories. The count that matters is instructions per
// step of advance() under callgrind (bench/wet_vs_dry.sh); the wall time
// printed is for a quiet machine.
//   drumdem_wet_vs_dry LAWS [particles] [steps] [gamma]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/scenes.hpp"
#include "contact/law_registry.hpp"
#include "sim/step.hpp"

using namespace drumdem;

int main(int argc, char** argv) {
  const std::string laws = argc > 1 ? argv[1] : "dry";
  const int n = argc > 2 ? std::atoi(argv[2]) : 2000;
  const int steps = argc > 3 ? std::atoi(argv[3]) : 200;
  const double gamma = argc > 4 ? std::atof(argv[4]) : 0.1;  // J/m^2
  if (laws != "dry" && laws != "hertz" && laws != "wet" && laws != "epsd") {
    std::fprintf(stderr, "usage: drumdem_wet_vs_dry dry|hertz|wet|epsd [particles] [steps] [gamma]\n");
    return 2;
  }
  BedScene b = make_bed_scene(n);
  Model m = b.model;
  for (PairParams& p : m.pair_params) {
    if (laws == "wet") {
      p.laws = laws_of<Jkr, ThorntonAdhesive>;
      p.beyond_contact = true;
      p.surface_energy = p.max_surface_energy = gamma;
    } else if (laws == "hertz") {
      p.laws = laws_of<Hertz, MindlinDeresiewicz>;
    } else if (laws == "epsd") {
      p.laws.rolling = law_id<EpsdRolling>;
      p.rolling_friction = 0.1;
      p.rolling_stiffness = 2.25;
      p.rolling_damping = 0.3;
    }
  }
  State s = b.state;
  // Fresh histories: every contact forms again under the chosen laws.
  s.pairs.close_all();
  for (auto& h : s.wall_history) h = ContactHistory{};
  adopt(m, s);
  advance(m, s, 1);  // contacts form
  const auto t0 = std::chrono::steady_clock::now();
  advance(m, s, steps);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto open = static_cast<int64_t>(s.pairs.open_contacts());
  std::printf("%s: %d particles, %d steps, %.3g s, %.3g particle-steps/s, %lld open pair contacts, %lld rebuilds\n",
              laws.c_str(), n, steps, seconds, n * double(steps) / seconds, static_cast<long long>(open),
              static_cast<long long>(s.pairs.builds));
  return 0;
}
