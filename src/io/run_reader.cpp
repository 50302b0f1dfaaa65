#include "io/run_reader.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <numbers>
#include <sstream>
#include <type_traits>
#include <unordered_map>

#include "core/error.hpp"
#include "io/hdf5_frames.hpp"
#include "io/run_directory.hpp"

namespace drumdem {
namespace fs = std::filesystem;

namespace {

// Closes an HDF5 handle at scope exit.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  Handle(hid_t handle, herr_t (*closer)(hid_t)) : id(handle), close(closer) {}
  ~Handle() { if (id >= 0) close(id); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
};

// Reads groups, attributes and datasets; every failure throws Error naming
// the file and where in it.
class In {
 public:
  In(const fs::path& file, std::string where) : file_(file), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(fmt::format("{}: {}{}", file_.string(), where_, what));
  }
  hid_t check(hid_t id, const std::string& what) const {
    if (id < 0) fail(fmt::format("HDF5: cannot {}", what));
    return id;
  }
  bool has(hid_t parent, const char* name) const { return H5Lexists(parent, name, H5P_DEFAULT) > 0; }
  bool has_attribute(hid_t obj, const char* name) const { return H5Aexists(obj, name) > 0; }

  hid_t open_group(hid_t parent, const char* name) const {
    if (!has(parent, name)) fail(fmt::format("no group {}", name));
    return check(H5Gopen2(parent, name, H5P_DEFAULT), fmt::format("open group {}", name));
  }

  template <class T>
  T scalar_attribute(hid_t obj, const char* name) const {
    const std::vector<T> v = array_attribute<T>(obj, name);
    if (v.size() != 1) fail(fmt::format("attribute {} is not one value", name));
    return v[0];
  }

  template <class T>
  std::vector<T> array_attribute(hid_t obj, const char* name) const {
    if (!has_attribute(obj, name)) fail(fmt::format("no attribute {}", name));
    Handle a{check(H5Aopen(obj, name, H5P_DEFAULT), fmt::format("open attribute {}", name)), H5Aclose};
    Handle space{check(H5Aget_space(a.id), "get a dataspace"), H5Sclose};
    const hssize_t n = H5Sget_simple_extent_npoints(space.id);
    std::vector<T> v(n > 0 ? static_cast<size_t>(n) : 0);
    const hid_t type = std::is_same_v<T, double> ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;
    if (!v.empty() && H5Aread(a.id, type, v.data()) < 0) fail(fmt::format("cannot read attribute {}", name));
    return v;
  }

  std::string string_attribute(hid_t obj, const char* name) const {
    if (!has_attribute(obj, name)) fail(fmt::format("no attribute {}", name));
    Handle a{check(H5Aopen(obj, name, H5P_DEFAULT), fmt::format("open attribute {}", name)), H5Aclose};
    Handle type{check(H5Aget_type(a.id), "get a type"), H5Tclose};
    if (H5Tget_class(type.id) != H5T_STRING) fail(fmt::format("attribute {} is not a string", name));
    if (H5Tis_variable_str(type.id) > 0) {  // as h5py writes them
      Handle mem{check(H5Tcopy(H5T_C_S1), "copy a string type"), H5Tclose};
      H5Tset_size(mem.id, H5T_VARIABLE);
      H5Tset_cset(mem.id, H5Tget_cset(type.id));
      char* text = nullptr;
      if (H5Aread(a.id, mem.id, &text) < 0) fail(fmt::format("cannot read attribute {}", name));
      std::string s = text ? text : "";
      H5free_memory(text);
      return s;
    }
    std::string s(H5Tget_size(type.id), '\0');
    if (!s.empty() && H5Aread(a.id, type.id, s.data()) < 0) fail(fmt::format("cannot read attribute {}", name));
    s.resize(std::strlen(s.c_str()));
    return s;
  }

