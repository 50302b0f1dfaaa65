#include "io/hdf5_frames.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstdlib>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.hpp"
#include "core/kill_point.hpp"
#include "granulation/granulation.hpp"
#include "granulation/granules.hpp"
#include "io/atomic_file.hpp"
#include "boundary/drum.hpp"
#include "io/run_directory.hpp"

namespace drumdem {
namespace {

static_assert(std::is_same_v<hid_t, int64_t>, "Hdf5FrameWriter stores hid_t as int64_t");

// Closes an HDF5 handle at scope exit.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() { if (id >= 0) close(id); }
};

// Creates groups, datasets and attributes; every failure throws Error naming the file.
class Out {
 public:
  explicit Out(const std::filesystem::path& file) : file_(file) {}

  // HDF5's own error stack is silenced (Hdf5FrameWriter's constructor): the
  // message is ours, with the system's reason where there is one.
  hid_t check(hid_t id, const char* what) const {
    if (id < 0)
      throw Error(fmt::format("{}: HDF5: cannot {}{}", file_.string(), what,
                              errno != 0 ? fmt::format(": {}", io_failure_reason(errno)) : ""));
    return id;
  }

  void string_attribute(hid_t obj, const char* name, const std::string& value) const {
    Handle type{check(H5Tcopy(H5T_C_S1), "copy a string type"), H5Tclose};
    H5Tset_size(type.id, value.size() + 1);
    H5Tset_strpad(type.id, H5T_STR_NULLTERM);
    Handle space{check(H5Screate(H5S_SCALAR), "create a dataspace"), H5Sclose};
    Handle a{check(H5Acreate2(obj, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), "create an attribute"),
             H5Aclose};
    if (H5Awrite(a.id, type.id, value.c_str()) < 0) check(-1, "write an attribute");
  }

  template <class T>
  void scalar_attribute(hid_t obj, const char* name, T value) const {
    const hid_t type = std::is_same_v<T, double> ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;
    Handle space{check(H5Screate(H5S_SCALAR), "create a dataspace"), H5Sclose};
    Handle a{check(H5Acreate2(obj, name, type, space.id, H5P_DEFAULT, H5P_DEFAULT), "create an attribute"),
             H5Aclose};
    if (H5Awrite(a.id, type, &value) < 0) check(-1, "write an attribute");
  }

  // A 1-D attribute of doubles or int64s.
  template <class T>
  void array_attribute(hid_t obj, const char* name, const std::vector<T>& v) const {
    const hid_t type = std::is_same_v<T, double> ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;
    const hsize_t dims[1] = {v.size()};
    Handle space{check(v.empty() ? H5Screate(H5S_NULL) : H5Screate_simple(1, dims, nullptr), "create a dataspace"),
                 H5Sclose};
    Handle a{check(H5Acreate2(obj, name, type, space.id, H5P_DEFAULT, H5P_DEFAULT), "create an attribute"),
             H5Aclose};
    if (!v.empty() && H5Awrite(a.id, type, v.data()) < 0) check(-1, "write an attribute");
  }

