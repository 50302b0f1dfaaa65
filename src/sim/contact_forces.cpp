#include "sim/contact_forces.hpp"

#include <algorithm>
#include <cmath>

#include "boundary/drum.hpp"
#include "boundary/drum_shape.hpp"
#include "contact/pair_driver.hpp"
#include "core/periodic.hpp"
#include "neighbor/verlet.hpp"
#include "sim/drum_slots.hpp"
#include "sim/step.hpp"

namespace drumdem {
namespace {

// One evaluated pair slot: the force on i and the moment -n x T, as the
// step stores them in its PairOutput, with the geometry.
struct PairResult {
  bool touching = false;
  PairContact contact;
  Vec3 force, moment;
  Vec3 rolling;  // rolling torque on i (j gets the opposite)
};

// One evaluated surface contact, with what the step adds to the particle.
struct SurfaceResult {
  bool touching = false;
  WallContact contact;
  Vec3 force, torque;     // on the particle
  Vec3 load;              // on the drum (0 for a plane wall)
  double axial_torque = 0.0;
  Vec3 rolling;  // rolling torque on the particle (in torque already)
};

}  // namespace

struct ContactEvaluator::Impl {
  const Model& model;
  const State& state;
  const Particles* p = nullptr;  // the particles the next step's forces see
  const PairList* list = nullptr;
  bool own_list = false;         // list is the state's: its slots hold the histories
  Particles wrapped;             // a stale list: the particles as the rebuild wraps them
  PairList fresh;                // and the list it builds
  PeriodicImage image;
  double dt;
  double drum_speed = 0.0;
  bool rolling = false;  // some pair resists rolling (contact/rolling_law.hpp)

  Impl(const Model& m, const State& s)
      : model(m), state(s),
        image(m.domain.periodic, {m.domain.length().x, m.domain.length().y, m.domain.length().z}),
        dt(m.time_step) {
    const size_t n = s.particles.size();
    const PairList& L = s.pairs;
    const int64_t block = force_block_for(m, s);  // as the next step's (sim/step.cpp)
    const bool usable = !s.pair_list_stale && L.start.size() == n + 1 && L.reverse_start.size() == n + 1 &&
                        L.contact.size() == L.partner.size() && !L.history.empty();
    if (usable && L.force_block == block) {
      p = &s.particles;
      list = &L;
      own_list = true;
    } else if (usable) {  // the next step first indexes the list for its blocks
      fresh = L;
      fresh.force_block = block;
      refresh_pair_index(fresh, n);
      p = &s.particles;
      list = &fresh;
      own_list = true;
    } else {
      wrapped = s.particles;
      fresh.force_block = block;
      build_pair_list(model, wrapped, fresh);
      p = &wrapped;
      list = &fresh;
    }
    if (m.drum) drum_speed = drum_speed_at(m, *m.drum, s.time);
    rolling = has_rolling(m);
  }

  // The contact of a slot into particle k's sums, as the step adds it
  // (contact/pair_driver.hpp): k its owner, or its partner.
  void add(Vec3& f, Vec3& t, int32_t k, const PairResult& r, bool partner) const {
    const PairOutput o{r.force, r.moment, r.rolling};
    const double radius = p->radius[k];
    if (rolling)
      partner ? add_to_partner<true>(f, t, radius, o) : add_to_owner<true>(f, t, radius, o);
    else
      partner ? add_to_partner<false>(f, t, radius, o) : add_to_owner<false>(f, t, radius, o);
  }
  void add_owner(Vec3& f, Vec3& t, int32_t i, const PairResult& r) const { add(f, t, i, r, false); }
  void add_partner(Vec3& f, Vec3& t, int32_t j, const PairResult& r) const { add(f, t, j, r, true); }

  // Whether the next step finds the contact of slot sl (pair i, j) open when
  // it begins (else it opens during the step, and is summed after the
  // block's others).
  bool open_at_start(int64_t sl, int32_t i, int32_t j) const {
    if (own_list) return list->open(sl);
    const PairList& L = state.pairs;
    if (L.start.size() != p->size() + 1 || L.contact.size() != L.partner.size()) return false;
    const int64_t k = L.find(i, j);
    return k >= 0 && L.open(k);
  }

