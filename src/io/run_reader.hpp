// The one reader of run directories (run/runner.cpp writes them): the
// frame index frames.csv, the HDF5 frames of trajectory.h5
// (io/hdf5_frames.hpp has the layout; every quantity of a frame is of its
// instant) and CSV tables such as monitors.csv. `render`, `analyze` and the
// Python package python/drumdem read the same things. Every failure is an
// Error of one line naming the file (and line or frame).
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "state/particles.hpp"

namespace drumdem {

// One row of frames.csv: frame,time_s,step,stage,particles_file,contacts_file.
struct FrameIndexRow {
  int64_t frame = 0;
  double time = 0.0;  // s
  int64_t step = 0;
  int32_t stage = 0;
  std::string particles_file, contacts_file;  // VTK files relative to the run directory ("" without VTK)
};
// All rows; a missing file is no rows. A malformed row: Error "FILE:LINE: ...".
std::vector<FrameIndexRow> read_frame_index(const std::filesystem::path& frames_csv);

// /model (and /run) of trajectory.h5: what the frames need besides themselves.
struct FrameModel {
  std::string run_id;                     // /run's run id (run.toml's); "" if not recorded
  int dimension = 3;
  Vec3 gravity;                           // m/s^2
  std::vector<double> material_density;   // kg/m^3, by material index
  std::array<bool, 3> periodic{false, false, false};
  Vec3 domain_lower, domain_upper;        // m
  struct Wall { Vec3 point, normal, velocity; };
  std::vector<Wall> walls;                // plane walls (m, -, m/s)
  struct Drum {
    double centre_x = 0.0, centre_y = 0.0, radius = 0.0, z_min = 0.0, length = 0.0;  // m
    bool caps = false;
  };
  std::optional<Drum> drum;
  std::vector<double> drum_wall_friction;  // friction coefficient of each particle material against the drum wall
  int32_t drum_wall() const { return static_cast<int32_t>(walls.size()); }  // index of the drum wall in Frame::walls
};

struct Frame {
  int64_t index = 0;       // frame number (group /frames/NNNNNN)
  double time = 0.0;       // s
  int64_t step = 0;
  int32_t stage = 0;       // stage index
  std::string stage_name;
  double drum_angle = 0.0; // rad turned since t = 0
  double drum_speed = 0.0; // rad/s (+: counter-clockwise seen from +z)
  // Positions, velocities, spins, radius, id, material and mass (a sphere of
  // the material's density); inverse mass, inertia, force and torque are empty.
  Particles particles;
  struct Pair {
    int32_t a = 0, b = 0;       // particle ids
    double normal_force = 0.0;  // N, total (elastic + dashpot), > 0 repulsive
    Vec3 tangential;            // N, total, on particle a
    double overlap = 0.0;       // m
  };
  struct Wall {
    int32_t particle = 0;       // particle id
    int32_t wall = 0;           // plane wall index; FrameModel::drum_wall() + 0/1/2/3: drum wall (a prism's facets), lower, upper cap, lifters
    double normal_force = 0.0;  // N, total
    Vec3 tangential;            // N, total, on the particle
    double overlap = 0.0;       // m
    Vec3 point;                 // contact point, m
    bool bead = false;          // a contact with a wall bead (bed_frame): not radial, its normal force turns the drum
  };
  std::vector<Pair> pairs;
  std::vector<Wall> walls;
  // Per particle, 1 for a bead of the drum's wall layer (fixed to the wall,
  // boundary/wall_layer.hpp), 0 for the bed; empty without a wall layer.
  std::vector<int32_t> wall_layer;
};

// The bed of a frame with a wall layer: the wall beads left out, and each
// bed particle's contact with one a drum-wall contact (FrameModel::drum_wall(),
// at the contact point) - what the flow analyses read. A frame without a
// layer is returned as it is.
Frame bed_frame(Frame frame, const FrameModel& model);

// trajectory.h5, open for reading. Refuses a file that is not drumdem
// frames, or of another format version, in one line.
class FrameFile {
 public:
  explicit FrameFile(const std::filesystem::path& file);
  ~FrameFile();
  FrameFile(FrameFile&&) noexcept;
  FrameFile(const FrameFile&) = delete;
  FrameFile& operator=(const FrameFile&) = delete;

  int64_t count() const { return count_; }
  const FrameModel& model() const { return model_; }
  double time(int64_t index) const;  // s, without reading the frame
  // The frame's attributes alone: time (s), step, stage, drum speed (rad/s).
  struct Info {
    double time = 0.0;
    int64_t step = 0;
    int32_t stage = 0;
    double drum_speed = 0.0;
  };
  Info info(int64_t index) const;
  Frame read(int64_t index) const;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int64_t file_ = -1, frames_ = -1;  // hid_t
  int64_t count_ = 0;
  FrameModel model_;
};

// The format version trajectory.h5 declares (0 if none), or -1 if the file
// is not an HDF5 file of drumdem frames (FrameFile then says why).
int64_t frames_format_version(const std::filesystem::path& file);

// A CSV table of numbers with a header (monitors.csv and the like).
struct CsvTable {
  std::filesystem::path file;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[k][row]
  size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
  bool has(const std::string& name) const;
  const std::vector<double>& column(const std::string& name) const;  // Error naming the file if absent
};
CsvTable read_csv_table(const std::filesystem::path& file);

// A run directory: trajectory.h5 (required, with at least one frame),
// frames.csv and monitors.csv (when present). With a run.toml
// (io/run_directory.hpp), the directory's versions are checked and the
// frames must carry its run id.
struct RunDirectory {
  std::filesystem::path dir;
  FrameFile frames;
  std::vector<FrameIndexRow> index;
  std::optional<CsvTable> monitors;
};
RunDirectory open_run(const std::filesystem::path& dir);

}  // namespace drumdem
