// Checkpoints: the explicit list of state fields needed to continue a run
// bit for bit, in a raw little-endian binary file.
//
// Format version 10 (9 before the build positions x0 y0 z0 were floats;
// 8 before the store's entries took two whole cache lines,
// 128 B: state/pair_list.hpp, StoreEntry; 7 before drum_load only for the particles near the drum,
// one a drum slot; 6 before the store of open contacts: a contact index
// per slot, histories only for open contacts, outputs not saved; 5 before
// the rolling law's part of ContactHistory and PairOutput::rolling):
//   "DRUMDEM CHECKPOINT\n" (19 B), u32 version, u64 particles, u64 pair slots,
//   then one section per field, in the order of the list below:
//     u32 name length, name, u32 element size, u64 element count, raw elements,
//   then u64 FNV-1a of every byte before it.
// Fields (scalars are sections of one element):
//   run (RunTag: run id, scenario hash, dimension), time (s), step, pair_list_stale, drum_angle (rad), progress
//   (RunProgress); Particles x y z vx vy vz wx wy wz fx fy fz tx ty tz radius mass inv_mass inv_inertia
//   wet_surface_energy material id; PairList builds start partner contact (u32 per slot: 0 apart, else its entry in
//   history), history (the store, 128 B entries: entry 0 the empty contact, then the open contacts and the holes,
//   entries closed since the last build and not reused), x0 y0 z0 (float); wall_history, drum_slot, drum_history (3, or 6 with
//   a prism or lifters, per particle near the drum, sim/drum_slots.hpp), drum_load (one per drum slot); wetting
//   (spray_time dry_time zone_energy spray inside residence passes), bonds.
// The pair list's reverse index and the outputs (each open contact's is
// written by the next step before it is read) are rebuilt on reading; its
// scratch buffers and PhaseTimes are not state. A new State field joins the list, and the
// version goes up.
#pragma once
#include <cstdint>
#include <filesystem>

#include "state/state.hpp"

namespace drumdem {

inline constexpr uint32_t checkpoint_version = 10;

// Write to "<path>.tmp", fsync, rename over path. Throws Error naming the file.
void write_checkpoint(const std::filesystem::path& path, const State& state);

// Replace `state` by the checkpoint's (unchanged on failure). Throws Error
// naming the file if it is missing, truncated, corrupt or of another version.
// Continue with advance(); do not call prepare(), which resets the history.
void read_checkpoint(const std::filesystem::path& path, State& state);

// FNV-1a, 64 bit, for determinism tests.
inline constexpr uint64_t fnv1a_offset = 0xcbf29ce484222325ull;
uint64_t fnv1a(const void* data, size_t bytes, uint64_t hash = fnv1a_offset);
// Hash of every Particles array (the bytes, in the checkpoint's field order).
uint64_t particle_hash(const Particles& particles);
// particle_hash plus pair list (start, partner, contact, history), wall and drum
// history, drum angle, time and step.
uint64_t state_hash(const State& state);

}  // namespace drumdem