  // Dataset `name` of rows x columns (1-D when columns == 1); rows returned.
  template <class T>
  size_t dataset(hid_t g, const char* name, size_t columns, std::vector<T>& out) const {
    if (!has(g, name)) fail(fmt::format("no dataset {}", name));
    Handle d{check(H5Dopen2(g, name, H5P_DEFAULT), fmt::format("open dataset {}", name)), H5Dclose};
    Handle space{check(H5Dget_space(d.id), "get a dataspace"), H5Sclose};
    const int rank = H5Sget_simple_extent_ndims(space.id);
    hsize_t dims[2] = {0, 1};
    if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.id, dims, nullptr) < 0 ||
        (rank == 2 ? dims[1] : 1) != columns)
      fail(fmt::format("dataset {} is not {} column(s) wide", name, columns));
    out.resize(dims[0] * columns);
    const hid_t mem = std::is_same_v<T, double> ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT32;
    if (!out.empty() && H5Dread(d.id, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
      fail(fmt::format("cannot read dataset {}", name));
    return dims[0];
  }

 private:
  const fs::path& file_;
  std::string where_;
};

Vec3 vec3(const std::vector<double>& v, size_t k = 0) { return {v[3 * k], v[3 * k + 1], v[3 * k + 2]}; }

void split3(const std::vector<double>& v, std::vector<double>& a, std::vector<double>& b, std::vector<double>& c) {
  const size_t n = v.size() / 3;
  a.resize(n); b.resize(n); c.resize(n);
  for (size_t i = 0; i < n; ++i) { a[i] = v[3 * i]; b[i] = v[3 * i + 1]; c[i] = v[3 * i + 2]; }
}

FrameModel read_model(const In& in, hid_t file) {
  FrameModel m;
  if (in.has(file, "run")) {
    Handle r{in.open_group(file, "run"), H5Gclose};
    if (in.has_attribute(r.id, "run_id")) m.run_id = in.string_attribute(r.id, "run_id");
  }
  Handle g{in.open_group(file, "model"), H5Gclose};
  m.dimension = static_cast<int>(in.scalar_attribute<int64_t>(g.id, "dimension"));
  const auto gravity = in.array_attribute<double>(g.id, "gravity");
  const auto periodic = in.array_attribute<int64_t>(g.id, "periodic");
  const auto lower = in.array_attribute<double>(g.id, "domain_lower");
  const auto upper = in.array_attribute<double>(g.id, "domain_upper");
  if (gravity.size() != 3 || periodic.size() != 3 || lower.size() != 3 || upper.size() != 3)
    in.fail("/model: gravity, periodic, domain_lower and domain_upper need 3 values each");
  m.gravity = vec3(gravity);
  m.domain_lower = vec3(lower);
  m.domain_upper = vec3(upper);
  for (int k = 0; k < 3; ++k) m.periodic[k] = periodic[k] != 0;
  m.material_density = in.array_attribute<double>(g.id, "material_density");
  const int64_t walls = in.scalar_attribute<int64_t>(g.id, "plane_walls");
  std::vector<double> point, normal, velocity;
  if (in.dataset(g.id, "wall_point", 3, point) != size_t(walls) ||
      in.dataset(g.id, "wall_normal", 3, normal) != size_t(walls) ||
      in.dataset(g.id, "wall_velocity", 3, velocity) != size_t(walls))
    in.fail("/model: the wall datasets do not have plane_walls rows");
  for (int64_t w = 0; w < walls; ++w) m.walls.push_back({vec3(point, w), vec3(normal, w), vec3(velocity, w)});
  if (in.has_attribute(g.id, "drum_radius")) {
    FrameModel::Drum d;
    const auto centre = in.array_attribute<double>(g.id, "drum_centre");
    if (centre.size() != 2) in.fail("/model: drum_centre needs 2 values");
    d.centre_x = centre[0];
    d.centre_y = centre[1];
    d.radius = in.scalar_attribute<double>(g.id, "drum_radius");
    d.z_min = in.scalar_attribute<double>(g.id, "drum_z_min");
    d.length = in.scalar_attribute<double>(g.id, "drum_length");
    d.caps = in.scalar_attribute<int64_t>(g.id, "drum_caps") != 0;
    m.drum = d;
    m.drum_wall_friction = in.array_attribute<double>(g.id, "drum_wall_friction");
  }
  return m;
}

}  // namespace

