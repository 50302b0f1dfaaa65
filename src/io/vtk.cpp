#include "io/vtk.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fmt/format.h>
#include <string_view>

#include "boundary/drum_outline.hpp"
#include "io/atomic_file.hpp"

namespace drumdem {
namespace {

static_assert(std::endian::native == std::endian::little, "VTK files are written little-endian");

template <class T> constexpr const char* vtk_type();
template <> constexpr const char* vtk_type<double>() { return "Float64"; }
template <> constexpr const char* vtk_type<int32_t>() { return "Int32"; }
template <> constexpr const char* vtk_type<int64_t>() { return "Int64"; }

void append_base64(std::string& out, const unsigned char* b, size_t n) {
  static constexpr char table[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  size_t i = 0;
  for (; i + 3 <= n; i += 3) {
    const uint32_t v = (uint32_t(b[i]) << 16) | (uint32_t(b[i + 1]) << 8) | b[i + 2];
    out += table[v >> 18]; out += table[(v >> 12) & 63]; out += table[(v >> 6) & 63]; out += table[v & 63];
  }
  if (i < n) {
    const uint32_t v = (uint32_t(b[i]) << 16) | (i + 1 < n ? uint32_t(b[i + 1]) << 8 : 0);
    out += table[v >> 18]; out += table[(v >> 12) & 63];
    out += i + 1 < n ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
}

// One <DataArray>: `count` tuples of `components` values. Base64 data is one
// stream of the UInt64 byte count followed by the raw values.
template <class T>
void data_array(std::string& out, std::string_view name, const T* v, size_t count, int components,
                VtkEncoding enc) {
  const size_t n = count * static_cast<size_t>(components);
  out += fmt::format("        <DataArray type=\"{}\"", vtk_type<T>());
  if (!name.empty()) out += fmt::format(" Name=\"{}\"", name);
  out += fmt::format(" NumberOfComponents=\"{}\" format=\"{}\">\n", components,
                     enc == VtkEncoding::base64 ? "binary" : "ascii");
  if (enc == VtkEncoding::base64) {
    const uint64_t bytes = n * sizeof(T);
    std::vector<unsigned char> raw(sizeof bytes + bytes);
    std::memcpy(raw.data(), &bytes, sizeof bytes);
    if (bytes > 0) std::memcpy(raw.data() + sizeof bytes, v, bytes);
    out += "          ";
    append_base64(out, raw.data(), raw.size());
    out += '\n';
  } else {
    for (size_t k = 0; k < n; ++k) {
      out += k % 12 == 0 ? (k ? "\n          " : "          ") : " ";
      out += fmt::format("{}", v[k]);
    }
    if (n) out += '\n';
  }
  out += "        </DataArray>\n";
}

template <class T>
void data_array(std::string& out, std::string_view name, const std::vector<T>& v, int components,
                VtkEncoding enc) {
  data_array(out, name, v.data(), v.size() / static_cast<size_t>(components), components, enc);
}

std::vector<double> interleave(const std::vector<double>& a, const std::vector<double>& b,
                               const std::vector<double>& c) {
  std::vector<double> r(3 * a.size());
  for (size_t i = 0; i < a.size(); ++i) { r[3 * i] = a[i]; r[3 * i + 1] = b[i]; r[3 * i + 2] = c[i]; }
  return r;
}

void begin(std::string& out, double time, size_t points, size_t verts, size_t lines) {
  out += "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
         "  <PolyData>\n"
         "    <FieldData>\n";
  out += fmt::format(
      "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">{}</DataArray>\n"
      "    </FieldData>\n"
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" NumberOfStrips=\"0\" "
      "NumberOfPolys=\"0\">\n",
      time, points, verts, lines);
}

void points(std::string& out, const Particles& p, VtkEncoding enc) {
  out += "      <Points>\n";
  data_array(out, "", interleave(p.x, p.y, p.z), 3, enc);
  out += "      </Points>\n";
}

// Cells of `per_cell` points each, connectivity given.
void cells(std::string& out, std::string_view kind, const std::vector<int64_t>& connectivity, int per_cell,
           VtkEncoding enc) {
  std::vector<int64_t> offsets(connectivity.size() / static_cast<size_t>(per_cell));
  for (size_t k = 0; k < offsets.size(); ++k) offsets[k] = static_cast<int64_t>(k + 1) * per_cell;
  out += fmt::format("      <{}>\n", kind);
  data_array(out, "connectivity", connectivity, 1, enc);
  data_array(out, "offsets", offsets, 1, enc);
  out += fmt::format("      </{}>\n", kind);
}

constexpr std::string_view end_piece = "    </Piece>\n  </PolyData>\n</VTKFile>\n";

std::string xml_escape(std::string_view s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      default: r += c;
    }
  }
  return r;
}

}  // namespace

void write_particles_vtp(const std::filesystem::path& path, const State& s, VtkEncoding enc) {
  const Particles& p = s.particles;
  const size_t n = p.size();
  std::vector<double> speed(n);
  for (size_t i = 0; i < n; ++i) speed[i] = norm(p.velocity(i));
  std::vector<int64_t> verts(n);
  for (size_t i = 0; i < n; ++i) verts[i] = static_cast<int64_t>(i);

  std::string out;
  begin(out, s.time, n, n, 0);
  out += "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  data_array(out, "radius", p.radius, 1, enc);
  data_array(out, "id", p.id, 1, enc);
  data_array(out, "material", p.material, 1, enc);
  data_array(out, "velocity", interleave(p.vx, p.vy, p.vz), 3, enc);
  data_array(out, "angular_velocity", interleave(p.wx, p.wy, p.wz), 3, enc);
  data_array(out, "speed", speed, 1, enc);
  if (!s.wetting.empty()) data_array(out, "wet_surface_energy", p.wet_surface_energy, 1, enc);
  if (std::any_of(p.inv_mass.begin(), p.inv_mass.end(), [](double v) { return v == 0.0; }))
    data_array(out, "wall_layer", wall_layer_flags(p), 1, enc);
  out += "      </PointData>\n";
  points(out, p, enc);
  cells(out, "Verts", verts, 1, enc);
  out += end_piece;
  write_file_atomic(path, out, false, "vtk");
}

void write_contacts_vtp(const std::filesystem::path& path, const State& s, const ContactForces& contacts,
                        VtkEncoding enc) {
  std::vector<int64_t> lines;
  std::vector<double> normal, tangential, overlap;
  for (const PairContact& c : contacts.pairs) {
    if (c.crosses_box) continue;
    lines.push_back(c.i);
    lines.push_back(c.j);
    normal.push_back(c.normal_force);
    tangential.push_back(norm(c.tangential));
    overlap.push_back(c.overlap);
  }
  std::string out;
  begin(out, s.time, s.particles.size(), 0, normal.size());
  out += "      <CellData Scalars=\"normal_force\">\n";
  data_array(out, "normal_force", normal, 1, enc);
  data_array(out, "tangential_force", tangential, 1, enc);
  data_array(out, "overlap", overlap, 1, enc);
  out += "      </CellData>\n";
  points(out, s.particles, enc);
  cells(out, "Lines", lines, 2, enc);
  out += end_piece;
  write_file_atomic(path, out, false, "vtk");
}

void write_drum_vtp(const std::filesystem::path& path, const Model& model, const State& s, VtkEncoding enc) {
  std::vector<double> xyz;
  std::vector<int64_t> connectivity, offsets;
  std::vector<int32_t> part;
  const auto loop = [&](const OutlinePoint* q, size_t n, double z, int32_t what) {  // a closed polyline
    const int64_t first = static_cast<int64_t>(xyz.size() / 3);
    for (size_t k = 0; k < n; ++k) xyz.insert(xyz.end(), {q[k].x, q[k].y, z});
    for (size_t k = 0; k <= n; ++k) connectivity.push_back(first + static_cast<int64_t>(k % n));
    offsets.push_back(static_cast<int64_t>(connectivity.size()));
    part.push_back(what);
  };
  if (model.drum) {
    const Drum& d = *model.drum;
    const std::vector<double> ends =
        model.dimension == 3 ? std::vector<double>{d.z_min, d.z_min + d.length} : std::vector<double>{0.0};
    const std::vector<OutlinePoint> wall = drum_wall_outline(d, s.drum_angle);
    for (double z : ends) {
      loop(wall.data(), wall.size(), z, 0);
      for (int j = 0; j < d.lifters.count; ++j) {
        const auto bar = lifter_outline(d, s.drum_angle, j);
        loop(bar.data(), bar.size(), z, 1);
      }
    }
  }
  std::string out;
  begin(out, s.time, xyz.size() / 3, 0, part.size());
  out += "      <CellData Scalars=\"part\">\n";
  data_array(out, "part", part, 1, enc);
  out += "      </CellData>\n";
  out += "      <Points>\n";
  data_array(out, "", xyz, 3, enc);
  out += "      </Points>\n";
  out += "      <Lines>\n";
  data_array(out, "connectivity", connectivity, 1, enc);
  data_array(out, "offsets", offsets, 1, enc);
  out += "      </Lines>\n";
  out += end_piece;
  write_file_atomic(path, out, false, "vtk");
}

PvdSeries::PvdSeries(std::filesystem::path pvd_path) : path_(std::move(pvd_path)) {}

void PvdSeries::add(double time, const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(path_).parent_path();
  frames_.emplace_back(time, fs::absolute(file).lexically_proximate(dir).generic_string());
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& [t, f] : frames_)
    out += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t, xml_escape(f));
  out += "  </Collection>\n</VTKFile>\n";
  write_file_atomic(path_, out, false);
}

}  // namespace drumdem
