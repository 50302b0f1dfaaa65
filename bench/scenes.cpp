#include "bench/scenes.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <unordered_map>

#include <sys/resource.h>
#include <unistd.h>

#include <fmt/format.h>

#include "contact/law_registry.hpp"
#include "core/error.hpp"
#include "core/periodic.hpp"
#include "model/time_step.hpp"
#include "neighbor/verlet.hpp"
#include "sim/step.hpp"

#ifndef DRUMDEM_SCENE_CACHE_DIR
#define DRUMDEM_SCENE_CACHE_DIR "scene-cache"
#endif

namespace drumdem {
namespace {

// Bump when the settling procedure or the file layout changes: old caches
// then no longer match and are regenerated.
constexpr int kBedSceneVersion = 2;

// Thesis Table 3.6: 3D size distribution (diameter um, count of 49,998).
constexpr std::array<double, 5> kDiameters{200e-6, 225e-6, 250e-6, 275e-6, 300e-6};  // m
constexpr std::array<int, 5> kCounts{7623, 11092, 12570, 11090, 7623};

constexpr double kYoungs = 3.0e9;          // Pa
constexpr double kPoisson = 0.3;           // -
constexpr double kDensity = 2440.0;        // kg/m^3
constexpr double kFriction = 0.35;         // particle-particle and particle-wall
constexpr double kYieldPressure = 3.0e28;  // Pa: never reached, elastic (thesis 3D run)
constexpr double kGravity = 9.81;          // m/s^2
constexpr double kPackingGuess = 0.58;     // settled solid fraction used to size the box

// splitmix64: small, portable, the same stream on every platform.
struct Rng {
  uint64_t s;
  uint64_t next() {
    uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
};

// Diameters of n particles in the Table 3.6 proportions (largest remainder),
// shuffled.
std::vector<double> bed_diameters(int n, Rng& rng) {
  const int total = [] { int t = 0; for (int c : kCounts) t += c; return t; }();
  std::array<int, 5> count{};
  std::array<double, 5> remainder{};
  int assigned = 0;
  for (size_t k = 0; k < kCounts.size(); ++k) {
    const double exact = static_cast<double>(kCounts[k]) * n / total;
    count[k] = static_cast<int>(std::floor(exact));
    remainder[k] = exact - count[k];
    assigned += count[k];
  }
  while (assigned < n) {
    const size_t k = std::max_element(remainder.begin(), remainder.end()) - remainder.begin();
    ++count[k];
    remainder[k] = -1.0;
    ++assigned;
  }
  std::vector<double> d;
  d.reserve(n);
  for (size_t k = 0; k < kCounts.size(); ++k) d.insert(d.end(), count[k], kDiameters[k]);
  for (size_t i = d.size(); i > 1; --i) std::swap(d[i - 1], d[rng.next() % i]);  // Fisher-Yates
  return d;
}

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

Model bed_model(double box_x, double box_z, double top, double smallest_radius, double mean_diameter,
                const BedSceneOptions& o) {
  Model m;
  m.dimension = 3;
  m.materials.push_back(Material{"glass", kYoungs, kPoisson, kDensity});
  m.set_pair(0, 0,
             make_pair_params(m.materials[0], m.materials[0], laws_of<Thornton1997, MindlinDeresiewicz>, kFriction, o.damping_ratio, kYieldPressure));
  m.walls.push_back(PlaneWall{{0, 0, 0}, {0, 1, 0}, {0, 0, 0}, 0});
  m.domain.periodic = {true, false, true};
  m.domain.lower = {0, 0, 0};
  m.domain.upper = {box_x, top, box_z};
  m.gravity = {0, -kGravity, 0};
  m.time_step = 0.4 * critical_time_step(m.materials, {smallest_radius});
  m.global_damping = 0.0;
  m.skin = o.skin_fraction * mean_diameter;
  return m;
}

double max_speed(const Particles& p) {
  double v2 = 0.0;
  for (size_t i = 0; i < p.size(); ++i)
    v2 = std::max(v2, p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
  return std::sqrt(v2);
}

double bed_top(const Particles& p) {
  double t = 0.0;
  for (size_t i = 0; i < p.size(); ++i) t = std::max(t, p.y[i] + p.radius[i]);
  return t;
}

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) { h ^= c; h *= 0x100000001b3ull; }
  return h;
}

// ---- cache file: header, particle arrays, wall history, pair history by id ----
constexpr char kMagic[8] = {'D', 'R', 'M', 'B', 'E', 'D', '0', '1'};

template <class T>
void put(std::ofstream& f, const std::vector<T>& v) {
  const uint64_t k = v.size();
  f.write(reinterpret_cast<const char*>(&k), sizeof k);
  f.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(k * sizeof(T)));
}
template <class T>
bool get(std::ifstream& f, std::vector<T>& v, uint64_t limit) {
  uint64_t k = 0;
  if (!f.read(reinterpret_cast<char*>(&k), sizeof k) || k > limit) return false;
  v.resize(k);
  return static_cast<bool>(f.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(k * sizeof(T))));
}

