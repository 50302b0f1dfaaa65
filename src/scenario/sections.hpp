// Sections of a scenario file split from scenario.cpp: the drum ([drum],
// [fill], speed schedules) and the contact laws ([[contact]]); internal to
// src/scenario.
#pragma once
#include <string_view>
#include <utility>
#include <vector>

#include "model/model.hpp"
#include "scenario/scenario.hpp"
#include "scenario/toml_reader.hpp"
#include "state/state.hpp"

namespace drumdem::scenario_sections {

// Index of the material named by `key`; an error if no [[material]] defines it.
int material_of(const TableReader& t, std::string_view key, const Model& m);
// The same for particles, which cannot be of a rigid material.
int particle_material_of(const TableReader& t, std::string_view key, const Model& m);
// `constant_key` (rad/s) or `schedule_key` ([[t, w], ...]); `fallback` if neither.
SpeedSchedule read_speed(const TableReader& t, std::string_view constant_key, std::string_view schedule_key,
                         const SpeedSchedule& fallback);
// A prism's facets and lifters against the particles' sizes (after the fill).
void check_drum_shape(const TableReader& root, const Scenario& sc);
// [drum] into m.drum (and a periodic z axis for a periodic 3D drum; the incline rotates gravity).
void read_drum(const TableReader& root, Model& m);
// [drum.wall_layer]'s beads into the state (after the bed: the last ids), or
// checked against a saved state's; sets m.drum->wall_layer.first_id.
void add_wall_layer(const TableReader& root, Model& m, State& s, std::vector<int>& lines);
// [fill]: random placement appended to the state; `lines` gets the table's line per particle.
void read_fill(const TableReader& root, const Model& m, State& s, std::vector<int>& lines);
// [[spray]] tables into m.sprays (spray_sections.cpp); after read_drum (a source must lie in the drum).
void read_sprays(const TableReader& root, Model& m);
// With sprays: each [[contact]] between particle materials must be JKR (a
// bond's energy is its contact's surface energy; else a FILE:LINE: normal
// error), and its max_surface_energy is raised to max_bond_energy (after the
// particles exist, before the stages copy the model).
void check_spray_bonds(const TableReader& root, Model& m, const Particles& particles);
// [[contact]] tables into m.pair_params (contact_sections.cpp); defined[a * n + b]
// marks the pairs given one.
void read_contacts(const TableReader& root, Model& m, std::vector<bool>& defined);
// The first pair (i < j, array indices) of particles that overlap (minimum
// image on periodic axes), or {-1, -1}; memory O(N), no pair list.
std::pair<int64_t, int64_t> first_overlap(const Model& m, const Particles& p);

// Every particle lies inside the drum at the start: wholly, or for a saved
// state (`centres_only`, a bed resting on the wall overlaps it a little) with
// its centre inside.
void check_inside_drum(const Scenario& sc, const std::vector<int>& lines, bool centres_only);

}  // namespace drumdem::scenario_sections