  // History of the pair (i, j) in list slot sl, as the next step reads it.
  ContactHistory history(int64_t sl, int32_t i, int32_t j) const {
    if (own_list) return list->open(sl) ? list->history_of(sl) : ContactHistory{};
    const PairList& L = state.pairs;
    if (L.start.size() != p->size() + 1 || L.contact.size() != L.partner.size()) return {};
    const int64_t k = L.find(i, j);
    return k >= 0 && L.open(k) ? L.history_of(k) : ContactHistory{};
  }

  // The pair driver (contact/pair_driver.hpp) for one slot (i < j), on a copy of the history.
  PairResult pair(int32_t i, int32_t j, int64_t sl) const {
    const Particles& q = *p;
    PairResult r;
    PairContact& c = r.contact;
    c.i = i;
    c.j = j;
    const double xi = q.x[i], yi = q.y[i], zi = q.z[i], ri = q.radius[i], mass_i = q.mass[i];
    const double rawx = q.x[j] - xi, rawy = q.y[j] - yi, rawz = q.z[j] - zi;
    const double dx = image.fold(0, rawx), dy = image.fold(1, rawy), dz = image.fold(2, rawz);
    const double d2 = dx * dx + dy * dy + dz * dz, rj = q.radius[j], rsum = ri + rj;
    c.distance = std::sqrt(d2);
    c.overlap = rsum - c.distance;
    c.crosses_box = dx != rawx || dy != rawy || dz != rawz;
    const PairParams& pp = model.pair(q.material[i], q.material[j]);
    ContactHistory h = sl >= 0 ? history(sl, i, j) : ContactHistory{};
    // Apart: no contact, unless an adhesive law holds an open one beyond touching.
    if (d2 >= rsum * rsum && !(pp.beyond_contact && h.max_overlap != 0.0)) {
      c.normal = c.distance > 0.0 ? (1.0 / c.distance) * Vec3{dx, dy, dz} : Vec3{};
      return r;
    }
    const double d = c.distance, inv_d = 1.0 / d;
    const Vec3 nrm{dx * inv_d, dy * inv_d, dz * inv_d};
    c.normal = nrm;
    ContactGeometry geo;
    geo.normal = nrm;
    geo.overlap = rsum - d;
    geo.relative_velocity = q.velocity(i) - q.velocity(j) + cross(ri * q.spin(i) + rj * q.spin(j), nrm);
    geo.effective_radius = ri * rj / rsum;
    geo.effective_mass = mass_i * q.mass[j] / (mass_i + q.mass[j]);
    if (pp.laws.rolling != 0) {
      geo.relative_spin = q.spin(i) - q.spin(j);
      geo.rolling_inertia = pair_rolling_inertia(mass_i, ri, q.inv_inertia[i], q.mass[j], rj, q.inv_inertia[j]);
    }
    if (q.fixed(i) || q.fixed(j)) {  // a wall bead: as the step (boundary/wall_layer.hpp)
      if (q.fixed(i) && q.fixed(j)) return r;
      const int32_t f = q.fixed(i) ? j : i;
      geo.effective_mass = q.mass[f];
      geo.rolling_inertia = wall_rolling_inertia(q.mass[f], q.radius[f], q.inv_inertia[f]);
    }
    const ContactForce cf = contact_force(pp, geo, dt, h);
    r.touching = cf.open;
    r.force = cf.force;
    r.moment = -cross(nrm, cf.tangential);
    r.rolling = cf.rolling;
    c.normal_force = cf.normal;
    c.tangential = -1.0 * cf.tangential;
    return r;
  }