  // Dataset `name` in group g: rows x columns (columns 1: a vector of length rows).
  template <class T>
  void dataset(hid_t g, const char* name, const std::vector<T>& v, size_t columns, const char* units) const {
    const hid_t file_type = std::is_same_v<T, double> ? H5T_IEEE_F64LE : H5T_STD_I32LE;
    const hid_t mem_type = std::is_same_v<T, double> ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT32;
    const hsize_t dims[2] = {v.size() / columns, columns};
    Handle space{check(H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr), "create a dataspace"), H5Sclose};
    Handle d{check(H5Dcreate2(g, name, file_type, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   fmt::format("create dataset {}", name).c_str()),
             H5Dclose};
    if (!v.empty() && H5Dwrite(d.id, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      check(-1, fmt::format("write dataset {}", name).c_str());
    string_attribute(d.id, "units", units);
  }

  hid_t group(hid_t parent, const std::string& name) const {
    return check(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 fmt::format("create group {}", name).c_str());
  }

 private:
  const std::filesystem::path& file_;
};

std::vector<double> rows3(const std::vector<double>& a, const std::vector<double>& b,
                          const std::vector<double>& c) {
  std::vector<double> r(3 * a.size());
  for (size_t i = 0; i < a.size(); ++i) { r[3 * i] = a[i]; r[3 * i + 1] = b[i]; r[3 * i + 2] = c[i]; }
  return r;
}

void push3(std::vector<double>& v, Vec3 a) {
  v.push_back(a.x); v.push_back(a.y); v.push_back(a.z);
}

// The root's attributes: what marks a drumdem frames file and its format.
void write_root(const Out& f, hid_t file) {
  f.string_attribute(file, "format", "drumdem-frames");
  f.scalar_attribute<int64_t>(file, "version", hdf5_frames_version);
}

}  // namespace

Hdf5FrameWriter::Hdf5FrameWriter(std::filesystem::path path, bool append) : path_(std::move(path)) {
  H5dont_atexit();  // see the destructor (a no-op once the library has started)
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become one-line Errors, not HDF5's stack dump
  errno = 0;
  const Out f(path_);
  if (append && std::filesystem::exists(path_)) {
    file_ = f.check(H5Fopen(path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), "open the file for appending");
    group_ = H5Gopen2(file_, "/frames", H5P_DEFAULT);
    H5G_info_t info;
    if (group_ < 0 || H5Gget_info(group_, &info) < 0) {
      H5Fclose(file_);
      throw Error(fmt::format("{}: not a drumdem frames file (no /frames group)", path_.string()));
    }
    frames_ = static_cast<int64_t>(info.nlinks);
    int64_t version = 0;
    if (H5Aexists(file_, "version") > 0) {
      const hid_t a = H5Aopen(file_, "version", H5P_DEFAULT);
      if (a >= 0 && H5Aread(a, H5T_NATIVE_INT64, &version) < 0) version = 0;
      if (a >= 0) H5Aclose(a);
    }
    if (version != hdf5_frames_version) {
      H5Gclose(group_);
      H5Fclose(file_);
      group_ = file_ = -1;
      throw Error(fmt::format("{}: frames format version {}, this drumdem writes version {}; start the run afresh",
                              path_.string(), version, hdf5_frames_version));
    }
    have_model_ = H5Lexists(file_, "model", H5P_DEFAULT) > 0;
    return;
  }
  file_ = f.check(H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), "create the file");
  try {
    write_root(f, file_);
    group_ = f.group(file_, "frames");
    // On disk at once: a run killed inside its first frame leaves a file
    // that opens, with no frames, not one whose root was never written.
    if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) f.check(-1, "flush");
  } catch (...) {
    H5Fclose(file_);
    throw;
  }
}

// After a failed write (ENOSPC) closing the file makes HDF5 flush its
// metadata cache again, and HDF5 1.10 can crash doing so; the handles are left
// to the process's end instead, and HDF5's own exit-time cleanup (which would
// close them) is off (H5dont_atexit in the constructor). The frames flushed
// before the failure stay readable.
Hdf5FrameWriter::~Hdf5FrameWriter() {
  if (failed_) return;
  if (group_ >= 0) H5Gclose(group_);
  if (file_ >= 0) H5Fclose(file_);
}

