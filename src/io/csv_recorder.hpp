// Per-step time series of chosen particles and contacts as CSV (one file
// each: particles.csv, contacts.csv, wall_contacts.csv), SI units in the
// column names. Particles and walls are named by their scenario numbers.
// Every column of a row is of the row's time (sim/contact_forces.hpp):
//   particles.csv      position, velocity, spin; fx..fz, torque_x..z: the
//                      total contact force and torque on the particle (pairs,
//                      walls, drum; no gravity)
//   contacts.csv       overlap R_a + R_b - distance (0 apart); normal_force:
//                      total (elastic + dashpot, > 0 repulsive); tangential
//                      force on a (total); approach_speed (v_a - v_b).n, n from a to b
//   wall_contacts.csv  the same for a particle and a plane wall, n from the
//                      particle to the wall, approach (v - v_wall).n
#pragma once
#include <array>
#include <cstdio>

#include "io/csv_file.hpp"
#include <string>
#include <vector>

#include "model/model.hpp"
#include "state/state.hpp"

namespace drumdem {

class CsvRecorder {
 public:
  // resume_at: byte lengths to cut the three files back to (a resumed run), or nullptr for fresh files.
  CsvRecorder(const std::string& directory, std::vector<int32_t> particles,
              std::vector<std::array<int32_t, 2>> contacts, std::vector<std::array<int32_t, 2>> wall_contacts,
              const State& state, const int64_t* resume_at = nullptr);

  void write(const Model& model, const State& state);
  bool empty() const { return !particles_file_ && !contacts_file_ && !walls_file_; }
  void offsets(int64_t out[3]);  // flush; byte lengths of the three files (-1: not written)

 private:
  std::vector<int32_t> particles_;
  std::vector<std::array<int32_t, 2>> contacts_, wall_contacts_;
  // The particles' indices now, renumbered after a re-sort (neighbor/resort.hpp).
  void update_indices(const Particles& p);
  std::vector<int32_t> index_of_id_;  // particle id -> array index (as of the last update_indices)
  CsvFile particles_file_, contacts_file_, walls_file_;
};

}  // namespace drumdem
