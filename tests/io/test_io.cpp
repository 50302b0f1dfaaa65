// src/io: checkpoint round trip (bit-for-bit continuation), bad checkpoints,
// VTK files that parse and carry the right counts, HDF5 frames that reopen.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "contact/law_registry.hpp"
#include "support/beds.hpp"
#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "io/contacts.hpp"
#include "io/hdf5_frames.hpp"
#include "io/vtk.hpp"
#include "sim/step.hpp"

namespace drumdem {
namespace {

namespace fs = std::filesystem;

// The dense periodic gas of tests/support/beds.hpp: it collides with itself
// and the floor within a few hundred steps.
using Scene = test::Bed;
Scene gas() { return test::periodic_gas(); }

fs::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() /
                     (std::string("drumdem_io_") + info->test_suite_name() + "_" + info->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void write_text(const fs::path& p, const std::string& s) {
  std::ofstream f(p, std::ios::binary);
  f << s;
}

template <class T>
bool same_bytes(const T& a, const T& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0);
}

// Every field that the next step reads, compared byte for byte.
void expect_identical(const State& a, const State& b) {
  const Particles &p = a.particles, &q = b.particles;
  for (auto f : {&Particles::x, &Particles::y, &Particles::z, &Particles::vx, &Particles::vy, &Particles::vz,
                 &Particles::wx, &Particles::wy, &Particles::wz, &Particles::fx, &Particles::fy, &Particles::fz,
                 &Particles::tx, &Particles::ty, &Particles::tz, &Particles::radius, &Particles::mass,
                 &Particles::inv_mass, &Particles::inv_inertia})
    ASSERT_TRUE(same_bytes(p.*f, q.*f));
  ASSERT_TRUE(same_bytes(p.material, q.material));
  ASSERT_TRUE(same_bytes(p.id, q.id));
  ASSERT_TRUE(same_bytes(a.pairs.start, b.pairs.start));
  ASSERT_TRUE(same_bytes(a.pairs.partner, b.pairs.partner));
  ASSERT_TRUE(same_bytes(a.pairs.contact, b.pairs.contact));
  ASSERT_TRUE(same_bytes(a.pairs.history, b.pairs.history));
  ASSERT_TRUE(same_bytes(a.pairs.reverse_start, b.pairs.reverse_start));
  ASSERT_TRUE(same_bytes(a.pairs.reverse_slot, b.pairs.reverse_slot));
  ASSERT_TRUE(same_bytes(a.pairs.x0, b.pairs.x0));
  ASSERT_TRUE(same_bytes(a.wall_history, b.wall_history));
  ASSERT_TRUE(same_bytes(a.drum_history, b.drum_history));
  ASSERT_EQ(a.drum_angle, b.drum_angle);
  ASSERT_EQ(std::memcmp(&a.time, &b.time, sizeof a.time), 0);
  ASSERT_EQ(a.step, b.step);
  ASSERT_EQ(a.pair_list_stale, b.pair_list_stale);
  ASSERT_EQ(a.pairs.builds, b.pairs.builds);
  ASSERT_EQ(state_hash(a), state_hash(b));
}

TEST(Checkpoint, RestoredCopyStepsInLockstepBitForBit) {
  const fs::path dir = scratch_dir();
  Scene a = gas();
  advance(a.model, a.state, 500);
  // The test means something only with live contact history.
  int sticking = 0, on_floor = 0;
  for (size_t sl = 0; sl < a.state.pairs.slots(); ++sl) sticking += a.state.pairs.history_of(sl).tangential[0] != 0.0;
  for (const ContactHistory& h : a.state.wall_history) on_floor += h.tangential[0] != 0.0;
  ASSERT_GT(sticking, 5);
  ASSERT_GT(on_floor, 0);

  const fs::path file = dir / "state.ckpt";
  write_checkpoint(file, a.state);
  EXPECT_FALSE(fs::exists(dir / "state.ckpt.tmp"));
  State b;
  read_checkpoint(file, b);
  expect_identical(a.state, b);

  const int64_t builds = a.state.pairs.builds;
  for (int chunk = 0; chunk < 10; ++chunk) {
    advance(a.model, a.state, 50);
    advance(a.model, b, 50);
    expect_identical(a.state, b);
    if (HasFatalFailure()) FAIL() << "diverged in chunk " << chunk;
  }
  EXPECT_GT(a.state.pairs.builds, builds) << "no pair-list rebuild after the restore";
  EXPECT_EQ(a.state.step, 1000);
}

// Rolling resistance's spring (ContactHistory::rolling) and a prism drum
// with lifters (six drum histories a particle) go through a checkpoint: the
// restored copy steps on in lockstep, bit for bit.
TEST(Checkpoint, RollingSpringAndShapedDrumStepInLockstep) {
  const fs::path dir = scratch_dir();
  Lifters lifters;
  lifters.count = 3;
  lifters.height = 0.004;
  lifters.width = 0.002;
  test::Bed a = test::shaped_drum_bed(7, lifters);
  for (PairParams& p : a.model.pair_params) {
    p.laws.rolling = law_id<EpsdRolling>;
    p.rolling_friction = 0.1;
    p.rolling_stiffness = 2.25;
    p.rolling_damping = 0.3;
  }
  advance(a.model, a.state, 3000);
  int springs = 0, wall_springs = 0;
  for (size_t sl = 0; sl < a.state.pairs.slots(); ++sl) {
    const ContactHistory& h = a.state.pairs.history_of(sl);
    springs += h.rolling[0] != 0.0 || h.rolling[2] != 0.0;
  }
  for (const ContactHistory& h : a.state.drum_history) wall_springs += h.rolling[2] != 0.0;
  ASSERT_GT(springs, 5);
  ASSERT_GT(wall_springs, 0);
  const fs::path file = dir / "rolling.ckpt";
  write_checkpoint(file, a.state);
  State b;
  read_checkpoint(file, b);
  expect_identical(a.state, b);
  for (int chunk = 0; chunk < 5; ++chunk) {
    advance(a.model, a.state, 200);
    advance(a.model, b, 200);
    expect_identical(a.state, b);
    if (HasFatalFailure()) FAIL() << "diverged in chunk " << chunk;
  }
}

TEST(Checkpoint, UnpreparedStateRoundTrips) {
  const fs::path file = scratch_dir() / "raw.ckpt";
  State a;
  a.particles.add({1, 2, 3}, {0, 0, 0}, {0, 0, 0}, 0.5, 1000, 0);
  write_checkpoint(file, a);
  State b;
  read_checkpoint(file, b);
  EXPECT_EQ(particle_hash(a.particles), particle_hash(b.particles));
  EXPECT_TRUE(b.pairs.start.empty());
  EXPECT_TRUE(b.pair_list_stale);
}

TEST(Checkpoint, DrumHistoryAndRunProgressRoundTrip) {
  const fs::path file = scratch_dir() / "drum.ckpt";
  Scene a = gas();
  advance(a.model, a.state, 50);
  State& s = a.state;
  const size_t n = s.particles.size();
  // Particles 7 and 9 near the drum (slots 0 and 1), the others away.
  s.drum_slot.assign(n, -1);
  s.drum_slot[7] = 0;
  s.drum_slot[9] = 1;
  s.drum_history.assign(6, ContactHistory{});
  s.drum_history[1].tangential[2] = 1.5e-3;
  s.drum_history[3].path = 2;
  s.drum_load.assign(2, DrumLoad{});  // one a slot
  s.drum_load[1].axial_torque = -2.5e-4;
  s.drum_angle = 12.345;
  s.progress.stage = 2;
  s.progress.stage_step = 777;
  s.progress.stage_start = 0.125;
  s.progress.frames = 31;
  s.progress.output_bytes[4] = 123456;
  write_checkpoint(file, s);
  State b;
  read_checkpoint(file, b);
  expect_identical(s, b);
  EXPECT_TRUE(same_bytes(s.drum_history, b.drum_history));
  EXPECT_TRUE(same_bytes(s.drum_slot, b.drum_slot));
  EXPECT_TRUE(same_bytes(s.drum_load, b.drum_load));
  EXPECT_EQ(b.drum_angle, s.drum_angle);
  EXPECT_EQ(std::memcmp(&b.progress, &s.progress, sizeof s.progress), 0);
}

TEST(Checkpoint, BadFilesThrowErrorNamingTheFile) {
  const fs::path dir = scratch_dir();
  Scene a = gas();
  advance(a.model, a.state, 100);
  const fs::path good = dir / "good.ckpt";
  write_checkpoint(good, a.state);
  const std::string bytes = read_text(good);

  State target = gas().state;
  const uint64_t before = state_hash(target);
  auto expect_error = [&](const fs::path& p, const std::string& words) {
    try {
      read_checkpoint(p, target);
      ADD_FAILURE() << "no error for " << p;
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(p.string()), std::string::npos) << what;
      EXPECT_NE(what.find(words), std::string::npos) << what;
    }
    EXPECT_EQ(state_hash(target), before) << "a failed read changed the state";
  };
  const fs::path cut = dir / "cut.ckpt";
  for (size_t n : {size_t(0), size_t(10), size_t(40), size_t(100), bytes.size() / 2, bytes.size() - 1}) {
    write_text(cut, bytes.substr(0, n));
    expect_error(cut, n < 19 ? "checkpoint" : "truncated");
  }
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  write_text(dir / "flipped.ckpt", flipped);
  expect_error(dir / "flipped.ckpt", "corrupt");
  std::string other = bytes;
  other[0] = 'X';
  write_text(dir / "other.ckpt", other);
  expect_error(dir / "other.ckpt", "not a drumdem checkpoint");
  std::string newer = bytes;
  newer[19] = 99;  // version field
  write_text(dir / "newer.ckpt", newer);
  expect_error(dir / "newer.ckpt", "version 99");
  expect_error(dir / "missing.ckpt", "cannot open");
}

TEST(Checkpoint, HashSeesEveryParticleArray) {
  Scene a = gas();
  const uint64_t h = particle_hash(a.state.particles);
  a.state.particles.inv_inertia[7] = std::nextafter(a.state.particles.inv_inertia[7], 1e300);
  EXPECT_NE(particle_hash(a.state.particles), h);
  EXPECT_EQ(fnv1a("a", 1), 0xaf63dc4c8601ec8cull);  // FNV-1a 64 test vector
}

// --- VTK -------------------------------------------------------------------

// Tags balance, in order; attribute values hold no '<' or '>'.
bool well_formed_xml(const std::string& s) {
  std::vector<std::string> open;
  size_t i = 0, elements = 0;
  while ((i = s.find('<', i)) != std::string::npos) {
    const size_t j = s.find('>', i);
    if (j == std::string::npos) return false;
    const std::string tag = s.substr(i + 1, j - i - 1);
    i = j + 1;
    if (tag.empty() || tag.find('<') != std::string::npos) return false;
    if (tag[0] == '?') continue;
    const std::string name = tag.substr(tag[0] == '/', tag.find_first_of(" \t\n/", 1) - (tag[0] == '/'));
    if (tag[0] == '/') {
      if (open.empty() || open.back() != name) return false;
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(name);
      ++elements;
    } else {
      ++elements;
    }
  }
  return open.empty() && elements > 0;
}

std::string attribute(const std::string& xml, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const size_t i = xml.find(key);
  if (i == std::string::npos) return "";
  const size_t b = i + key.size();
  return xml.substr(b, xml.find('"', b) - b);
}

// Text of the DataArray called `name`.
std::string array_text(const std::string& xml, const std::string& name) {
  const size_t i = xml.find("Name=\"" + name + "\"");
  if (i == std::string::npos) return "";
  const size_t b = xml.find('>', i) + 1;
  return xml.substr(b, xml.find('<', b) - b);
}

std::vector<unsigned char> base64_decode(const std::string& s) {
  std::vector<unsigned char> out;
  uint32_t acc = 0;
  int bits = 0;
  for (char c : s) {
    int v;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    else if (c >= '0' && c <= '9') v = c - '0' + 52;
    else if (c == '+') v = 62;
    else if (c == '/') v = 63;
    else continue;  // whitespace, padding
    acc = (acc << 6) | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>(acc >> bits));
    }
  }
  return out;
}