namespace {

// /model: what an analysis needs of the model besides the frames.
void write_model(const Out& f, hid_t file, const Model& m, const std::string& run_id) {
  {
    Handle r{f.group(file, "run"), H5Gclose};
    f.string_attribute(r.id, "run_id", run_id);
  }
  Handle g{f.group(file, "model"), H5Gclose};
  f.scalar_attribute<int64_t>(g.id, "dimension", m.dimension);
  f.array_attribute<double>(g.id, "gravity", {m.gravity.x, m.gravity.y, m.gravity.z});
  std::vector<double> density;
  for (const Material& mat : m.materials) density.push_back(mat.density);
  f.array_attribute(g.id, "material_density", density);
  f.array_attribute<int64_t>(g.id, "periodic", {m.domain.periodic[0], m.domain.periodic[1], m.domain.periodic[2]});
  f.array_attribute<double>(g.id, "domain_lower", {m.domain.lower.x, m.domain.lower.y, m.domain.lower.z});
  f.array_attribute<double>(g.id, "domain_upper", {m.domain.upper.x, m.domain.upper.y, m.domain.upper.z});
  f.scalar_attribute<int64_t>(g.id, "plane_walls", static_cast<int64_t>(m.walls.size()));
  std::vector<double> point, normal, velocity;
  for (const PlaneWall& w : m.walls) {
    push3(point, w.point);
    push3(normal, w.normal);
    push3(velocity, w.velocity);
  }
  f.dataset(g.id, "wall_point", point, 3, "m");
  f.dataset(g.id, "wall_normal", normal, 3, "1");
  f.dataset(g.id, "wall_velocity", velocity, 3, "m/s");
  if (m.drum) {
    const Drum& d = *m.drum;
    f.array_attribute<double>(g.id, "drum_centre", {d.centre_x, d.centre_y});
    f.scalar_attribute(g.id, "drum_radius", d.radius);
    f.scalar_attribute(g.id, "drum_z_min", d.z_min);
    f.scalar_attribute(g.id, "drum_length", d.length);
    f.scalar_attribute<int64_t>(g.id, "drum_caps", drum_has_caps(m, d) ? 1 : 0);
    std::vector<double> friction;
    for (size_t k = 0; k < m.materials.size(); ++k)
      friction.push_back(m.pair_params.empty() ? 0.0 : m.pair(static_cast<int>(k), d.material).friction);
    f.array_attribute(g.id, "drum_wall_friction", friction);
  }
}

// /run's run_id ("" if absent).
std::string model_run_id(hid_t file) {
  if (H5Lexists(file, "run", H5P_DEFAULT) <= 0) return "";
  Handle g{H5Gopen2(file, "run", H5P_DEFAULT), H5Gclose};
  if (g.id < 0 || H5Aexists(g.id, "run_id") <= 0) return "";
  Handle a{H5Aopen(g.id, "run_id", H5P_DEFAULT), H5Aclose};
  Handle type{a.id >= 0 ? H5Aget_type(a.id) : -1, H5Tclose};
  if (type.id < 0 || H5Tis_variable_str(type.id) > 0) return "";
  std::string v(H5Tget_size(type.id), '\0');
  if (H5Aread(a.id, type.id, v.data()) < 0) return "";
  v.resize(std::strlen(v.c_str()));
  return v;
}

}  // namespace

void Hdf5FrameWriter::write_frame(const Model& model, const State& s, const ContactForces& contacts,
                                  const std::string& stage_name) {
  if (failed_) throw Error(fmt::format("{}: HDF5: an earlier write failed", path_.string()));
  try {
    write_frame_unchecked(model, s, contacts, stage_name);
  } catch (...) {
    failed_ = true;
    throw;
  }
}

namespace {
// Wet surface energy, granules and bonds of a granulation run (granulation/).
void write_granulation(const Out& f, hid_t frame, const Model& model, const State& s) {
  const Particles& p = s.particles;
  f.dataset(frame, "wet_surface_energy", p.wet_surface_energy, 1, "J/m^2");
  const std::vector<Granule> granules = find_granules(model, s);
  std::vector<int32_t> of(p.size(), -1), size, members, first;
  std::vector<double> mass, diameter, centroid;
  for (size_t k = 0; k < granules.size(); ++k) {
    const Granule& gr = granules[k];
    first.push_back(static_cast<int32_t>(members.size()));
    for (int32_t i : gr.members) {
      of[i] = static_cast<int32_t>(k);
      members.push_back(p.id[i]);
    }
    size.push_back(static_cast<int32_t>(gr.size()));
    mass.push_back(gr.mass);
    diameter.push_back(gr.diameter);
    push3(centroid, gr.centroid);
  }
  first.push_back(static_cast<int32_t>(members.size()));
  f.dataset(frame, "granule", of, 1, "1");
  Handle gg{f.group(frame, "granules"), H5Gclose};
  f.dataset(gg.id, "size", size, 1, "1");
  f.dataset(gg.id, "mass", mass, 1, "kg");
  f.dataset(gg.id, "diameter", diameter, 1, "m");
  f.dataset(gg.id, "centroid", centroid, 3, "m");
  f.dataset(gg.id, "members", members, 1, "1");
  f.dataset(gg.id, "member_start", first, 1, "1");
  std::vector<int32_t> pairs;
  std::vector<double> energy, age;
  for (const Bond& b : s.bonds) {
    pairs.push_back(p.id[b.i]);
    pairs.push_back(p.id[b.j]);
    energy.push_back(b.energy);
    age.push_back(b.age);
  }
  Handle bg{f.group(frame, "bonds"), H5Gclose};
  f.dataset(bg.id, "pairs", pairs, 2, "1");
  f.dataset(bg.id, "energy", energy, 1, "J/m^2");
  f.dataset(bg.id, "age", age, 1, "s");
}
}  // namespace