struct PairRecord {
  int32_t id_i, id_j;
  ContactHistory history;
};

// A settled state as stored: particle arrays, wall history and the pair
// histories in use, keyed by particle id (independent of the particle order).
struct SceneData {
  double time = 0.0;
  int64_t step = 0;
  std::array<std::vector<double>, 10> arrays;  // x y z vx vy vz wx wy wz radius
  std::vector<int32_t> material, id;
  std::vector<ContactHistory> wall;  // [wall * N + particle]
  std::vector<PairRecord> pairs;
};

SceneData capture(const State& s) {
  const Particles& p = s.particles;
  SceneData d;
  d.time = s.time;
  d.step = s.step;
  d.arrays = {p.x, p.y, p.z, p.vx, p.vy, p.vz, p.wx, p.wy, p.wz, p.radius};
  d.material = p.material;
  d.id = p.id;
  d.wall = s.wall_history;
  const int64_t n = static_cast<int64_t>(p.size());
  for (int64_t i = 0; i < n; ++i)
    for (int64_t sl = s.pairs.start[i]; sl < s.pairs.start[i + 1]; ++sl)
      if (s.pairs.open(sl)) d.pairs.push_back({p.id[i], p.id[s.pairs.partner[sl]], s.pairs.history_of(sl)});
  return d;
}

// A fresh, prepared state from the stored data: the same path for a bed just
// settled and one read from the cache, so both have the same layout.
State restore(const Model& model, const SceneData& d) {
  const auto& a = d.arrays;
  const size_t n = a[0].size();
  State fresh;
  Particles& p = fresh.particles;
  for (size_t i = 0; i < n; ++i)
    p.add({a[0][i], a[1][i], a[2][i]}, {a[3][i], a[4][i], a[5][i]}, {a[6][i], a[7][i], a[8][i]}, a[9][i],
          model.materials.at(d.material[i]).density, d.material[i]);
  p.id = d.id;
  fresh.time = d.time;
  fresh.step = d.step;
  prepare(model, fresh);  // may reorder particles; histories are attached by id below
  std::unordered_map<int32_t, int32_t> index;
  for (size_t i = 0; i < n; ++i) index[fresh.particles.id[i]] = static_cast<int32_t>(i);
  for (size_t w = 0; w < model.walls.size(); ++w)
    for (size_t i = 0; i < n; ++i) {
      const size_t k = w * n + index.at(d.id[i]);
      fresh.wall_history[k] = d.wall[w * n + i];
      fresh.wall_active[k] = d.wall[w * n + i].max_overlap != 0.0;
    }
  std::vector<int64_t> record(fresh.pairs.slots(), -1);  // the store in slot order, as a rebuild leaves it
  for (size_t k = 0; k < d.pairs.size(); ++k) {
    const int64_t sl = fresh.pairs.find(index.at(d.pairs[k].id_i), index.at(d.pairs[k].id_j));
    if (sl >= 0) record[sl] = static_cast<int64_t>(k);
  }
  fresh.pairs.history.reserve(1 + d.pairs.size());
  for (size_t sl = 0; sl < record.size(); ++sl)
    if (record[sl] >= 0) fresh.pairs.open_contact(sl, d.pairs[record[sl]].history);
  return fresh;
}

