// What re-sorting buys (neighbor/resort.hpp): the settled drum of `drumdem
// bench --case SCENARIO` (the scene cache) turned STEPS steps from rest on
// THREADS threads (1 by default), in the order the settle left its particles ("plain") or
// renumbered in cell order first ("sorted"), the list rebuilt first in both.
// Under callgrind (bench/resort_cost.sh) the instructions and, with its
// cache simulation, the cache misses per step of the two orders; natively,
// the wall time of one re-sort (cell order and renumbering) and of the
// rebuild after it.
//   drumdem_resort_cost SCENARIO plain|sorted [steps] [threads]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/drum_scene.hpp"
#include "neighbor/resort.hpp"
#include "sim/step.hpp"

using namespace drumdem;

int main(int argc, char** argv) {
  if (argc < 3 || (std::string(argv[2]) != "plain" && std::string(argv[2]) != "sorted")) {
    std::fprintf(stderr, "usage: drumdem_resort_cost SCENARIO plain|sorted [steps] [threads]\n");
    return 2;
  }
  const bool sorted = std::string(argv[2]) == "sorted";
  const long steps = argc > 3 ? std::atol(argv[3]) : 10;
  omp_set_num_threads(argc > 4 ? std::max(1, std::atoi(argv[4])) : 1);
  try {
    SettledDrum d = settled_drum(argv[1]);
    Model& m = d.turning;
    State& s = d.state;
    m.stage_start = s.time;
    m.sort_interval = 0;  // the order chosen here stays
    const auto t0 = std::chrono::steady_clock::now();
    if (sorted) permute_state(s, cell_order(m, s.particles));
    const auto t1 = std::chrono::steady_clock::now();
    s.pair_list_stale = true;
    advance(m, s, 1);
    const auto t2 = std::chrono::steady_clock::now();
    advance(m, s, steps - 1);
    const auto t3 = std::chrono::steady_clock::now();
    const auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    std::printf("%s: %zu particles; re-sort %.1f ms, first step (rebuild) %.1f ms, %ld more steps %.1f ms each\n",
                argv[2], s.particles.size(), ms(t0, t1), ms(t1, t2), steps - 1,
                steps > 1 ? ms(t2, t3) / double(steps - 1) : 0.0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "drumdem_resort_cost: %s\n", e.what());
    return 1;
  }
  return 0;
}