std::vector<FrameIndexRow> read_frame_index(const fs::path& file) {
  std::vector<FrameIndexRow> rows;
  std::ifstream in(file);
  if (!in) return rows;
  std::string line;
  if (!std::getline(in, line)) return rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string cell[6];
    int k = 0;
    while (k < 6 && std::getline(ss, cell[k], ',')) ++k;
    FrameIndexRow r;
    try {
      if (k < 4) throw std::invalid_argument("short");
      size_t used = 0;
      r.frame = std::stoll(cell[0], &used);
      r.time = std::stod(cell[1]);
      r.step = std::stoll(cell[2]);
      r.stage = std::stoi(cell[3]);
    } catch (const std::exception&) {
      throw Error(fmt::format("{}:{}: not a frame row (frame,time_s,step,stage,particles_file,contacts_file): '{}'",
                              file.string(), number, line));
    }
    r.particles_file = cell[4];
    r.contacts_file = cell[5];
    rows.push_back(std::move(r));
  }
  return rows;
}

int64_t frames_format_version(const fs::path& file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::error_code ec;
  if (!fs::exists(file, ec) || H5Fis_hdf5(file.c_str()) <= 0) return -1;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return -1;
  int64_t version = -1;
  if (H5Aexists(f, "format") > 0) {
    version = 0;
    if (H5Aexists(f, "version") > 0) {
      const hid_t a = H5Aopen(f, "version", H5P_DEFAULT);
      if (a < 0 || H5Aread(a, H5T_NATIVE_INT64, &version) < 0) version = -1;
      if (a >= 0) H5Aclose(a);
    }
  }
  H5Fclose(f);
  return version;
}