TEST(Vtk, ParticlesFileParsesWithCountsAndValues) {
  const fs::path dir = scratch_dir();
  Scene a = gas();
  advance(a.model, a.state, 200);
  const Particles& p = a.state.particles;

  write_particles_vtp(dir / "p.vtp", a.state);
  const std::string bin = read_text(dir / "p.vtp");
  ASSERT_TRUE(well_formed_xml(bin));
  EXPECT_EQ(attribute(bin, "NumberOfPoints"), std::to_string(p.size()));
  EXPECT_EQ(attribute(bin, "header_type"), "UInt64");
  // radius: UInt64 byte count, then the doubles.
  const std::vector<unsigned char> raw = base64_decode(array_text(bin, "radius"));
  ASSERT_EQ(raw.size(), 8 + 8 * p.size());
  uint64_t count;
  std::memcpy(&count, raw.data(), 8);
  EXPECT_EQ(count, 8 * p.size());
  EXPECT_EQ(std::memcmp(raw.data() + 8, p.radius.data(), 8 * p.size()), 0);
  for (const char* name : {"id", "material", "velocity", "angular_velocity", "speed"})
    EXPECT_FALSE(array_text(bin, name).empty()) << name;

  write_particles_vtp(dir / "p_ascii.vtp", a.state, VtkEncoding::ascii);
  const std::string text = read_text(dir / "p_ascii.vtp");
  ASSERT_TRUE(well_formed_xml(text));
  EXPECT_EQ(attribute(text, "NumberOfPoints"), std::to_string(p.size()));
  std::istringstream in(array_text(text, "radius"));
  std::vector<double> radius{std::istream_iterator<double>(in), std::istream_iterator<double>()};
  EXPECT_EQ(radius, p.radius);  // shortest round-trip decimal: exact
}