void save_scene(const std::string& path, const std::string& key, const SceneData& d) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  const std::string tmp = fmt::format("{}.tmp{}", path, static_cast<long>(::getpid()));
  {
    std::ofstream f(tmp, std::ios::binary);
    f.write(kMagic, sizeof kMagic);
    const std::vector<char> k(key.begin(), key.end());
    put(f, k);
    f.write(reinterpret_cast<const char*>(&d.time), sizeof d.time);
    f.write(reinterpret_cast<const char*>(&d.step), sizeof d.step);
    for (const auto& v : d.arrays) put(f, v);
    put(f, d.material);
    put(f, d.id);
    put(f, d.wall);
    put(f, d.pairs);
    if (!f) throw Error(fmt::format("cannot write scene cache {}", tmp));
  }
  std::filesystem::rename(tmp, path);
}

// False if absent, unreadable or not matching key.
bool load_scene(const std::string& path, const std::string& key, const Model& model, SceneData& d) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  char magic[8];
  if (!f.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0) return false;
  std::vector<char> k;
  if (!get(f, k, 4096) || std::string(k.begin(), k.end()) != key) return false;
  f.read(reinterpret_cast<char*>(&d.time), sizeof d.time);
  f.read(reinterpret_cast<char*>(&d.step), sizeof d.step);
  constexpr uint64_t limit = uint64_t(1) << 32;
  for (auto& v : d.arrays)
    if (!get(f, v, limit)) return false;
  if (!get(f, d.material, limit) || !get(f, d.id, limit) || !get(f, d.wall, limit) || !get(f, d.pairs, limit))
    return false;
  const size_t n = d.arrays[0].size();
  for (const auto& v : d.arrays)
    if (v.size() != n) return false;
  return d.material.size() == n && d.id.size() == n && d.wall.size() == n * model.walls.size();
}

// Sequential deposition (Visscher & Bolsterli 1972): each sphere, in the
// shuffled order, is dropped at a random (x, z) above the pile and descends
// by projected steepest descent (step down, push out of every overlapped
// sphere and the floor; halve the step when it stalls) until it rests in a
// pocket of three supports or on the floor. The pile is geometrically
// stable with zero overlaps; a short damped DEM run then loads the contacts.
struct Depositor {
  double box_x, box_z, cell;
  int nx, nz, ny = 0;
  std::vector<std::vector<int32_t>> cells;  // [(iy * nz + iz) * nx + ix]
  std::vector<double> column_top;           // highest sphere top per (ix, iz), m
  std::vector<double> X, Y, Z, R;

  Depositor(double lx, double lz, double d_max) : box_x(lx), box_z(lz) {
    nx = std::max(1, static_cast<int>(lx / (1.001 * d_max)));
    nz = std::max(1, static_cast<int>(lz / (1.001 * d_max)));
    cell = std::min(lx / nx, lz / nz);  // >= d_max: partners lie in the 27 cells around
    column_top.assign(static_cast<size_t>(nx) * nz, 0.0);
  }
  int cx(double x) const { return std::clamp(static_cast<int>(x / box_x * nx), 0, nx - 1); }
  int cz(double z) const { return std::clamp(static_cast<int>(z / box_z * nz), 0, nz - 1); }
  int cy(double y) const { return std::max(0, static_cast<int>(y / cell)); }
  double wrap(double v, double len) const { return v - len * std::floor(v / len); }

  void add(double x, double y, double z, double r) {
    const int iy = cy(y);
    if (iy >= ny) {
      ny = iy + 1;
      cells.resize(static_cast<size_t>(ny) * nz * nx);
    }
    const int32_t k = static_cast<int32_t>(X.size());
    X.push_back(x); Y.push_back(y); Z.push_back(z); R.push_back(r);
    cells[(static_cast<size_t>(iy) * nz + cz(z)) * nx + cx(x)].push_back(k);
    double& top = column_top[static_cast<size_t>(cz(z)) * nx + cx(x)];
    top = std::max(top, y + r);
  }

  // Spheres near (x, y, z), gathered once and reused while the dropped
  // sphere stays within `margin` of the gather point.
  struct Near { double x, y, z, reach; };
  std::vector<Near> near;
  double gx = 0, gy = 0, gz = 0, margin = 0;

