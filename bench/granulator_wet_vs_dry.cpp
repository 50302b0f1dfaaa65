// The cost of a wet, turning granulator bed against the same bed dry: a
// checkpoint of a granulation run taken after the spray has formed bonds,
// stepped with its scenario's last-stage model ("wet": sprays, wetting and
// bonds pulling through their JKR contacts), or with the sprays, wetting and
// bonds removed and every contact at its pair's dry surface energy ("dry":
// JKR at gamma = 0, which is Hertz, + Thornton's adhesive law, which is then
// Mindlin-Deresiewicz: the granulator's laws without binder), or with the
// bead-bead law of the thesis's dry run, Thornton (1997) elastic +
// Mindlin-Deresiewicz ("thornton"). Same positions, velocities and contacts.
// The count that matters is instructions per step under callgrind
// (bench/granulator_wet_vs_dry.sh); the wall time printed is for a quiet machine.
//   drumdem_granulator_wet_vs_dry SCENARIO CHECKPOINT wet|dry|thornton [steps]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "contact/law_registry.hpp"
#include "granulation/granulation.hpp"
#include "io/checkpoint.hpp"
#include "scenario/scenario.hpp"
#include "sim/step.hpp"

using namespace drumdem;

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: drumdem_granulator_wet_vs_dry SCENARIO CHECKPOINT wet|dry|thornton [steps]\n");
    return 2;
  }
  const std::string laws = argv[3];
  const int steps = argc > 4 ? std::atoi(argv[4]) : 50;
  if (laws != "wet" && laws != "dry" && laws != "thornton") {
    std::fprintf(stderr, "laws must be wet, dry or thornton\n");
    return 2;
  }
  try {
    const Scenario sc = load_scenario(argv[1]);
    Model m = sc.stages.back().model;
    State s;
    read_checkpoint(argv[2], s);
    const size_t bonds = s.bonds.size();
    if (laws != "wet") {
      m.sprays.clear();
      s.bonds.clear();
      s.wetting = Wetting{};
      for (double& g : s.particles.wet_surface_energy) g = 0.0;
      for (PairParams& p : m.pair_params) {
        if (!has_surface_energy(p)) continue;
        p.max_surface_energy = p.surface_energy;
        if (laws == "thornton") {
          p.laws = laws_of<Thornton1997, MindlinDeresiewicz>;
          p.beyond_contact = false;
          p.yield_pressure = 3.0e28;  // Pa: elastic (Table 3.7)
          derive_yield_constants(p);
          p.surface_energy = p.max_surface_energy = 0.0;
        }
      }
      for (size_t i = 0; i < s.particles.size(); ++i)
        for (int64_t sl = s.pairs.start[i]; sl < s.pairs.start[i + 1]; ++sl) {
          const PairParams& p = m.pair(s.particles.material[i], s.particles.material[s.pairs.partner[sl]]);
          if (has_surface_energy(p) && s.pairs.open(sl)) s.pairs.history_of(sl).surface_energy = p.surface_energy;
        }
      // The list rebuilt with this model's reach, the histories as its laws keep them.
      adopt(m, s);
    }
    advance_granulation(m, s, 1, nullptr);
    const auto t0 = std::chrono::steady_clock::now();
    advance_granulation(m, s, steps, nullptr);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto open = static_cast<int64_t>(s.pairs.open_contacts());
    std::printf(
        "%s: %zu particles at t = %.4f s, %d steps, %.3g s, %.3g particle-steps/s, %lld open pair contacts, "
        "%zu bonds (checkpoint: %zu), %lld rebuilds\n",
        laws.c_str(), s.particles.size(), s.time, steps, seconds, s.particles.size() * double(steps) / seconds,
        static_cast<long long>(open), s.bonds.size(), bonds, static_cast<long long>(s.pairs.builds));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "drumdem_granulator_wet_vs_dry: %s\n", e.what());
    return 1;
  }
  return 0;
}