void Hdf5FrameWriter::write_frame_unchecked(const Model& model, const State& s, const ContactForces& contacts,
                                            const std::string& stage_name) {
  errno = 0;
  const Out f(path_);
  const Particles& p = s.particles;
  if (!have_model_) {
    const std::string run_id = run_id_hex(s.run);
    if (H5Lexists(file_, "model", H5P_DEFAULT) <= 0) {
      write_model(f, file_, model, run_id);
    } else {  // appending: the frames must be this run's
      const std::string theirs = model_run_id(file_);
      if (theirs != run_id)
        throw Error(fmt::format("{}: the frames are of run {}, not of this run ({}); start the run afresh",
                                path_.string(), theirs.empty() ? "unknown" : theirs, run_id));
    }
    have_model_ = true;
  }
  {
    Handle g{f.group(group_, fmt::format("{:06d}", frames_)), H5Gclose};
    f.scalar_attribute(g.id, "time", s.time);
    f.scalar_attribute<int64_t>(g.id, "step", s.step);
    f.scalar_attribute<int64_t>(g.id, "stage", s.progress.stage);
    f.string_attribute(g.id, "stage_name", stage_name);
    f.scalar_attribute(g.id, "drum_angle", s.drum_angle);
    f.scalar_attribute(g.id, "drum_speed", model.drum ? drum_speed_at(model, *model.drum, s.time) : 0.0);
    f.dataset(g.id, "position", rows3(p.x, p.y, p.z), 3, "m");
    f.dataset(g.id, "velocity", rows3(p.vx, p.vy, p.vz), 3, "m/s");
    f.dataset(g.id, "angular_velocity", rows3(p.wx, p.wy, p.wz), 3, "rad/s");
    f.dataset(g.id, "radius", p.radius, 1, "m");
    f.dataset(g.id, "id", p.id, 1, "1");
    f.dataset(g.id, "material", p.material, 1, "1");
    if (model.drum && model.drum->wall_layer.size() > 0) f.dataset(g.id, "wall_layer", wall_layer_flags(p), 1, "1");
    if (granulating(model, s)) write_granulation(f, g.id, model, s);

    std::vector<int32_t> pairs;
    std::vector<double> normal, tangential, overlap, point;
    for (const PairContact& c : contacts.pairs) {
      pairs.push_back(p.id[c.i]);
      pairs.push_back(p.id[c.j]);
      normal.push_back(c.normal_force);
      push3(tangential, c.tangential);
      overlap.push_back(c.overlap);
    }
    kill_point("hdf5");  // a test's kill inside a frame: particles written, contacts not, nothing flushed
    Handle cg{f.group(g.id, "contacts"), H5Gclose};
    f.dataset(cg.id, "pairs", pairs, 2, "1");
    f.dataset(cg.id, "normal_force", normal, 1, "N");
    f.dataset(cg.id, "tangential_force", tangential, 3, "N");
    f.dataset(cg.id, "overlap", overlap, 1, "m");

    std::vector<int32_t> particle, wall;
    normal.clear(); tangential.clear(); overlap.clear();
    for (const WallContact& c : contacts.walls) {
      particle.push_back(p.id[c.particle]);
      wall.push_back(c.wall);
      normal.push_back(c.normal_force);
      push3(tangential, c.tangential);
      overlap.push_back(c.overlap);
      push3(point, c.point);
    }
    Handle wg{f.group(g.id, "wall_contacts"), H5Gclose};
    f.dataset(wg.id, "particle", particle, 1, "1");
    f.dataset(wg.id, "wall", wall, 1, "1");
    f.dataset(wg.id, "normal_force", normal, 1, "N");
    f.dataset(wg.id, "tangential_force", tangential, 3, "N");
    f.dataset(wg.id, "overlap", overlap, 1, "m");
    f.dataset(wg.id, "point", point, 3, "m");
  }
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) f.check(-1, "flush");
  ++frames_;
}

