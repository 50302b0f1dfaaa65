// Contacts driven through loading, unloading, sliding and reversal by random
// normal and tangential motion, evaluated kLanes at a time (md_contact_batch)
// and one at a time (md_contact_lane) from the same normal step: the lane
// tests of each tangential law check both give the same bits every step, and
// the same as the law's one-contact form (TL::compose, which walls, the drum
// and the reported forces use).
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <random>
#include <vector>

#include "contact/law_registry.hpp"
#include "contact/pair_force.hpp"

namespace drumdem::test {

inline bool same_bits(const ContactHistory& a, const ContactHistory& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct LaneDrive {
  std::vector<PairParams> params;  // contact c follows params[c % params.size()]
  int contacts = 48;               // a multiple of kLanes
  int steps = 3000;
  double time_step = 1e-7;                     // s
  double effective_radius = 1e-3;              // m
  double effective_mass = 1e-5;                // kg
  double fast_slip_speed = 1.0;                // m/s: every fourth contact slips at up to this, the others at 0.01 m/s
  std::function<double(int c)> first_overlap;  // m
  std::function<double(const PairParams& p, double overlap, double u)> walk;  // next overlap, u in [-1, 1]
};

// Runs the drive (seeded by `seed`); after each step calls visit(c, history)
// for every contact, for the caller's tallies of what the drive visited.
template <class Visit>
void drive_lanes_against_one_at_a_time(const LaneDrive& d, uint64_t seed, Visit visit) {
  ASSERT_EQ(d.contacts % kLanes, 0);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> sym(-1.0, 1.0);
  const int n = d.contacts, groups = n / kLanes;
  std::vector<ContactHistory> alone(n), paired(n), single(n);
  std::vector<ContactForce> composed(n);
  std::vector<Vec3> normal(n);
  std::vector<double> overlap(n);
  for (int c = 0; c < n; ++c) overlap[c] = d.first_overlap(c);
  for (int step = 0; step < d.steps; ++step) {
    std::vector<MdBatch> batches(groups), copies(groups);
    std::vector<PairOutput> out_paired(n), out_alone(n);
    for (int c = 0; c < n; ++c) {
      const PairParams& p = d.params[c % d.params.size()];
      overlap[c] = d.walk(p, overlap[c], sym(rng));
      const double tilt = 0.01 * sym(rng);
      ContactGeometry g;
      g.normal = normal[c] = {tilt, std::sqrt(1.0 - tilt * tilt), 0.0};
      g.overlap = overlap[c];
      // Tangential speeds from stuck to well past sliding, changing sign.
      const double scale = (c % 4 == 0) ? d.fast_slip_speed : 0.01;
      g.relative_velocity = {scale * sym(rng), 0.1 * sym(rng), scale * sym(rng)};
      g.effective_radius = d.effective_radius;
      g.effective_mass = d.effective_mass;
      // The same normal step on both copies, then the tangential part.
      const auto normal_step = [&](ContactHistory& h) {
        return with_laws(p, [&]<class NL, class TL>() { return NL::step(p, g, h); });
      };
      const NormalStep a = normal_step(alone[c]), b = normal_step(paired[c]), e = normal_step(single[c]);
      ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0);
      composed[c] = with_laws(p, [&]<class NL, class TL>() { return TL::compose(p, g, e, d.time_step, single[c]); });
      batches[c / kLanes].kernel = copies[c / kLanes].kernel = lane_kernel_of(p);
      batches[c / kLanes].add(p, paired[c], out_paired[c], g.normal, g.relative_velocity, g.effective_mass, b);
      copies[c / kLanes].add(p, alone[c], out_alone[c], g.normal, g.relative_velocity, g.effective_mass, a);
    }
    for (int k = 0; k < groups; ++k) {
      md_contact_batch(batches[k], d.time_step);
      for (int l = 0; l < kLanes; ++l) {
        const int c = k * kLanes + l;
        md_contact_lane(copies[k], l, d.time_step);
        ASSERT_EQ(std::memcmp(&out_paired[c], &out_alone[c], sizeof(PairOutput)), 0)
            << "contact " << c << " step " << step;
        ASSERT_TRUE(same_bits(paired[c], alone[c])) << "contact " << c << " step " << step;
        ASSERT_TRUE(same_bits(paired[c], single[c])) << "contact " << c << " step " << step;
        ASSERT_EQ(std::memcmp(&out_paired[c].force, &composed[c].force, sizeof(Vec3)), 0)
            << "contact " << c << " step " << step;
        // The moment -n x T as the one-contact path forms it (pair_driver.cpp):
        // the same value, a zero's sign aside.
        const Vec3 m = out_paired[c].moment, expect = -cross(normal[c], composed[c].tangential);
        ASSERT_TRUE(m.x == expect.x && m.y == expect.y && m.z == expect.z) << "contact " << c << " step " << step;
      }
    }
    for (int c = 0; c < n; ++c) visit(c, alone[c]);
  }
}

}  // namespace drumdem::test