  void gather(double x, double y, double z, double r) {
    near.clear();
    gx = x; gy = y; gz = z;
    margin = 0.5 * (cell - 2.0 * r) + 0.25 * cell;  // cell >= d_max >= 2r
    const double search = 2.0 * cell;  // covers r + R_k + margin
    const int ix = cx(x), iz = cz(z), iy = cy(y);
    // +-2 cells cover the search; on a narrow periodic axis visit each cell once.
    const int lo_x = nx < 5 ? 0 : -2, hi_x = nx < 5 ? nx - 1 : 2;
    const int lo_z = nz < 5 ? 0 : -2, hi_z = nz < 5 ? nz - 1 : 2;
    for (int qy = std::max(0, iy - 2); qy <= std::min(ny - 1, iy + 2); ++qy)
      for (int dz = lo_z; dz <= hi_z; ++dz)
        for (int dx = lo_x; dx <= hi_x; ++dx) {
          const int qx = nx < 5 ? dx : (ix + dx + nx) % nx, qz = nz < 5 ? dz : (iz + dz + nz) % nz;
          for (int32_t k : cells[(static_cast<size_t>(qy) * nz + qz) * nx + qx]) {
            double ex = X[k] - x, ez = Z[k] - z;
            ex -= box_x * std::nearbyint(ex / box_x);
            ez -= box_z * std::nearbyint(ez / box_z);
            const double ey = Y[k] - y;
            if (ex * ex + ey * ey + ez * ez < search * search) near.push_back({x + ex, Y[k], z + ez, r + R[k]});
          }
        }
  }

  // Push (x, y, z) out of every overlapped nearby sphere and the floor;
  // true if it moved. x and z are not wrapped here (near is unwrapped).
  bool project(double& x, double& y, double& z, double r) const {
    bool moved = false;
    const double tol = 1e-7 * r;  // overlap accepted as touching, m
    if (y < r - tol) { y = r; moved = true; }
    for (const Near& k : near) {
      const double ex = x - k.x, ey = y - k.y, ez = z - k.z;
      const double d2 = ex * ex + ey * ey + ez * ez;
      if (d2 >= (k.reach - tol) * (k.reach - tol)) continue;
      const double d = std::sqrt(d2);
      if (d == 0.0) { y = k.y + k.reach; moved = true; continue; }
      const double s = k.reach / d;
      x = k.x + ex * s;
      y = k.y + ey * s;
      z = k.z + ez * s;
      moved = true;
    }
    return moved;
  }

  void drop(double x, double z, double r) {
    double top = 0.0;
    const int ix = cx(x), iz = cz(z);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dx = -1; dx <= 1; ++dx)
        top = std::max(top, column_top[static_cast<size_t>((iz + dz + nz) % nz) * nx + (ix + dx + nx) % nx]);
    double y = top + r + 0.01 * r;  // feasible start: above every sphere around
    gather(x, y, z, r);
    double h = 0.5 * r;
    const double h_max = h, h_min = 1e-4 * r;
    for (int it = 0; it < 5000 && h > h_min; ++it) {
      if ((x - gx) * (x - gx) + (y - gy) * (y - gy) + (z - gz) * (z - gz) > margin * margin) {
        x = wrap(x, box_x);
        z = wrap(z, box_z);
        gather(x, y, z, r);
      }
      double tx = x, ty = y - h, tz = z;
      bool settled = false;
      for (int pass = 0; pass < 64 && !settled; ++pass) settled = !project(tx, ty, tz, r);
      if (!settled) { h *= 0.5; continue; }  // squeezed between spheres: reject the step
      const double mx = tx - x, my = ty - y, mz = tz - z;
      x = tx; y = ty; z = tz;
      const double moved2 = mx * mx + my * my + mz * mz;
      if (moved2 < 1e-6 * h * h) h *= 0.5;                            // stalled in a pocket
      else if (moved2 > 0.25 * h * h) h = std::min(2.0 * h, h_max);  // rolling freely
    }
    add(wrap(x, box_x), y, wrap(z, box_z), r);
  }
};

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double rms_speed(const Particles& p) {
  double v2 = 0.0;
  for (size_t i = 0; i < p.size(); ++i) v2 += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
  return std::sqrt(v2 / static_cast<double>(p.size()));
}