namespace {
herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}

// Whether a frame named `name` comes before frame `frames` (a name that is
// not a number is kept).
bool before(const std::string& name, int64_t frames) {
  char* end = nullptr;
  const long long k = std::strtoll(name.c_str(), &end, 10);
  return *end != '\0' || k < frames;
}

// The names of a group's links.
std::vector<std::string> link_names(const Out& f, hid_t group, const char* what) {
  std::vector<std::string> names;
  if (H5Literate(group, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, collect_name, &names) < 0) f.check(-1, what);
  return names;
}
}  // namespace

int64_t Hdf5FrameWriter::truncate(int64_t frames) {
  const Out f(path_);
  int64_t kept = 0;
  for (const std::string& name : link_names(f, group_, "list the frames")) {
    if (before(name, frames)) {
      ++kept;
      continue;
    }
    // A frame being written when the run stopped can have its link on disk
    // and not its object header, which unlinking must update: HDF5 cannot
    // delete it, and the file is rebuilt without it.
    if (H5Ldelete(group_, name.c_str(), H5P_DEFAULT) < 0) return rebuild(frames);
  }
  frames_ = std::max<int64_t>(frames, 0);  // numbered as frames.csv, even if earlier frames are missing
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) f.check(-1, "flush");
  return kept;
}

int64_t Hdf5FrameWriter::rebuild(int64_t frames) {
  const Out f(path_);
  const std::filesystem::path tmp = path_.string() + ".rebuild";
  Handle out{f.check(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                     fmt::format("create {} to rebuild the file in", tmp.string()).c_str()),
             H5Fclose};
  write_root(f, out.id);
  // /run and /model, as written with the first frame; if they do not copy
  // whole, the next frame writes them again.
  bool model = H5Lexists(file_, "model", H5P_DEFAULT) > 0 && H5Lexists(file_, "run", H5P_DEFAULT) > 0;
  for (const char* name : {"run", "model"})
    model = model && H5Ocopy(file_, name, out.id, name, H5P_DEFAULT, H5P_DEFAULT) >= 0;
  if (!model) {
    for (const char* name : {"run", "model"})
      if (H5Lexists(out.id, name, H5P_DEFAULT) > 0) H5Ldelete(out.id, name, H5P_DEFAULT);
  }
  int64_t kept = 0;
  {
    Handle g{f.group(out.id, "frames"), H5Gclose};
    for (const std::string& name : link_names(f, group_, "list the frames"))
      if (before(name, frames) && H5Ocopy(group_, name.c_str(), g.id, name.c_str(), H5P_DEFAULT, H5P_DEFAULT) >= 0)
        ++kept;  // a frame that does not copy whole is left out, and counted missing
  }
  if (H5Fflush(out.id, H5F_SCOPE_GLOBAL) < 0) f.check(-1, "flush the rebuilt file");
  H5Fclose(out.id);
  out.id = -1;
  // Atomically: a stop before the rename leaves the old file, rebuilt again
  // on the next resume. The old handles close after it, onto the file
  // replaced, so nothing HDF5 still holds for it can touch the new one.
  replace_file_atomic(tmp, path_);
  H5Gclose(group_);
  H5Fclose(file_);
  group_ = file_ = -1;
  file_ = f.check(H5Fopen(path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), "open the rebuilt file");
  group_ = f.check(H5Gopen2(file_, "/frames", H5P_DEFAULT), "open the rebuilt file's frames");
  have_model_ = model;
  frames_ = std::max<int64_t>(frames, 0);
  return kept;
}

}  // namespace drumdem