FrameFile::FrameFile(const fs::path& file) : path_(file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // our messages, not HDF5's error stack
  const In in(path_, "");
  if (!fs::exists(path_)) in.fail("no such file");
  if (H5Fis_hdf5(path_.c_str()) <= 0) in.fail("not an HDF5 file");
  file_ = in.check(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open the file");
  try {
    if (!in.has_attribute(file_, "format") || in.string_attribute(file_, "format") != "drumdem-frames" ||
        !in.has(file_, "frames"))
      in.fail("not a drumdem frames file");
    const int64_t version = in.has_attribute(file_, "version") ? in.scalar_attribute<int64_t>(file_, "version") : 0;
    if (version != hdf5_frames_version)
      in.fail(fmt::format("frames format version {}, this drumdem reads version {} (the run was made by another "
                          "drumdem; run the scenario again)",
                          version, hdf5_frames_version));
    frames_ = in.open_group(file_, "frames");
    H5G_info_t info;
    if (H5Gget_info(frames_, &info) < 0) in.fail("HDF5: cannot list /frames");
    count_ = static_cast<int64_t>(info.nlinks);
    if (count_ > 0) model_ = read_model(in, file_);
  } catch (...) {
    if (frames_ >= 0) H5Gclose(frames_);
    H5Fclose(file_);
    throw;
  }
}

FrameFile::~FrameFile() {
  if (frames_ >= 0) H5Gclose(frames_);
  if (file_ >= 0) H5Fclose(file_);
}

FrameFile::FrameFile(FrameFile&& o) noexcept
    : path_(std::move(o.path_)), file_(o.file_), frames_(o.frames_), count_(o.count_), model_(std::move(o.model_)) {
  o.file_ = o.frames_ = -1;
}

double FrameFile::time(int64_t index) const {
  const std::string name = fmt::format("{:06d}", index);
  const In in(path_, fmt::format("frame {}: ", name));
  Handle g{in.open_group(frames_, name.c_str()), H5Gclose};
  return in.scalar_attribute<double>(g.id, "time");
}

FrameFile::Info FrameFile::info(int64_t index) const {
  const std::string name = fmt::format("{:06d}", index);
  const In in(path_, fmt::format("frame {}: ", name));
  Handle g{in.open_group(frames_, name.c_str()), H5Gclose};
  return {in.scalar_attribute<double>(g.id, "time"), in.scalar_attribute<int64_t>(g.id, "step"),
          static_cast<int32_t>(in.scalar_attribute<int64_t>(g.id, "stage")),
          in.scalar_attribute<double>(g.id, "drum_speed")};
}

Frame FrameFile::read(int64_t index) const {
  const std::string name = fmt::format("{:06d}", index);
  const In in(path_, fmt::format("frame {}: ", name));
  if (index < 0 || index >= count_) in.fail(fmt::format("no such frame (the file has {})", count_));
  Handle g{in.open_group(frames_, name.c_str()), H5Gclose};
  Frame fr;
  fr.index = index;
  fr.time = in.scalar_attribute<double>(g.id, "time");
  fr.step = in.scalar_attribute<int64_t>(g.id, "step");
  fr.stage = static_cast<int32_t>(in.scalar_attribute<int64_t>(g.id, "stage"));
  fr.stage_name = in.string_attribute(g.id, "stage_name");
  fr.drum_angle = in.scalar_attribute<double>(g.id, "drum_angle");
  fr.drum_speed = in.scalar_attribute<double>(g.id, "drum_speed");
  Particles& p = fr.particles;
  std::vector<double> v;
  const size_t n = in.dataset(g.id, "position", 3, v);
  split3(v, p.x, p.y, p.z);
  const auto same = [&](size_t rows, const char* what) {
    if (rows != n) in.fail(fmt::format("dataset {} has {} rows, position {}", what, rows, n));
  };
  same(in.dataset(g.id, "velocity", 3, v), "velocity");
  split3(v, p.vx, p.vy, p.vz);
  same(in.dataset(g.id, "angular_velocity", 3, v), "angular_velocity");
  split3(v, p.wx, p.wy, p.wz);
  same(in.dataset(g.id, "radius", 1, p.radius), "radius");
  same(in.dataset(g.id, "id", 1, p.id), "id");
  same(in.dataset(g.id, "material", 1, p.material), "material");
  if (in.has(g.id, "wall_layer")) same(in.dataset(g.id, "wall_layer", 1, fr.wall_layer), "wall_layer");
  p.mass.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const int32_t m = p.material[i];
    if (m < 0 || size_t(m) >= model_.material_density.size())
      in.fail(fmt::format("particle {} has material {}, /model has {} materials", p.id[i], m,
                          model_.material_density.size()));
    const double r = p.radius[i];
    p.mass[i] = model_.material_density[m] * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }

  std::vector<int32_t> ids, walls;
  std::vector<double> force, tangential, overlap, point;
  {
    Handle c{in.open_group(g.id, "contacts"), H5Gclose};
    const size_t m = in.dataset(c.id, "pairs", 2, ids);
    if (in.dataset(c.id, "normal_force", 1, force) != m || in.dataset(c.id, "tangential_force", 3, tangential) != m ||
        in.dataset(c.id, "overlap", 1, overlap) != m)
      in.fail("contacts/ datasets differ in length");
    fr.pairs.resize(m);
    for (size_t k = 0; k < m; ++k) fr.pairs[k] = {ids[2 * k], ids[2 * k + 1], force[k], vec3(tangential, k), overlap[k]};
  }
  {
    Handle c{in.open_group(g.id, "wall_contacts"), H5Gclose};
    const size_t m = in.dataset(c.id, "particle", 1, ids);
    if (in.dataset(c.id, "wall", 1, walls) != m || in.dataset(c.id, "normal_force", 1, force) != m ||
        in.dataset(c.id, "tangential_force", 3, tangential) != m || in.dataset(c.id, "overlap", 1, overlap) != m ||
        in.dataset(c.id, "point", 3, point) != m)
      in.fail("wall_contacts/ datasets differ in length");
    fr.walls.resize(m);
    for (size_t k = 0; k < m; ++k)
      fr.walls[k] = {ids[k], walls[k], force[k], vec3(tangential, k), overlap[k], vec3(point, k)};
  }
  return fr;
}

bool CsvTable::has(const std::string& name) const {
  for (const std::string& n : names)
    if (n == name) return true;
  return false;
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
  for (size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return columns[k];
  throw Error(fmt::format("{}: no column '{}'", file.string(), name));
}

CsvTable read_csv_table(const fs::path& file) {
  CsvTable t;
  t.file = file;
  std::ifstream in(file);
  if (!in) throw Error(fmt::format("{}: cannot open the file", file.string()));
  std::string line;
  if (!std::getline(in, line)) throw Error(fmt::format("{}:1: no header", file.string()));
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) t.names.push_back(cell);
  }
  t.columns.assign(t.names.size(), {});
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string cell;
    size_t k = 0;
    for (; k < t.names.size() && std::getline(ss, cell, ','); ++k) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str())
        throw Error(fmt::format("{}:{}: column '{}' is not a number: '{}'", file.string(), number, t.names[k], cell));
      t.columns[k].push_back(v);
    }
    if (k != t.names.size()) {
      // A last line cut short by a kill: stop at the last complete row.
      for (size_t c = 0; c < k; ++c) t.columns[c].pop_back();
      break;
    }
  }
  return t;
}