  // A surface contact through the kernel (R* = r, m* = m), as boundary/plane_wall.cpp
  // and boundary/drum.cpp evaluate it.
  SurfaceResult surface(int32_t i, int32_t wall, const PairParams& pp, Vec3 n, double overlap, Vec3 v_wall,
                        const ContactHistory* stored, double wall_spin = 0.0) const {
    const Particles& q = *p;
    SurfaceResult r;
    WallContact& c = r.contact;
    c.particle = i;
    c.wall = wall;
    c.normal = n;
    c.overlap = overlap;
    const double rad = q.radius[i];
    c.point = q.position(i) + (rad - overlap) * n;  // on the surface
    if (overlap <= 0.0 && !(pp.beyond_contact && stored && stored->max_overlap != 0.0)) return r;
    ContactGeometry g;
    g.normal = n;
    g.overlap = overlap;
    g.relative_velocity = q.velocity(i) + rad * cross(q.spin(i), n) - v_wall;
    g.effective_radius = rad;
    g.effective_mass = q.mass[i];
    if (pp.laws.rolling != 0) {  // the surface turns at wall_spin about z
      g.relative_spin = q.spin(i) - Vec3{0.0, 0.0, wall_spin};
      g.rolling_inertia = wall_rolling_inertia(q.mass[i], rad, q.inv_inertia[i]);
    }
    ContactHistory h = stored ? *stored : ContactHistory{};
    const ContactForce cf = contact_force(pp, g, dt, h);
    r.touching = cf.open;
    r.force = cf.force;
    r.torque = -rad * cross(n, cf.tangential);
    if (pp.laws.rolling != 0) {
      r.torque += cf.rolling;
      r.rolling = cf.rolling;
    }
    c.normal_force = cf.normal;
    c.tangential = -1.0 * cf.tangential;
    return r;
  }

  SurfaceResult plane(int32_t i, int32_t w) const {
    const Particles& q = *p;
    const PlaneWall& wall = model.walls[w];
    const Vec3 on_plane = wall.point + state.time * wall.velocity;
    const double overlap = q.radius[i] - dot(q.position(i) - on_plane, wall.normal);
    const size_t k = static_cast<size_t>(w) * q.size() + i;
    const ContactHistory* h = k < state.wall_history.size() ? &state.wall_history[k] : nullptr;
    return surface(i, w, model.pair(q.material[i], wall.material), -wall.normal, overlap, wall.velocity, h);
  }

  // Drum surface k (drum_wall, drum_lower_cap, drum_upper_cap) of boundary/drum.cpp.
  SurfaceResult drum(int32_t i, int k) const {
    const Particles& q = *p;
    const Drum& d = *model.drum;
    const double r = q.radius[i];
    const double dx = q.x[i] - d.centre_x, dy = q.y[i] - d.centre_y;
    const ContactHistory* kept =
        drum_histories(state, static_cast<size_t>(i), drum_slots(d));  // null: away from the drum
    const ContactHistory* h = kept ? kept + k : nullptr;
    const int32_t index = drum_wall_index(model) + drum_surface_number(k);
    const int mi = q.material[i];
    SurfaceResult res;
    Vec3 arm;
    if ((k == drum_wall && d.facets > 0) || k == drum_facet_odd || k == drum_facet_last || k == drum_lifter) {
      const ShapeContact g = k == drum_lifter ? lifter_contact(d, state.drum_angle, dx, dy, r)
                                              : facet_contact(d, state.drum_angle, k, dx, dy, r);
      if (!g.candidate) return res;
      const Vec3 v_wall{-drum_speed * g.arm.y, drum_speed * g.arm.x, 0.0};
      res = surface(i, index, model.pair(mi, d.material), g.normal, g.overlap, v_wall, h, drum_speed);
      if (res.touching) {  // the whole reaction has a moment (boundary/drum.cpp)
        res.load = -1.0 * res.force;
        res.axial_torque = -(g.arm.x * res.force.y - g.arm.y * res.force.x);
        if (model.pair(mi, d.material).laws.rolling != 0) res.axial_torque -= res.rolling.z;
      }
      return res;
    }
    if (k == drum_wall) {
      const double rho2 = dx * dx + dy * dy, reach = d.radius - r;
      const double rho = std::sqrt(rho2);
      const Vec3 n = rho > 0.0 ? Vec3{dx / rho, dy / rho, 0.0} : Vec3{1.0, 0.0, 0.0};
      arm = {d.radius * n.x, d.radius * n.y, 0.0};
      const Vec3 v_wall{-drum_speed * arm.y, drum_speed * arm.x, 0.0};
      // The step evaluates the wall once rho > R - r (boundary/drum.cpp).
      const bool reached = rho2 > reach * reach || reach < 0.0;
      res = surface(i, index, model.pair(mi, d.material), n, rho + r - d.radius, v_wall, h, drum_speed);
      const bool held = model.pair(mi, d.material).beyond_contact && h && h->max_overlap != 0.0;  // adhesion
      if (!reached && !held) res = SurfaceResult{false, res.contact, {}, {}, {}, 0.0, {}};
    } else {
      const bool lower = k == drum_lower_cap;
      const double gap = lower ? q.z[i] - d.z_min : d.z_min + d.length - q.z[i];
      arm = {dx, dy, 0.0};
      const Vec3 v_cap{-drum_speed * dy, drum_speed * dx, 0.0};
      const Vec3 n{0.0, 0.0, lower ? -1.0 : 1.0};
      res =
          surface(i, index, model.pair(mi, d.cap_material), n, r - gap, v_cap, h, drum_speed);  // touching iff gap < r
    }
    if (res.touching) {
      res.load = -1.0 * res.force;
      // Torque about the axis of the reaction at the contact point; only the
      // tangential force on the drum has a moment (boundary/drum.cpp).
      const Vec3 t_drum = -1.0 * res.contact.tangential;
      res.axial_torque = arm.x * t_drum.y - arm.y * t_drum.x;
      const int wall_material = k == drum_wall ? d.material : d.cap_material;
      if (model.pair(mi, wall_material).laws.rolling != 0) res.axial_torque -= res.rolling.z;
    }
    return res;
  }

