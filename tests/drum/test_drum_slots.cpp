// Drum contact histories only near the drum (sim/drum_slots.hpp): every
// particle touching the wall or a cap has its histories at every step, the
// others none, and a checkpoint carries the slots.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "io/checkpoint.hpp"
#include "sim/drum_slots.hpp"
#include "sim/step.hpp"
#include "support/beds.hpp"

namespace drumdem {
namespace {

// Particle i touches the drum wall or (with caps) a cap.
bool touches_drum(const Model& m, const Particles& p, size_t i) {
  const Drum& d = *m.drum;
  const double dx = p.x[i] - d.centre_x, dy = p.y[i] - d.centre_y, r = p.radius[i];
  const bool wall = std::sqrt(dx * dx + dy * dy) + r > d.radius;
  const bool caps = d.ends == DrumEnds::caps && (p.z[i] - d.z_min < r || d.z_min + d.length - p.z[i] < r);
  return wall || caps;
}

void expect_slots_cover_contacts(bool caps) {
  test::Bed b = test::drum_bed(3.0, 7, caps);
  const size_t n = b.state.particles.size();
  int64_t touching_seen = 0, slots_max = 0;
  for (int k = 0; k < 40; ++k) {
    advance(b.model, b.state, 50);
    const State& s = b.state;
    ASSERT_EQ(s.drum_slot.size(), n);
    int64_t slots = 0;
    for (size_t i = 0; i < n; ++i) {
      const ContactHistory* h = drum_histories(s, i);
      slots += h != nullptr;
      if (touches_drum(b.model, s.particles, i)) {
        ++touching_seen;
        ASSERT_NE(h, nullptr) << "particle " << i << " touches the drum without its histories, step " << s.step;
      }
      EXPECT_EQ(h == nullptr, drum_load_of(s, i) == nullptr) << i;  // a load where the histories are
    }
    EXPECT_EQ(s.drum_history.size(), 3 * size_t(slots));
    EXPECT_EQ(s.drum_active.size(), 3 * size_t(slots));
    EXPECT_EQ(s.drum_load.size(), size_t(slots));
    slots_max = std::max(slots_max, slots);
  }
  EXPECT_GT(touching_seen, 0);
  // In the 2D drum most of the bed is away from the wall (the 2.2 mm capped
  // drum is all within reach of a cap).
  if (!caps) {
    EXPECT_LT(slots_max, int64_t(n) / 2) << "histories for particles far from the drum";
  }
}

TEST(DrumSlots, EveryParticleTouchingTheWallHasItsHistories) { expect_slots_cover_contacts(false); }
TEST(DrumSlots, EveryParticleTouchingACapHasItsHistories) { expect_slots_cover_contacts(true); }

TEST(DrumSlots, CheckpointResumesBitForBit) {
  test::Bed a = test::drum_bed(3.0, 11, true);
  advance(a.model, a.state, 300);
  const auto file = std::filesystem::temp_directory_path() / "drumdem_drum_slots.chk";
  write_checkpoint(file, a.state);
  State b;
  read_checkpoint(file, b);
  EXPECT_EQ(b.drum_slot, a.state.drum_slot);
  advance(a.model, a.state, 300);
  advance(a.model, b, 300);
  EXPECT_EQ(state_hash(b), state_hash(a.state));
  std::filesystem::remove(file);
}

TEST(DrumSlots, PerParticleHistoriesAreReadAsOneSlotEach) {
  test::Bed b = test::drum_bed(3.0, 7, false);
  advance(b.model, b.state, 2000);
  State& s = b.state;
  const size_t n = s.particles.size();
  // The per-particle layout (3 histories each, no drum_slot) with one marked contact.
  std::vector<ContactHistory> per_particle(3 * n);
  std::vector<uint8_t> active(3 * n, 0);
  size_t marked = n;
  for (size_t i = 0; i < n; ++i)
    if (const ContactHistory* h = drum_histories(s, i)) {
      for (int k = 0; k < 3; ++k) {
        per_particle[3 * i + k] = h[k];
        active[3 * i + k] = s.drum_active[3 * size_t(s.drum_slot[i]) + k];
      }
      if (h[0].normal_force > 0.0) marked = i;
    }
  ASSERT_LT(marked, n);
  const std::vector<int32_t> slots = s.drum_slot;
  s.drum_slot.clear();
  s.drum_history = per_particle;
  s.drum_active = active;
  assign_drum_slots(b.model, s);
  EXPECT_EQ(s.drum_slot, slots);
  EXPECT_EQ(drum_histories(s, marked)[0].normal_force, per_particle[3 * marked].normal_force);
}

// The slots reassigned in place (sim/drum_slots.cpp): particles leave the
// drum's reach and others come into it, before and after the kept ones, so
// blocks of histories move both down and up; each kept particle's
// histories follow it, a newcomer's are zero, and a particle whose drum
// contact is open keeps its slot away from the drum.
TEST(DrumSlots, ReassignmentInPlaceCarriesEachParticlesHistories) {
  test::Bed b = test::drum_bed(3.0, 7, false);
  advance(b.model, b.state, 2000);
  State& s = b.state;
  Particles& p = s.particles;
  const Drum& d = *b.model.drum;
  const size_t n = p.size();
  // Each kept particle's histories tagged by its index (no contact live).
  std::vector<bool> had(n, false);
  for (size_t i = 0; i < n; ++i) {
    if (s.drum_slot[i] < 0) continue;
    had[i] = true;
    for (int k = 0; k < 3; ++k) {
      ContactHistory h{};
      h.tangential[0] = static_cast<double>(i) + 0.25 * k;
      s.drum_history[3 * size_t(s.drum_slot[i]) + k] = h;
      s.drum_active[3 * size_t(s.drum_slot[i]) + k] = 0;
    }
  }
  std::vector<size_t> kept_before;
  for (size_t i = 0; i < n; ++i)
    if (had[i]) kept_before.push_back(i);
  ASSERT_GE(kept_before.size(), 8u);
  // The first kept particle leaves (the next ones move down), the third
  // keeps its slot by an open wall contact away from the drum, and past the
  // middle kept one every odd particle comes within reach of the wall (the
  // kept ones there move up).
  const size_t held = kept_before[2], middle = kept_before[kept_before.size() / 2];
  s.drum_history[3 * size_t(s.drum_slot[held])].max_overlap = 1e-6;
  s.drum_active[3 * size_t(s.drum_slot[held])] = 1;
  std::vector<bool> near(n);
  for (size_t i = 0; i < n; ++i) {
    near[i] = i == held ? false : i <= middle ? had[i] && i != kept_before[0] : had[i] || i % 2 == 1;
    // Within reach: inside the skin of the wall, not touching; else the middle.
    const double rho = near[i] ? d.radius - p.radius[i] - 0.5 * b.model.skin : 0.2 * d.radius;
    const double angle = 0.1 * static_cast<double>(i);
    p.x[i] = d.centre_x + rho * std::cos(angle);
    p.y[i] = d.centre_y + rho * std::sin(angle);
  }
  const std::vector<int32_t> before = s.drum_slot;
  assign_drum_slots(b.model, s);
  int down = 0, up = 0, kept = 0;
  for (size_t i = 0; i < n; ++i) {
    const ContactHistory* h = drum_histories(s, i);
    ASSERT_EQ(h != nullptr, near[i] || i == held) << "particle " << i;
    if (!h) continue;
    ++kept;
    ASSERT_NE(drum_load_of(s, i), nullptr);
    if (had[i]) {
      down += s.drum_slot[i] < before[i];
      up += s.drum_slot[i] > before[i];
    }
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(h[k].tangential[0], had[i] ? static_cast<double>(i) + 0.25 * k : 0.0) << "particle " << i << ", " << k;
  }
  EXPECT_EQ(drum_histories(s, held)[0].max_overlap, 1e-6);
  EXPECT_EQ(s.drum_history.size(), 3 * size_t(kept));
  EXPECT_EQ(s.drum_load.size(), size_t(kept));
  EXPECT_GT(down, 0);
  EXPECT_GT(up, 0);
}

}  // namespace
}  // namespace drumdem