// Load the deposited contacts at normal gravity with strong global damping
// (grooves the deposition left are rolled out of, the elastic bed's bounce
// dies out), then check the bed stays at rest undamped at the model's time
// step. The damped phase runs at twice the time step (0.8 of the Rayleigh
// step, still below it; the contacts at 1 g are soft) and ends once the rms
// speed is below 5e-5 m/s (checked every `chunk` steps).
int64_t settle(const Model& final_model, State& s, const BedSceneOptions& o, double mean_diameter) {
  struct Phase { double damping, dt_factor, v_rms_stop; int64_t min_steps, max_steps; };
  const Phase phases[] = {
      {10000.0, 2.0, 5e-5, 1000, 8000},  // damped, velocity time constant 0.1 ms
      {0.0, 1.0, 1.0, 500, 500},         // undamped, the model's step
  };
  int64_t steps = 0;
  for (const Phase& ph : phases) {
    Model m = final_model;
    m.global_damping = ph.damping;
    m.time_step = ph.dt_factor * final_model.time_step;
    m.skin = std::max(final_model.skin, 0.1 * mean_diameter);
    s.pair_list_stale = true;  // skin changed
    const int64_t chunk = 250;
    for (int64_t k = 0; k < ph.max_steps; k += chunk) {
      advance(m, s, chunk);
      steps += chunk;
      const double v = rms_speed(s.particles);
      if (o.verbose)
        std::fprintf(stderr, "settle c=%g /s step %lld: rms speed %.3g m/s, max %.3g m/s, top %.4g mm, builds %lld\n",
                     ph.damping, static_cast<long long>(steps), v, max_speed(s.particles),
                     bed_top(s.particles) * 1e3, static_cast<long long>(s.pairs.builds));
      if (k + chunk >= ph.min_steps && v < ph.v_rms_stop) break;
    }
  }
  build_pair_list(final_model, s.particles, s.pairs);  // the final skin
  s.pair_list_stale = false;
  return steps;
}

}  // namespace

ContactCount count_contacts(const Model& model, const State& s) {
  const Particles& p = s.particles;
  const PairList& L = s.pairs;
  const PeriodicImage image(model.domain.periodic,
                            {model.domain.length().x, model.domain.length().y, model.domain.length().z});
  ContactCount c;
  const int64_t n = static_cast<int64_t>(p.size());
  if (static_cast<int64_t>(L.start.size()) == n + 1)
    for (int64_t i = 0; i < n; ++i)
      for (int64_t sl = L.start[i]; sl < L.start[i + 1]; ++sl) {
        const int32_t j = L.partner[sl];
        const double dx = image.fold(0, p.x[j] - p.x[i]), dy = image.fold(1, p.y[j] - p.y[i]),
                     dz = image.fold(2, p.z[j] - p.z[i]), r = p.radius[i] + p.radius[j];
        if (dx * dx + dy * dy + dz * dz < r * r) ++c.pairs;
      }
  for (const PlaneWall& w : model.walls)
    for (int64_t i = 0; i < n; ++i)
      if (p.radius[i] - dot(p.position(i) - (w.point + s.time * w.velocity), w.normal) > 0.0) ++c.walls;
  return c;
}

