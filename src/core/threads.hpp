// How many OpenMP threads a pass over n particles is worth. Waking, joining
// and synchronising a thread costs microseconds a step whatever the work, so
// a small run is faster on one thread (a lone sphere ran 4x slower on two);
// from kMinParticlesPerThread particles a thread, every thread asked for.
// Results do not depend on the thread count (the step is bit-identical on
// any), so this changes only the speed.
#pragma once
#include <omp.h>

#include <algorithm>
#include <cstdint>

namespace drumdem {

inline constexpr int64_t kMinParticlesPerThread = 128;

inline int threads_for(int64_t particles) {
  const int64_t useful = std::max<int64_t>(1, particles / kMinParticlesPerThread);
  return static_cast<int>(std::min<int64_t>(useful, omp_get_max_threads()));
}

}  // namespace drumdem