TEST(Vtk, ContactsFileHasOneLinePerContactInsideTheBox) {
  const fs::path dir = scratch_dir();
  Scene a = gas();
  advance(a.model, a.state, 500);
  size_t inside = 0;
  for (const PairContact& c : pair_contacts(a.model, a.state)) inside += !c.crosses_box;
  ASSERT_GT(inside, 0u);
  for (VtkEncoding e : {VtkEncoding::base64, VtkEncoding::ascii}) {
    write_contacts_vtp(dir / "c.vtp", a.model, a.state, e);
    const std::string xml = read_text(dir / "c.vtp");
    ASSERT_TRUE(well_formed_xml(xml));
    EXPECT_EQ(attribute(xml, "NumberOfPoints"), std::to_string(a.state.particles.size()));
    EXPECT_EQ(attribute(xml, "NumberOfLines"), std::to_string(inside));
    for (const char* name : {"normal_force", "tangential_force", "overlap", "connectivity"})
      EXPECT_NE(xml.find("Name=\"" + std::string(name) + "\""), std::string::npos) << name;
  }
}

// The drum file: the wall's polygon (a prism's corners) and each lifter's
// bar at both ends, at the state's drum angle, for ParaView.
TEST(Vtk, DrumFileHoldsThePrismAndItsLiftersAtTheDrumAngle) {
  const fs::path dir = scratch_dir();
  Model m;
  m.dimension = 3;
  Drum d;
  d.centre_x = 0.06;
  d.centre_y = 0.05;
  d.radius = 0.05;
  d.length = 0.02;
  d.facets = 5;
  d.lifters.count = 2;
  d.lifters.height = 0.01;
  d.lifters.width = 0.004;
  m.drum = d;
  State s;
  s.drum_angle = 0.7;
  s.time = 1.5;
  write_drum_vtp(dir / "d.vtp", m, s, VtkEncoding::ascii);
  const std::string xml = read_text(dir / "d.vtp");
  ASSERT_TRUE(well_formed_xml(xml));
  EXPECT_EQ(attribute(xml, "NumberOfLines"), "6");    // wall + 2 lifters, at each end
  EXPECT_EQ(attribute(xml, "NumberOfPoints"), "26");  // (5 + 2 x 4) x 2
  std::istringstream part(array_text(xml, "part"));
  std::vector<int> parts{std::istream_iterator<int>(part), std::istream_iterator<int>()};
  EXPECT_EQ(parts, (std::vector<int>{0, 1, 1, 0, 1, 1}));
  // Corner 0 (between facets 0 and 1) at R / cos(pi / 5) and drum angle + pi / 5; the far end at z = length.
  const size_t points = xml.find("<Points>");
  ASSERT_NE(points, std::string::npos);
  const size_t open = xml.find('>', xml.find("<DataArray", points)) + 1;
  std::istringstream in(xml.substr(open, xml.find("</DataArray>", open) - open));
  std::vector<double> xyz{std::istream_iterator<double>(in), std::istream_iterator<double>()};
  ASSERT_EQ(xyz.size(), 78u);
  const double pi = std::acos(-1.0), reach = d.radius / std::cos(pi / 5), a = 0.7 + pi / 5;
  EXPECT_NEAR(xyz[0], d.centre_x + reach * std::cos(a), 1e-12);
  EXPECT_NEAR(xyz[1], d.centre_y + reach * std::sin(a), 1e-12);
  EXPECT_EQ(xyz[2], 0.0);
  EXPECT_EQ(xyz[3 * 13 + 2], d.length);
  // Lifter 0's foot on the wall at the drum angle (offset 0, no lean).
  EXPECT_NEAR(xyz[3 * 5], d.centre_x + d.radius * std::cos(0.7) - 0.002 * std::sin(0.7), 1e-12);
  // A 2D model: one section, at z = 0; a cylinder: a 96-sided polygon.
  m.dimension = 2;
  m.drum->facets = 0;
  m.drum->lifters.count = 0;
  write_drum_vtp(dir / "d2.vtp", m, s, VtkEncoding::ascii);
  const std::string flat = read_text(dir / "d2.vtp");
  EXPECT_EQ(attribute(flat, "NumberOfLines"), "1");
  EXPECT_EQ(attribute(flat, "NumberOfPoints"), "96");
}