  // Walls and drum of particle i in the step's order, added to f and m (and the drum load).
  void surfaces(int32_t i, Vec3& f, Vec3& m, std::vector<WallContact>* out, Vec3* load, double* axial) const {
    if (p->fixed(i)) return;  // a wall bead touches the bed only
    Vec3 fw, mw, l;
    double a = 0.0;
    const auto add = [&](const SurfaceResult& r) {
      if (!r.touching) return;
      fw += r.force;
      mw += r.torque;
      if (out) out->push_back(r.contact);
    };
    for (size_t w = 0; w < model.walls.size(); ++w) add(plane(i, static_cast<int32_t>(w)));
    int slots[max_drum_slots];
    const int n_slots = model.drum ? drum_slot_order(model, *model.drum, slots) : 0;
    for (int s = 0; s < n_slots; ++s) {
      const SurfaceResult r = drum(i, slots[s]);
      add(r);
      if (r.touching) {
        l.x -= r.force.x; l.y -= r.force.y; l.z -= r.force.z;
        a += r.axial_torque;
      }
    }
    f += fw;
    m += mw;
    if (load) *load += l;
    if (axial) *axial += a;
  }
};

ContactEvaluator::ContactEvaluator(const Model& model, const State& state)
    : impl_(std::make_unique<Impl>(model, state)) {}
ContactEvaluator::~ContactEvaluator() = default;

ContactForces ContactEvaluator::all() const {
  const Impl& e = *impl_;
  const Particles& q = *e.p;
  const PairList& L = *e.list;
  const size_t n = q.size();
  ContactForces out;
  out.force.assign(n, Vec3{});
  out.torque.assign(n, Vec3{});
  std::vector<PairResult> slot(L.partner.size());
  std::vector<uint8_t> started(L.partner.size());
  for (size_t i = 0; i < n; ++i)
    for (int64_t sl = L.start[i]; sl < L.start[i + 1]; ++sl) {
      slot[sl] = e.pair(static_cast<int32_t>(i), L.partner[sl], sl);
      started[sl] = e.open_at_start(sl, static_cast<int32_t>(i), L.partner[sl]);
      if (slot[sl].touching) out.pairs.push_back(slot[sl].contact);
    }
  // The step's sums (contact/pair_driver.hpp): each block's contacts in slot
  // order, those open at the start first, then those opening; then the
  // contacts with earlier blocks in reverse-index order; then walls and drum.
  for (const bool first : {true, false})
    for (size_t i = 0; i < n; ++i) {
      const int64_t end = L.block_end(static_cast<int64_t>(i), static_cast<int64_t>(n));
      for (int64_t sl = L.start[i]; sl < L.start[i + 1]; ++sl) {
        if (!slot[sl].touching || (started[sl] != 0) != first) continue;
        const int32_t j = L.partner[sl];
        e.add_owner(out.force[i], out.torque[i], static_cast<int32_t>(i), slot[sl]);
        if (j < end) e.add_partner(out.force[j], out.torque[j], j, slot[sl]);
      }
    }
  for (size_t i = 0; i < n; ++i) {
    Vec3 f = out.force[i], m = out.torque[i];
    for (int64_t r = L.reverse_start[i]; r < L.reverse_start[i + 1]; ++r) {
      const PairResult& s = slot[L.reverse_slot[r]];
      if (s.touching) e.add_partner(f, m, static_cast<int32_t>(i), s);
    }
    e.surfaces(static_cast<int32_t>(i), f, m, &out.walls, &out.drum_force, &out.drum_axial_torque);
    out.force[i] = f;
    out.torque[i] = m;
  }
  // The wall beads' loads on the drum, as the step's: minus what their
  // contacts give the bed particles (sim/step.cpp: wall_bead_load).
  if (e.model.drum)
    for (size_t i = 0; i < n; ++i) {
      if (!q.fixed(i)) continue;
      const auto on_partner = [&](int64_t j, Vec3 force, double moment_z) {
        const double dx = q.x[j] - e.model.drum->centre_x, dy = q.y[j] - e.model.drum->centre_y;
        out.drum_force -= force;
        out.drum_axial_torque -= dx * force.y - dy * force.x + moment_z;
      };
      for (int64_t sl = L.start[i]; sl < L.start[i + 1]; ++sl)
        on_partner(L.partner[sl], -1.0 * slot[sl].force,
                   q.radius[L.partner[sl]] * slot[sl].moment.z - slot[sl].rolling.z);
      for (int64_t r = L.reverse_start[i]; r < L.reverse_start[i + 1]; ++r) {
        const int64_t sl = L.reverse_slot[r];
        if (!slot[sl].touching) continue;
        const int64_t j = std::upper_bound(L.start.begin(), L.start.end(), sl) - L.start.begin() - 1;
        on_partner(j, slot[sl].force, q.radius[j] * slot[sl].moment.z + slot[sl].rolling.z);
      }
    }
  return out;
}

PairContact ContactEvaluator::pair(int32_t a, int32_t b) const {
  const Impl& e = *impl_;
  const int32_t i = std::min(a, b), j = std::max(a, b);
  const int64_t sl = e.list->find(i, j);
  PairContact c = e.pair(i, j, sl).contact;
  if (sl < 0) c.normal_force = 0.0, c.tangential = Vec3{};  // not listed: farther apart than the skin
  if (a > b) {
    std::swap(c.i, c.j);
    c.normal = -1.0 * c.normal;
    c.tangential = -1.0 * c.tangential;
  }
  return c;
}

WallContact ContactEvaluator::wall(int32_t i, int32_t w) const {
  const Impl& e = *impl_;
  const int32_t drum0 = drum_wall_index(e.model);
  if (w < drum0) return e.plane(i, w).contact;
  return e.drum(i, w - drum0 == 3 ? drum_lifter : w - drum0).contact;
}

void ContactEvaluator::particle(int32_t i, Vec3& force, Vec3& torque) const {
  const Impl& e = *impl_;
  const PairList& L = *e.list;
  Vec3 f, m;
  // Its block's contacts, as the step sums them (ContactEvaluator::all):
  // in slot order, those open at the start first, then those opening.
  const int64_t block = std::max<int64_t>(1, L.force_block), first_of_block = i - i % block;
  for (const bool first : {true, false})
    for (int64_t o = first_of_block; o <= i; ++o)
      for (int64_t sl = L.start[o]; sl < L.start[o + 1]; ++sl) {
        const int32_t j = L.partner[sl];
        if (o != i && j != i) continue;
        if (e.open_at_start(sl, static_cast<int32_t>(o), j) != first) continue;
        if (o == i) {
          const PairResult r = e.pair(i, j, sl);
          if (r.touching) e.add_owner(f, m, i, r);
        } else {
          const PairResult r = e.pair(static_cast<int32_t>(o), i, sl);
          if (r.touching) e.add_partner(f, m, i, r);
        }
      }
  // Then the contacts with earlier blocks, in reverse-index order.
  for (int64_t q = L.reverse_start[i]; q < L.reverse_start[i + 1]; ++q) {
    const int64_t sl = L.reverse_slot[q];
    // The slot's owner: the particle whose range holds sl.
    const auto it = std::upper_bound(L.start.begin(), L.start.end(), sl);
    const int32_t owner = static_cast<int32_t>(it - L.start.begin() - 1);
    const PairResult r = e.pair(owner, i, sl);
    if (r.touching) e.add_partner(f, m, i, r);
  }
  e.surfaces(i, f, m, nullptr, nullptr, nullptr);
  force = f;
  torque = m;
}

}  // namespace drumdem
