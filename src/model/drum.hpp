// The rotating drum (thesis 3.2, B.1, B.2.2): a cylinder whose axis is
// parallel to z through (centre_x, centre_y), turning at a scheduled speed.
// Read-only during a stage; the drum's angle lives in the state.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace drumdem {

// Drum speed against stage time: piecewise linear through (time, speed)
// points; before the first point the first speed, after the last the last.
// A step is two points at the same time; a ramp two points apart.
struct SpeedSchedule {
  struct Point {
    double time;   // s from the start of the stage
    double speed;  // rad/s, positive counter-clockwise seen from +z
  };
  std::vector<Point> points{{0.0, 0.0}};

  double speed_at(double t) const {
    if (t <= points.front().time) return points.front().speed;
    for (size_t k = 1; k < points.size(); ++k)
      if (t < points[k].time) {
        const Point &a = points[k - 1], &b = points[k];
        return b.time > a.time ? a.speed + (b.speed - a.speed) * (t - a.time) / (b.time - a.time) : b.speed;
      }
    return points.back().speed;
  }
};

enum class DrumEnds {
  periodic,  // the thesis's 3D slice: z periodic over the drum length (also 2D)
  caps,      // flat end caps at z_min and z_min + length, turning with the drum
};

// Lifters: straight bars along the axis, fixed to the wall (boundary/drum_shape.hpp).
struct Lifters {
  int count = 0;        // 0: none; spaced evenly round the wall
  double height = 0.0;  // m, from the wall inwards along the bar
  double width = 0.0;   // m, across the bar
  double angle = 0.0;   // rad, lean from the radial line (+: tip turned anticlockwise)
  double offset = 0.0;  // rad, angular position of lifter 0's foot at drum angle 0
};

// A layer of beads fixed to the wall (boundary/wall_layer.hpp): rough-wall
// spheres that turn with the drum. Their particles are the state's last
// ids, first_id onwards (site k is particle id first_id + k), with
// inv_mass = inv_inertia = 0 (Particles::fixed); the sites are their
// centres at drum angle 0, relative to the axis in x and y.
struct WallLayer {
  double radius = 0.0;          // bead radius, m
  int material = 0;             // index into Model::materials
  int32_t first_id = 0;         // particle id of site 0
  std::vector<double> x, y, z;  // site centres at drum angle 0: x, y from the axis, z absolute, m
  size_t size() const { return x.size(); }
};

struct Drum {
  double centre_x = 0.0, centre_y = 0.0;  // axis position, m
  double radius = 0.0;                    // inner radius, m
  double length = 0.0;                    // axial length, m (3D)
  double z_min = 0.0;                     // axial start, m
  DrumEnds ends = DrumEnds::periodic;
  int material = 0;                       // wall material (index into Model::materials)
  int cap_material = 0;                   // end caps' material
  SpeedSchedule speed;                    // rad/s against stage time
  int facets = 0;                         // 0: a cylinder; N >= 3: an N-sided prism, radius its inscribed radius
  Lifters lifters;                        // of `material`
  WallLayer wall_layer;                   // empty: a smooth wall
};

// Contact histories a particle keeps with the drum: wall and two caps; a
// prism or lifters add three (boundary/drum.hpp: DrumContact).
inline int drum_slots(const Drum& d) { return d.facets > 0 || d.lifters.count > 0 ? 6 : 3; }

}  // namespace drumdem