TEST(Vtk, PvdSeriesListsEveryFrameRelativeToItsDirectory) {
  const fs::path dir = scratch_dir();
  Scene a = gas();
  PvdSeries series(dir / "particles.pvd");
  for (int k = 0; k < 3; ++k) {
    const fs::path f = dir / ("p_" + std::to_string(k) + ".vtp");
    write_particles_vtp(f, a.state);
    series.add(a.state.time, f);
    const std::string xml = read_text(dir / "particles.pvd");
    ASSERT_TRUE(well_formed_xml(xml));
    EXPECT_NE(xml.find("file=\"p_" + std::to_string(k) + ".vtp\""), std::string::npos) << xml;
    advance(a.model, a.state, 10);
  }
  EXPECT_EQ(series.size(), 3u);
  EXPECT_FALSE(fs::exists(dir / "particles.pvd.tmp"));
}

// --- HDF5 ------------------------------------------------------------------

std::vector<hsize_t> dims(hid_t file, const std::string& path) {
  const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (d < 0) return {};
  const hid_t sp = H5Dget_space(d);
  std::vector<hsize_t> r(static_cast<size_t>(H5Sget_simple_extent_ndims(sp)));
  H5Sget_simple_extent_dims(sp, r.data(), nullptr);
  H5Sclose(sp);
  H5Dclose(d);
  return r;
}

