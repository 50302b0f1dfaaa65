#include "io/csv_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "sim/contact_forces.hpp"

namespace drumdem {
CsvRecorder::CsvRecorder(const std::string& dir, std::vector<int32_t> particles,
                         std::vector<std::array<int32_t, 2>> contacts,
                         std::vector<std::array<int32_t, 2>> wall_contacts, const State& state,
                         const int64_t* resume_at)
    : particles_(std::move(particles)), contacts_(std::move(contacts)), wall_contacts_(std::move(wall_contacts)) {
  update_indices(state.particles);
  if (!particles_.empty())
    particles_file_ = CsvFile(dir + "/particles.csv",
                               "time_s,particle,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,"
                               "fx_N,fy_N,fz_N,torque_x_N_m,torque_y_N_m,torque_z_N_m\n",
                               resume_at ? resume_at[0] : -1);
  if (!contacts_.empty())
    contacts_file_ = CsvFile(dir + "/contacts.csv",
                              "time_s,particle_a,particle_b,overlap_m,normal_force_N,tangential_force_x_N,"
                              "tangential_force_y_N,tangential_force_z_N,tangential_force_N,approach_speed_m_s\n",
                              resume_at ? resume_at[1] : -1);
  if (!wall_contacts_.empty())
    walls_file_ = CsvFile(dir + "/wall_contacts.csv",
                           "time_s,particle,wall,overlap_m,normal_force_N,tangential_force_x_N,"
                           "tangential_force_y_N,tangential_force_z_N,tangential_force_N,approach_speed_m_s\n",
                           resume_at ? resume_at[2] : -1);
}

void CsvRecorder::update_indices(const Particles& p) {
  index_of_id_.assign(p.size(), -1);
  for (size_t i = 0; i < p.size(); ++i) index_of_id_[p.id[i]] = static_cast<int32_t>(i);
}

void CsvRecorder::offsets(int64_t out[3]) {
  out[0] = particles_file_.flush_and_tell();
  out[1] = contacts_file_.flush_and_tell();
  out[2] = walls_file_.flush_and_tell();
}

void CsvRecorder::write(const Model& model, const State& s) {
  const Particles& p = s.particles;
  // A re-sort renumbers the particles: the map is checked on the recorded ones.
  const auto current = [&](int32_t id) {
    const int32_t i = index_of_id_[id];
    return static_cast<size_t>(i) < p.size() && p.id[i] == id;
  };
  bool fresh = std::all_of(particles_.begin(), particles_.end(), current);
  for (const auto& c : contacts_) fresh = fresh && current(c[0]) && current(c[1]);
  for (const auto& c : wall_contacts_) fresh = fresh && current(c[0]);
  if (!fresh) update_indices(p);
  const double t = s.time;
  // Every column of a row is of the row's instant t (sim/contact_forces.hpp).
  const ContactEvaluator at(model, s);
  for (int32_t id : particles_) {
    const int32_t i = index_of_id_[id];
    Vec3 f, m;
    at.particle(i, f, m);
    particles_file_.print("{:.9e},{},{:.12e},{:.12e},{:.12e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},"
                                "{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n",
               t, id, p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i], p.wx[i], p.wy[i], p.wz[i], f.x, f.y, f.z,
               m.x, m.y, m.z);
  }
  for (const auto& c : contacts_) {
    const int32_t a = index_of_id_[c[0]], b = index_of_id_[c[1]];
    const PairContact k = at.pair(a, b);  // normal from a to b, tangential force on a
    const double approach = dot(p.velocity(a) - p.velocity(b), k.normal);
    contacts_file_.print("{:.9e},{},{},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n", t, c[0], c[1],
               k.overlap > 0.0 ? k.overlap : 0.0, k.normal_force, k.tangential.x, k.tangential.y, k.tangential.z,
               norm(k.tangential), approach);
  }
  for (const auto& c : wall_contacts_) {
    const int32_t i = index_of_id_[c[0]];
    const WallContact k = at.wall(i, c[1]);
    // Approach speed towards the wall: the particle's velocity less the wall's, along the normal.
    const double approach = dot(p.velocity(i) - model.walls[c[1]].velocity, k.normal);
    walls_file_.print("{:.9e},{},{},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n", t, c[0], c[1],
               k.overlap > 0.0 ? k.overlap : 0.0, k.normal_force, k.tangential.x, k.tangential.y, k.tangential.z,
               norm(k.tangential), approach);
  }
}

}  // namespace drumdem