RunDirectory open_run(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw Error(fmt::format("{}: not a directory", dir.string()));
  const fs::path h5 = dir / "trajectory.h5";
  std::string run_id;
  if (fs::exists(dir / "run.toml"))  // one-line Error if foreign
    run_id = run_id_hex(read_run_identity(dir, RunUse::frames).tag);
  if (!fs::exists(h5))
    throw Error(fmt::format("{}: no trajectory.h5 (not a run directory, or the run wrote no HDF5 frames: "
                            "[output] hdf5 = true)",
                            dir.string()));
  RunDirectory run{dir, FrameFile(h5), read_frame_index(dir / "frames.csv"), std::nullopt};
  if (run.frames.count() == 0) throw Error(fmt::format("{}: no frames (the run wrote none yet)", h5.string()));
  if (!run_id.empty() && run.frames.model().run_id != run_id)
    throw Error(fmt::format("{}: frames of run {}, but {} is run {}", h5.string(),
                            run.frames.model().run_id.empty() ? "unknown" : run.frames.model().run_id,
                            (dir / "run.toml").string(), run_id));
  if (fs::exists(dir / "monitors.csv")) run.monitors = read_csv_table(dir / "monitors.csv");
  return run;
}

}  // namespace drumdem

namespace drumdem {

Frame bed_frame(Frame f, const FrameModel& model) {
  if (f.wall_layer.empty()) return f;
  const Particles& all = f.particles;
  std::unordered_map<int32_t, size_t> index;  // id -> row
  for (size_t i = 0; i < all.size(); ++i) index[all.id[i]] = i;
  const auto bead = [&](int32_t id) { return f.wall_layer[index.at(id)] != 0; };
  std::vector<Frame::Pair> pairs;
  for (const Frame::Pair& c : f.pairs) {
    const bool a = bead(c.a), b = bead(c.b);
    if (!a && !b) {
      pairs.push_back(c);
      continue;
    }
    if (a && b) continue;
    const size_t i = index.at(a ? c.b : c.a), j = index.at(a ? c.a : c.b);  // bed particle i, bead j
    Vec3 n = all.position(j) - all.position(i);
    n = (1.0 / norm(n)) * n;  // (a bead is never across a periodic boundary from the bed in x-y)
    Frame::Wall w;
    w.particle = all.id[i];
    w.wall = model.drum_wall();
    w.normal_force = c.normal_force;
    w.tangential = a ? -1.0 * c.tangential : c.tangential;
    w.overlap = c.overlap;
    w.point = all.position(i) + (all.radius[i] - 0.5 * c.overlap) * n;
    w.bead = true;
    f.walls.push_back(w);
  }
  f.pairs = std::move(pairs);
  std::stable_sort(f.walls.begin(), f.walls.end(),
                   [](const Frame::Wall& x, const Frame::Wall& y) { return x.particle < y.particle; });
  Particles bed;
  for (size_t i = 0; i < all.size(); ++i) {
    if (f.wall_layer[i]) continue;
    bed.x.push_back(all.x[i]);
    bed.y.push_back(all.y[i]);
    bed.z.push_back(all.z[i]);
    bed.vx.push_back(all.vx[i]);
    bed.vy.push_back(all.vy[i]);
    bed.vz.push_back(all.vz[i]);
    bed.wx.push_back(all.wx[i]);
    bed.wy.push_back(all.wy[i]);
    bed.wz.push_back(all.wz[i]);
    bed.radius.push_back(all.radius[i]);
    bed.mass.push_back(all.mass[i]);
    bed.material.push_back(all.material[i]);
    bed.id.push_back(all.id[i]);
  }
  f.particles = std::move(bed);
  f.wall_layer.clear();
  return f;
}

}  // namespace drumdem
