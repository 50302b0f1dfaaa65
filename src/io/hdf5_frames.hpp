// HDF5 trajectory: one file, one group per frame, flushed after each frame
// so a killed run keeps every complete frame. Every quantity of a frame is
// of the frame's instant (sim/contact_forces.hpp): positions, velocities,
// contact overlaps and total contact forces at `time`.
//
//   /                       attributes format = "drumdem-frames", version = 2
//   /run                    attribute run_id (run.toml's), written with the first frame
//   /model                  the run's geometry, written with the first frame
//     attributes dimension (2 or 3), gravity (3, m/s^2), material_density
//       (one per material, kg/m^3; a particle's mass is that of a sphere),
//       periodic (3, 0/1), domain_lower, domain_upper (3, m), plane_walls;
//       with a drum: drum_centre (2, m), drum_radius, drum_z_min,
//       drum_length (m), drum_caps (0/1), drum_wall_friction (one per
//       material: its friction coefficient against the drum wall)
//     wall_point, wall_normal, wall_velocity   W x 3 (m, -, m/s) plane walls
//   /frames/NNNNNN          attributes time (s), step, stage (index), stage_name,
//                           drum_angle (rad turned since t = 0), drum_speed (rad/s)
//     position          N x 3  float64  m
//     velocity          N x 3  float64  m/s
//     angular_velocity  N x 3  float64  rad/s
//     radius            N      float64  m
//     id                N      int32    1
//     material          N      int32    1
//     wet_surface_energy N    float64  J/m^2 (granulation runs: with sprays or bonds)
//     granule           N      int32    index of the particle's granule in granules/ (-1: none)
//     granules/         granulation runs: size (G, int32), mass (G, kg), diameter (G, m,
//                       volume-equivalent), centroid (G x 3, m), members (particle ids,
//                       int32) and member_start (G + 1, int32): granule k is
//                       members[member_start[k] .. member_start[k + 1])
//     bonds/            granulation runs: pairs (B x 2 ids), energy (B, J/m^2), age (B, s)
//     contacts/         touching particle pairs
//       pairs             M x 2  int32    particle ids
//       normal_force      M      float64  N (total: elastic + dashpot, > 0 repulsive)
//       tangential_force  M x 3  float64  N (total, on the first particle)
//       overlap           M      float64  m
//     wall_contacts/    touching plane walls, drum wall and end caps
//       particle          K      int32    particle id
//       wall              K      int32    plane wall index; plane walls + 0/1/2: drum wall, lower, upper cap
//       normal_force      K      float64  N (total, > 0 repulsive)
//       tangential_force  K x 3  float64  N (total, on the particle)
//       overlap           K      float64  m
//       point             K x 3  float64  m (contact point on the surface)
// Every dataset has a string attribute "units" ("1": dimensionless / index).
#pragma once
#include <cstdint>
#include <filesystem>

#include <string>

#include "model/model.hpp"
#include "sim/contact_forces.hpp"
#include "state/state.hpp"

namespace drumdem {

// Version of the layout above (1: forces of the previous step, elastic wall forces, no /model).
inline constexpr int64_t hdf5_frames_version = 2;

class Hdf5FrameWriter {
 public:
  // Create (truncate) the file, or with append = true open an existing one and
  // continue its frame numbering (a restarted run). Throws Error naming the file.
  explicit Hdf5FrameWriter(std::filesystem::path path, bool append = false);
  ~Hdf5FrameWriter();
  Hdf5FrameWriter(const Hdf5FrameWriter&) = delete;
  Hdf5FrameWriter& operator=(const Hdf5FrameWriter&) = delete;

  // Adds /frames/NNNNNN and flushes; `contacts` are the state's (contact_forces()).
  void write_frame(const Model& model, const State& state, const ContactForces& contacts,
                   const std::string& stage_name = "");
  void write_frame(const Model& model, const State& state) { write_frame(model, state, contact_forces(model, state)); }
  // Drop frames numbered >= frames (written after the checkpoint a run resumes
  // from); their space is not reclaimed (h5repack does that).
  // The next frame is numbered `frames` (frames.csv's count at the
  // checkpoint), even when the file lacks earlier ones. Returns how many
  // frames below `frames` the file holds.
  int64_t truncate(int64_t frames);
  int64_t frames() const { return frames_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int64_t file_ = -1;    // hid_t
  int64_t group_ = -1;   // hid_t of /frames
  int64_t frames_ = 0;
  bool have_model_ = false;  // /model written
  bool failed_ = false;      // a write failed (a full disk): the handles are left open, see the destructor
  void write_frame_unchecked(const Model& model, const State& state, const ContactForces& contacts,
                             const std::string& stage_name);
  // truncate's way past a frame HDF5 cannot unlink: the file copied without
  // the frames from `frames` on, into "<path>.rebuild", put in its place.
  int64_t rebuild(int64_t frames);
};

}  // namespace drumdem