BedScene make_bed_scene(int n, const BedSceneOptions& o) {
  if (n < 50) throw Error(fmt::format("bed scene: n = {} is too small (need >= 50)", n));
  const double t_start = omp_get_wtime();
  Rng rng{o.seed * 0x2545F4914F6CDD1Dull + 12345};
  const std::vector<double> diameter = bed_diameters(n, rng);
  const double d_max = *std::max_element(diameter.begin(), diameter.end());
  const double d_min = *std::min_element(diameter.begin(), diameter.end());
  const double d_mean = mean_of(diameter);
  double volume = 0.0;
  for (double d : diameter) volume += std::numbers::pi / 6.0 * d * d * d;
  const double box_z = o.z_length;
  const double box_x = std::max(3.5 * (d_max + o.skin_fraction * d_mean), volume / (kPackingGuess * o.depth * box_z));

  BedScene scene;
  scene.info.box_x = box_x;
  scene.info.box_z = box_z;
  Model model = bed_model(box_x, box_z, o.depth, 0.5 * d_min, d_mean, o);

  const std::string key =
      fmt::format("bed v{} n{} seed{} depth{:.17g} z{:.17g} damping{:.17g} skin{:.17g} dt{:.17g}", kBedSceneVersion,
                  n, o.seed, o.depth, o.z_length, o.damping_ratio, o.skin_fraction, model.time_step);
  std::string path;
  if (o.use_cache) {
    const std::string dir = o.cache_dir.empty() ? std::string(DRUMDEM_SCENE_CACHE_DIR) : o.cache_dir;
    path = fmt::format("{}/bed-n{}-{:016x}.bin", dir, n, fnv1a(key));
    scene.info.cache_file = path;
    SceneData d;
    if (load_scene(path, key, model, d)) {
      scene.state = restore(model, d);
      scene.info.from_cache = true;
    }
  }

  if (!scene.info.from_cache) {
    Depositor dep(box_x, box_z, d_max);
    for (int i = 0; i < n; ++i) dep.drop(rng.uniform() * box_x, rng.uniform() * box_z, 0.5 * diameter[i]);
    if (o.verbose) std::fprintf(stderr, "deposited %d spheres in %.2f s\n", n, omp_get_wtime() - t_start);
    State s;
    for (int i = 0; i < n; ++i) s.particles.add({dep.X[i], dep.Y[i], dep.Z[i]}, {0, 0, 0}, {0, 0, 0}, dep.R[i], kDensity, 0);
    prepare(model, s);
    scene.info.settle_steps = settle(model, s, o, d_mean);
    const SceneData d = capture(s);
    if (o.use_cache) save_scene(path, key, d);
    scene.state = restore(model, d);  // the same layout as a bed read from the cache
  }
  scene.model = model;
  scene.info.bed_depth = bed_top(scene.state.particles);
  scene.info.max_speed = max_speed(scene.state.particles);
  scene.info.contacts_per_particle = count_contacts(scene.model, scene.state).per_particle(n);
  scene.info.prepare_seconds = omp_get_wtime() - t_start;
  return scene;
}

double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1024.0 * static_cast<double>(u.ru_maxrss);  // Linux: KiB
}

BedBenchResult run_bed_benchmark(int n, int threads, int steps) {
  BedScene scene = make_bed_scene(n);
  const int previous = omp_get_max_threads();
  omp_set_num_threads(std::max(1, threads));
  BedBenchResult r;
  r.n = n;
  r.threads = threads;
  r.steps = steps;
  r.scene_seconds = scene.info.prepare_seconds;
  r.scene_from_cache = scene.info.from_cache;
  State& s = scene.state;
  // Warm-up: caches, first touch, thread start; one rebuild first so the
  // list's scratch is allocated (and counted in bytes) as in any long run.
  s.pair_list_stale = true;
  advance(scene.model, s, 10);
  s.timing = PhaseTimes{};
  const int64_t builds = s.pairs.builds;
  const double t0 = omp_get_wtime();
  const double c0 = process_cpu_seconds();
  advance(scene.model, s, steps);
  r.seconds = omp_get_wtime() - t0;
  r.cpu_seconds = process_cpu_seconds() - c0;
  omp_set_num_threads(previous);
  r.rebuilds = s.pairs.builds - builds;
  r.particle_steps_per_second = r.seconds > 0.0 ? static_cast<double>(n) * steps / r.seconds : 0.0;
  r.bytes_per_particle = static_cast<double>(s.bytes()) / n;
  r.rebuild_per_particle = static_cast<double>(s.pairs.rebuild_workspace) / n;
  r.peak_rss_per_particle = peak_rss_bytes() / n;
  r.contacts_per_particle = count_contacts(scene.model, s).per_particle(n);
  r.slots_per_particle = static_cast<double>(s.pairs.slots()) / n;
  r.neighbours_seconds = s.timing.neighbours;
  r.contacts_seconds = s.timing.contacts;
  r.walls_seconds = s.timing.walls;
  r.integration_seconds = s.timing.integration;
  return r;
}

}  // namespace drumdem
