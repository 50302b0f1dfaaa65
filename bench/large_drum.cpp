#include "bench/large_drum.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "sim/step.hpp"

namespace drumdem {

int64_t large_drum_copies(int64_t n, int64_t n_slice) {
  return std::max<int64_t>(1, std::llround(double(n) / double(std::max<int64_t>(n_slice, 1))));
}

SettledDrum large_drum(const SettledDrum& slice, int64_t copies) {
  const Model& m = slice.turning;
  if (!m.drum || m.dimension != 3 || m.drum->ends != DrumEnds::periodic || !m.domain.periodic[2])
    throw Error("bench: --case large-drum needs a 3D drum slice with periodic ends");
  if (copies < 1) throw Error("bench: --case large-drum needs at least one slice");
  const auto t0 = std::chrono::steady_clock::now();
  const double length = m.domain.length().z, zlo = m.domain.lower.z;
  SettledDrum d;
  d.turning = m;
  d.turning.drum->length = length * double(copies);
  d.turning.domain.upper.z = zlo + length * double(copies);
  const Particles& a = slice.state.particles;
  Particles& p = d.state.particles;
  const size_t n = a.size();
  for (int64_t k = 0; k < copies; ++k)
    for (size_t i = 0; i < n; ++i) {
      // The slice's own position folded into its period, then shifted.
      const double z = zlo + (a.z[i] - zlo) - length * std::floor((a.z[i] - zlo) / length) + length * double(k);
      p.add({a.x[i], a.y[i], z}, a.velocity(i), a.spin(i), a.radius[i], 1.0, a.material[i]);
      p.mass.back() = a.mass[i];
      p.inv_mass.back() = a.inv_mass[i];
      p.inv_inertia.back() = a.inv_inertia[i];
    }
  p.shrink_to_fit();  // appended one at a time: no doubled capacity in the memory figures
  d.state.time = slice.state.time;
  d.state.step = slice.state.step;
  d.state.drum_angle = slice.state.drum_angle;
  prepare(d.turning, d.state);  // cell order, fresh histories
  d.basis = fmt::format("{} slice(s) of {} laid end to end along the axis, drum length {:.4g} m ({})", copies, n,
                        d.turning.drum->length, slice.basis);
  d.from_cache = slice.from_cache;
  d.seconds = slice.seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return d;
}

}  // namespace drumdem