template <class T>
T group_attribute(hid_t file, const std::string& group, const char* name, hid_t type) {
  T v{};
  const hid_t a = H5Aopen_by_name(file, group.c_str(), name, H5P_DEFAULT, H5P_DEFAULT);
  H5Aread(a, type, &v);
  H5Aclose(a);
  return v;
}

std::string units(hid_t file, const std::string& path) {
  const hid_t a = H5Aopen_by_name(file, path.c_str(), "units", H5P_DEFAULT, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  std::string s(H5Tget_size(t), '\0');
  H5Aread(a, t, s.data());
  H5Tclose(t);
  H5Aclose(a);
  return s.c_str();
}

hsize_t frame_count(hid_t file) {
  H5G_info_t info{};
  const hid_t g = H5Gopen2(file, "/frames", H5P_DEFAULT);
  H5Gget_info(g, &info);
  H5Gclose(g);
  return info.nlinks;
}

TEST(Hdf5, FramesReopenWithTheirSizesAndAttributes) {
  const fs::path file = scratch_dir() / "run.h5";
  Scene a = gas();
  struct Expect { double time; int64_t step; size_t pairs, walls; };
  std::vector<Expect> expect;
  std::vector<int32_t> last_pairs;
  {
    Hdf5FrameWriter w(file);
    for (int k = 0; k < 3; ++k) {
      w.write_frame(a.model, a.state);
      const auto pc = pair_contacts(a.model, a.state);
      expect.push_back({a.state.time, a.state.step, pc.size(), wall_contacts(a.model, a.state).size()});
      last_pairs.clear();
      for (const PairContact& c : pc) {
        last_pairs.push_back(a.state.particles.id[c.i]);
        last_pairs.push_back(a.state.particles.id[c.j]);
      }
      advance(a.model, a.state, 250);
    }
    EXPECT_EQ(w.frames(), 3);
  }
  ASSERT_GT(expect.back().pairs, 0u);
  ASSERT_GT(expect.back().walls, 0u);
  const size_t n = a.state.particles.size();

  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(frame_count(f), 3u);
  for (size_t k = 0; k < expect.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/frames/%06zu", k);
    const std::string g = name;
    EXPECT_EQ(group_attribute<double>(f, g, "time", H5T_NATIVE_DOUBLE), expect[k].time);
    EXPECT_EQ(group_attribute<int64_t>(f, g, "step", H5T_NATIVE_INT64), expect[k].step);
    EXPECT_EQ(dims(f, g + "/position"), (std::vector<hsize_t>{n, 3}));
    EXPECT_EQ(dims(f, g + "/velocity"), (std::vector<hsize_t>{n, 3}));
    EXPECT_EQ(dims(f, g + "/angular_velocity"), (std::vector<hsize_t>{n, 3}));
    EXPECT_EQ(dims(f, g + "/radius"), (std::vector<hsize_t>{n}));
    EXPECT_EQ(dims(f, g + "/id"), (std::vector<hsize_t>{n}));
    const hsize_t m = expect[k].pairs, w = expect[k].walls;
    EXPECT_EQ(dims(f, g + "/contacts/pairs"), (std::vector<hsize_t>{m, 2}));
    EXPECT_EQ(dims(f, g + "/contacts/normal_force"), (std::vector<hsize_t>{m}));
    EXPECT_EQ(dims(f, g + "/contacts/tangential_force"), (std::vector<hsize_t>{m, 3}));
    EXPECT_EQ(dims(f, g + "/contacts/overlap"), (std::vector<hsize_t>{m}));
    EXPECT_EQ(dims(f, g + "/wall_contacts/particle"), (std::vector<hsize_t>{w}));
    EXPECT_EQ(dims(f, g + "/wall_contacts/tangential_force"), (std::vector<hsize_t>{w, 3}));
    EXPECT_EQ(units(f, g + "/position"), "m");
    EXPECT_EQ(units(f, g + "/velocity"), "m/s");
    EXPECT_EQ(units(f, g + "/contacts/normal_force"), "N");
  }
  std::vector<int32_t> pairs(last_pairs.size());
  const hid_t d = H5Dopen2(f, "/frames/000002/contacts/pairs", H5P_DEFAULT);
  H5Dread(d, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, pairs.data());
  H5Dclose(d);
  EXPECT_EQ(pairs, last_pairs);
  H5Fclose(f);

  {  // A restarted run appends to the same file.
    Hdf5FrameWriter w(file, true);
    EXPECT_EQ(w.frames(), 3);
    w.write_frame(a.model, a.state);
  }
  const hid_t g = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_EQ(frame_count(g), 4u);
  EXPECT_EQ(dims(g, "/frames/000003/position"), (std::vector<hsize_t>{n, 3}));
  H5Fclose(g);

  {  // Resuming from a checkpoint taken after frame 1 drops frames 2 and 3, then goes on.
    Hdf5FrameWriter w(file, true);
    w.truncate(2);
    EXPECT_EQ(w.frames(), 2);
    w.write_frame(a.model, a.state);
  }
  const hid_t h = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_EQ(frame_count(h), 3u);
  EXPECT_EQ(group_attribute<int64_t>(h, "/frames/000002", "step", H5T_NATIVE_INT64), a.state.step);
  H5Fclose(h);
}

// A run killed while HDF5 flushed a frame can leave the frame's link on
// disk without its object header, which no H5Ldelete gets past. Resuming
// from a checkpoint before that frame must still drop it and go on: the
// file is rebuilt from what the checkpoint covers.
TEST(Hdf5, ResumeDropsAFrameWhoseHeaderNeverReachedTheDisk) {
  const fs::path file = scratch_dir() / "broken.h5";
  Scene a = gas();
  {
    Hdf5FrameWriter w(file);
    for (int k = 0; k < 4; ++k) {
      w.write_frame(a.model, a.state);
      advance(a.model, a.state, 100);
    }
  }
  haddr_t header = HADDR_UNDEF;
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    H5O_info_t info{};
    ASSERT_GE(H5Oget_info_by_name2(f, "/frames/000003", &info, H5O_INFO_BASIC, H5P_DEFAULT), 0);
    header = info.addr;
    H5Fclose(f);
  }
  {  // Frame 3's object header as if never written.
    std::fstream bytes(file, std::ios::in | std::ios::out | std::ios::binary);
    bytes.seekp(static_cast<std::streamoff>(header));
    const char zeros[64] = {};
    bytes.write(zeros, sizeof zeros);
  }
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // the broken frame's failures stay quiet
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    EXPECT_LT(H5Ldelete(f, "/frames/000003", H5P_DEFAULT), 0) << "the damage did not reproduce the stuck link";
    H5Fclose(f);
  }
  {
    Hdf5FrameWriter w(file, true);
    EXPECT_EQ(w.truncate(3), 3);  // frames 0-2 kept
    EXPECT_EQ(w.frames(), 3);
    w.write_frame(a.model, a.state);
  }
  EXPECT_FALSE(fs::exists(file.string() + ".rebuild"));
  const hid_t h = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(h, 0);
  EXPECT_EQ(frame_count(h), 4u);
  const hsize_t n = a.state.particles.size();
  for (const char* g : {"/frames/000000", "/frames/000001", "/frames/000002", "/frames/000003"})
    EXPECT_EQ(dims(h, std::string(g) + "/position"), (std::vector<hsize_t>{n, 3})) << g;
  EXPECT_EQ(group_attribute<int64_t>(h, "/frames/000001", "step", H5T_NATIVE_INT64), 100);
  EXPECT_EQ(group_attribute<int64_t>(h, "/frames/000003", "step", H5T_NATIVE_INT64), a.state.step);
  EXPECT_EQ(group_attribute<int64_t>(h, "/", "version", H5T_NATIVE_INT64), hdf5_frames_version);
  EXPECT_GT(H5Lexists(h, "model", H5P_DEFAULT), 0);
  EXPECT_GT(H5Lexists(h, "run", H5P_DEFAULT), 0);
  H5Fclose(h);
}

TEST(Hdf5, UnwritableFileThrowsErrorNamingIt) {
  const fs::path file = scratch_dir() / "no_such_dir" / "run.h5";
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // keep the expected failure quiet
  try {
    Hdf5FrameWriter w(file);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace drumdem
