// VTK XML PolyData (.vtp) snapshots for ParaView, and the .pvd collection
// that strings them into a time series. Arrays are inline base64
// (format="binary", header_type="UInt64", little-endian; valid XML) or ASCII.
//
// Particles file: one vertex per particle; points = positions (m); point data
//   radius (m), id, material, velocity (m/s, 3), angular_velocity (rad/s, 3),
//   speed (m/s), and in a run with sprays wet_surface_energy (J/m^2); field
//   data TimeValue (s).
// Contacts file: the particle centres as points and one line per touching
//   pair (sim/contact_forces.hpp: everything at the state's instant); cell
//   data normal_force (total, N), tangential_force (|T| total, N), overlap
//   (m). Contacts across a periodic boundary are omitted (the line would
//   span the box).
// Drum file: the drum's cross-section at the frame's drum angle, at both
//   ends in 3D (z = 0 in 2D): the wall (a prism's polygon, or a cylinder as
//   a 96-sided one) and each lifter's bar, as closed polylines
//   (boundary/drum_outline.hpp); cell data part (0 wall, 1 lifter). No cells
//   without a drum.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "model/model.hpp"
#include "sim/contact_forces.hpp"
#include "state/state.hpp"

namespace drumdem {

enum class VtkEncoding { base64, ascii };

// Both writers replace the file atomically (io/atomic_file.hpp, no fsync) and throw Error.
void write_particles_vtp(const std::filesystem::path& path, const State& state,
                         VtkEncoding encoding = VtkEncoding::base64);
void write_contacts_vtp(const std::filesystem::path& path, const State& state, const ContactForces& contacts,
                        VtkEncoding encoding = VtkEncoding::base64);
void write_drum_vtp(const std::filesystem::path& path, const Model& model, const State& state,
                    VtkEncoding encoding = VtkEncoding::base64);
inline void write_contacts_vtp(const std::filesystem::path& path, const Model& model, const State& state,
                               VtkEncoding encoding = VtkEncoding::base64) {
  write_contacts_vtp(path, state, contact_forces(model, state), encoding);
}

// A .pvd collection: add() records (time, file) and rewrites the .pvd
// atomically, so the series is readable after every frame. File names are
// stored relative to the .pvd's directory.
class PvdSeries {
 public:
  explicit PvdSeries(std::filesystem::path pvd_path);
  void add(double time, const std::filesystem::path& file);  // time in s
  size_t size() const { return frames_.size(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::vector<std::pair<double, std::string>> frames_;
};

}  // namespace drumdem
