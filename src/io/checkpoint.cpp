#include "io/checkpoint.hpp"

#include <bit>
#include <cstdio>
#include <cstring>
#include <fmt/format.h>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "neighbor/verlet.hpp"

namespace drumdem {
namespace {

static_assert(std::endian::native == std::endian::little, "checkpoints are written little-endian");
// Raw structs in the file: a change of layout needs a new checkpoint_version.
static_assert(sizeof(ContactHistory) == 120 && std::is_trivially_copyable_v<ContactHistory>);
static_assert(sizeof(StoreEntry) == 128 && std::is_trivially_copyable_v<StoreEntry>);
static_assert(sizeof(PairOutput) == 72 && std::is_trivially_copyable_v<PairOutput>);
static_assert(sizeof(DrumLoad) == 32 && std::is_trivially_copyable_v<DrumLoad>);
static_assert(sizeof(RunProgress) == 96 && std::is_trivially_copyable_v<RunProgress>);
static_assert(sizeof(RunTag) == 32 && std::is_trivially_copyable_v<RunTag>);
static_assert(sizeof(Bond) == 72 && std::is_trivially_copyable_v<Bond>);
// Tripwires: a field added to the state must join the list below (and the version go up).
constexpr size_t vec = sizeof(std::vector<double>);
static_assert(sizeof(Wetting) == 7 * vec, "new Wetting field: add it to visit_checkpoint_fields");
static_assert(sizeof(Particles) == 22 * vec, "new Particles field: add it to visit_particle_fields");
// Not saved, derived on restore (advance() rebuilds them when their sizes do
// not match): PairList::between_output, between_rolling, rolling, between_start and between_position
// (the reverse index's; each step writes an open contact's output before any
// read; zero on restore), State::wall_active and State::drum_active
// (from the histories), PairList::rebuild_workspace (a diagnostic), pending (step
// scratch), force_block (chosen again by the step, sim/step.cpp), and holes,
// closed and holes_known (the store's holes: derived from the slots by the
// first open_pending, state/pair_list.hpp), reference_error (from x0 y0 z0),
// path_build and look_ahead (the pair loop's path, chosen again for the
// restored list by the first step, sim/step.cpp).
static_assert(sizeof(PairList) == 16 * vec + 64, "new PairList field: add it to visit_checkpoint_fields");
static_assert(sizeof(State) == sizeof(Particles) + sizeof(PairList) + sizeof(Wetting) + 7 * vec + 8 + sizeof(RunProgress) + sizeof(RunTag) + 16 + 8 +
                                   sizeof(PhaseTimes),
              "new State field: add it to visit_checkpoint_fields");

constexpr std::string_view magic = "DRUMDEM CHECKPOINT\n";

template <class T> struct is_vector : std::false_type {};
template <class T> struct is_vector<std::vector<T>> : std::true_type {};
template <class T> struct is_vector<PageVector<T>> : std::true_type {};

// The explicit field list; f(name, field) for each, same order on write and
// read. A field is a std::vector or one trivially copyable value.
template <class P, class F>
void visit_particle_fields(P& p, F&& f) {
  f("x", p.x); f("y", p.y); f("z", p.z);
  f("vx", p.vx); f("vy", p.vy); f("vz", p.vz);
  f("wx", p.wx); f("wy", p.wy); f("wz", p.wz);
  f("fx", p.fx); f("fy", p.fy); f("fz", p.fz);
  f("tx", p.tx); f("ty", p.ty); f("tz", p.tz);
  f("radius", p.radius); f("mass", p.mass); f("inv_mass", p.inv_mass); f("inv_inertia", p.inv_inertia);
  f("wet_surface_energy", p.wet_surface_energy);
  f("material", p.material); f("id", p.id);
}

template <class S, class F>
void visit_checkpoint_fields(S& s, F&& f) {
  f("run", s.run);
  f("time", s.time); f("step", s.step); f("pair_list_stale", s.pair_list_stale);
  f("drum_angle", s.drum_angle); f("progress", s.progress);
  visit_particle_fields(s.particles, f);
  f("pairs.builds", s.pairs.builds);
  f("pairs.start", s.pairs.start); f("pairs.partner", s.pairs.partner);
  f("pairs.contact", s.pairs.contact);
  f("pairs.history", s.pairs.history);
  f("pairs.x0", s.pairs.x0); f("pairs.y0", s.pairs.y0); f("pairs.z0", s.pairs.z0);
  f("wall_history", s.wall_history);
  f("drum_slot", s.drum_slot);
  f("drum_history", s.drum_history);
  f("drum_load", s.drum_load);
  auto& w = s.wetting;
  f("wetting.spray_time", w.spray_time); f("wetting.dry_time", w.dry_time); f("wetting.zone_energy", w.zone_energy);
  f("wetting.spray", w.spray); f("wetting.inside", w.inside); f("wetting.residence", w.residence);
  f("wetting.passes", w.passes); f("bonds", s.bonds);
}

struct Header {
  uint64_t particles = 0, slots = 0;
};

class Writer {
 public:
  explicit Writer(const std::filesystem::path& path) : file_(path, "checkpoint") {}
  void bytes(const void* p, size_t n) { file_.write(p, n); hash_ = fnv1a(p, n, hash_); }
  template <class T> void value(T v) { bytes(&v, sizeof v); }
  void finish() { const uint64_t h = hash_; file_.write(&h, sizeof h); file_.commit(true); }
 private:
  AtomicFile file_;
  uint64_t hash_ = fnv1a_offset;
};

class Reader {
 public:
  explicit Reader(const std::filesystem::path& path) : path_(path) {
    std::error_code ec;
    size_ = std::filesystem::file_size(path, ec);
    f_.reset(std::fopen(path.c_str(), "rb"));
    if (ec || !f_) throw Error(fmt::format("{}: cannot open checkpoint", path.string()));
    std::setvbuf(f_.get(), nullptr, _IOFBF, size_t(1) << 20);
  }
  [[noreturn]] void fail(std::string_view why) const {
    throw Error(fmt::format("{}: {} (at byte {} of {})", path_.string(), why, offset_, size_));
  }
  uint64_t remaining() const { return size_ - offset_; }
  void bytes(void* p, size_t n) {
    if (n == 0) return;
    if (n > remaining() || std::fread(p, 1, n, f_.get()) != n) fail("truncated checkpoint");
    offset_ += n;
    hash_ = fnv1a(p, n, hash_);
  }
  template <class T> T value() { T v; bytes(&v, sizeof v); return v; }
  void finish() {
    const uint64_t expected = hash_;
    uint64_t stored = 0;
    bytes(&stored, sizeof stored);
    if (stored != expected) fail("corrupt checkpoint (checksum mismatch)");
    if (remaining() != 0) fail("corrupt checkpoint (trailing bytes)");
  }
 private:
  struct Close { void operator()(std::FILE* f) const { std::fclose(f); } };
  std::filesystem::path path_;
  std::unique_ptr<std::FILE, Close> f_;
  uint64_t size_ = 0, offset_ = 0, hash_ = fnv1a_offset;
};

// Sizes and indices agree with the header; returns a reason or "" if fine.
std::string inconsistency(const State& s, const Header& h) {
  const size_t n = h.particles;
  std::string bad;
  visit_particle_fields(s.particles, [&](const char* name, const auto& v) {
    if (v.size() != n && bad.empty()) bad = fmt::format("{} has {} entries, not {}", name, v.size(), n);
  });
  if (!bad.empty()) return bad;
  const PairList& L = s.pairs;
  if (L.partner.size() != h.slots || L.contact.size() != h.slots) return "pair slot arrays disagree with the header";
  if (L.start.empty()) {
    if (h.slots != 0 || !L.x0.empty()) return "pair slots without pairs.start";
    if (L.history.size() > 1) return "pairs.history without pairs.start";
  } else {
    if (L.start.size() != n + 1 || L.start[0] != 0 || static_cast<uint64_t>(L.start[n]) != h.slots)
      return "pairs.start does not span the slots";
    if (L.x0.size() != n || L.y0.size() != n || L.z0.size() != n) return "pairs.x0/y0/z0 sizes";
    for (size_t i = 0; i < n; ++i)  // from 0 to the slot count, so every slot below is in range
      if (L.start[i + 1] < L.start[i]) return "pairs.start decreases";
    for (size_t i = 0; i < n; ++i) {
      for (int64_t sl = L.start[i]; sl < L.start[i + 1]; ++sl)
        if (L.partner[sl] <= static_cast<int32_t>(i) || static_cast<size_t>(L.partner[sl]) >= n)
          return fmt::format("pairs.partner[{}] out of range", sl);
    }
    // The store of open contacts (state/pair_list.hpp): entry 0 the empty
    // contact, each other entry named by one slot at most.
    const StoreEntry empty{};
    if (L.history.empty() || std::memcmp(&L.history[0], &empty, sizeof empty) != 0)
      return "pairs.history[0] is not the empty contact";
    std::vector<uint8_t> named(L.history.size(), 0);
    for (size_t sl = 0; sl < L.contact.size(); ++sl) {
      const uint32_t c = L.contact[sl];
      if (c >= L.history.size()) return fmt::format("pairs.contact[{}] out of range", sl);
      if (c != 0 && named[c]++) return fmt::format("pairs.contact[{}] names another slot's contact", sl);
    }
  }
  if (n > 0 && s.wall_history.size() % n != 0) return "wall_history size";
  if (!s.drum_slot.empty() && s.drum_slot.size() != n) return "drum_slot size";
  int64_t slots = 0;  // drum_slot: -1 or the next slot, in particle order (sim/drum_slots.cpp)
  for (const int32_t k : s.drum_slot) {
    if (k != -1 && k != slots) return "drum_slot out of order";
    slots += k != -1;
  }
  if (s.drum_history.size() != 3 * static_cast<size_t>(slots) &&
      s.drum_history.size() != 6 * static_cast<size_t>(slots))
    return "drum_history size";  // 3 a particle, or 6 with a prism or lifters (model/drum.hpp: drum_slots)
  if (!s.drum_load.empty() && s.drum_load.size() != static_cast<size_t>(slots)) return "drum_load size";
  const Wetting& w = s.wetting;
  if (!w.empty()) {
    if (w.spray.size() != n || w.spray_time.size() != n || w.dry_time.size() != n || w.zone_energy.size() != n ||
        w.inside.size() != n || w.residence.size() != w.passes.size() || (n > 0 && w.residence.size() % n != 0))
      return "wetting array sizes";
    const int32_t sprays = n > 0 ? static_cast<int32_t>(w.residence.size() / n) : 0;
    for (size_t i = 0; i < n; ++i)
      if (w.spray[i] < -1 || w.spray[i] >= sprays || w.inside[i] < -1 || w.inside[i] >= sprays)
        return fmt::format("wetting.spray[{}] out of range", i);
  }
  for (size_t b = 0; b < s.bonds.size(); ++b) {
    const Bond& d = s.bonds[b];
    if (d.i < 0 || d.j <= d.i || static_cast<size_t>(d.j) >= n) return fmt::format("bonds[{}] pair out of range", b);
    if (b > 0 && !(s.bonds[b - 1].i < d.i || (s.bonds[b - 1].i == d.i && s.bonds[b - 1].j < d.j)))
      return "bonds not sorted";
  }
  return "";
}

// One section: name, element size, count, elements (a value is a section of one).
template <class V>
void write_section(Writer& w, std::string_view name, const V& v) {
  w.value(static_cast<uint32_t>(name.size()));
  w.bytes(name.data(), name.size());
  if constexpr (is_vector<V>::value) {
    using T = typename V::value_type;
    w.value(static_cast<uint32_t>(sizeof(T)));
    w.value(static_cast<uint64_t>(v.size()));
    w.bytes(v.data(), v.size() * sizeof(T));
  } else {
    static_assert(std::is_trivially_copyable_v<V>);
    w.value(static_cast<uint32_t>(sizeof(V)));
    w.value(uint64_t{1});
    w.bytes(&v, sizeof v);
  }
}

template <class V>
void read_section(Reader& r, std::string_view name, V& v) {
  const auto length = r.value<uint32_t>();
  if (length > 64) r.fail(fmt::format("corrupt checkpoint (bad section before {})", name));
  std::string found(length, '\0');
  r.bytes(found.data(), length);
  if (found != name) r.fail(fmt::format("corrupt checkpoint (section '{}' where '{}' belongs)", found, name));
  using T = typename std::conditional_t<is_vector<V>::value, V, std::vector<V>>::value_type;
  if (r.value<uint32_t>() != sizeof(T)) r.fail(fmt::format("corrupt checkpoint ({}: element size)", name));
  const auto count = r.value<uint64_t>();
  if constexpr (is_vector<V>::value) {
    if (count > r.remaining() / sizeof(T)) r.fail(fmt::format("truncated checkpoint (in {})", name));
    v.resize(count);
    r.bytes(v.data(), count * sizeof(T));
  } else {
    if (count != 1) r.fail(fmt::format("corrupt checkpoint ({}: not one value)", name));
    r.bytes(&v, sizeof v);
  }
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const State& s) {
  Writer w(path);
  w.bytes(magic.data(), magic.size());
  w.value(checkpoint_version);
  w.value(static_cast<uint64_t>(s.particles.size()));
  w.value(static_cast<uint64_t>(s.pairs.slots()));
  visit_checkpoint_fields(s, [&](std::string_view name, const auto& v) {
    if constexpr (std::is_same_v<std::decay_t<decltype(v)>, bool>) write_section(w, name, uint8_t(v ? 1 : 0));
    else write_section(w, name, v);
  });
  w.finish();
}

void read_checkpoint(const std::filesystem::path& path, State& out) {
  Reader r(path);
  std::string got(magic.size(), '\0');
  if (r.remaining() < magic.size()) r.fail("not a drumdem checkpoint (too short)");
  r.bytes(got.data(), got.size());
  if (got != magic) r.fail("not a drumdem checkpoint (bad header)");
  const auto version = r.value<uint32_t>();
  if (version != checkpoint_version)
    r.fail(fmt::format("checkpoint format version {} is not supported (this build reads {})", version,
                       checkpoint_version));
  Header h;
  h.particles = r.value<uint64_t>();
  h.slots = r.value<uint64_t>();
  State s;
  visit_checkpoint_fields(s, [&](std::string_view name, auto& v) {
    if constexpr (std::is_same_v<std::decay_t<decltype(v)>, bool>) {
      uint8_t b = 0;
      read_section(r, name, b);
      if (b > 1) r.fail(fmt::format("corrupt checkpoint ({} is not 0 or 1)", name));
      v = b != 0;
    } else {
      read_section(r, name, v);
    }
  });
  r.finish();
  if (const std::string why = inconsistency(s, h); !why.empty())
    r.fail(fmt::format("inconsistent checkpoint: {}", why));
  if (!s.pairs.start.empty()) refresh_pair_index(s.pairs, h.particles);  // reverse index and outputs
  out = std::move(s);
}

uint64_t fnv1a(const void* data, size_t bytes, uint64_t hash) {
  const auto* b = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < bytes; ++i) hash = (hash ^ b[i]) * 0x100000001b3ull;
  return hash;
}

uint64_t particle_hash(const Particles& p) {
  uint64_t h = fnv1a_offset;
  visit_particle_fields(p, [&](const char*, const auto& v) { h = fnv1a(v.data(), v.size() * sizeof(v[0]), h); });
  return h;
}

uint64_t state_hash(const State& s) {
  uint64_t h = particle_hash(s.particles);
  auto add = [&](const auto& v) { h = fnv1a(v.data(), v.size() * sizeof(v[0]), h); };
  add(s.pairs.start);
  add(s.pairs.partner);
  add(s.pairs.contact);
  add(s.pairs.history);
  add(s.wall_history);
  add(s.drum_slot);
  add(s.drum_history);
  add(s.wetting.spray_time); add(s.wetting.dry_time); add(s.wetting.zone_energy); add(s.wetting.spray);
  add(s.wetting.inside); add(s.wetting.residence); add(s.wetting.passes); add(s.bonds);
  h = fnv1a(&s.drum_angle, sizeof s.drum_angle, h);
  h = fnv1a(&s.time, sizeof s.time, h);
  return fnv1a(&s.step, sizeof s.step, h);
}

}  // namespace drumdem
