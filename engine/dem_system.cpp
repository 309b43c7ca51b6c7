#include "engine/dem_system.hpp"

#include <cassert>
#include <cmath>
#include <type_traits>

#include "engine/contact/geometry.hpp"

namespace repose::engine {
namespace {

// The two largest of a set of values (squared displacements [m^2]), as an OpenMP reduction.
struct TopTwo {
  double first = 0.0, second = 0.0;
  void add(double d) {
    if (d > first) {
      second = first;
      first = d;
    } else if (d > second) {
      second = d;
    }
  }
  void merge(const TopTwo& o) {
    add(o.first);
    add(o.second);
  }
};
#pragma omp declare reduction(top_two:TopTwo : omp_out.merge(omp_in))

}  // namespace

DemSystem::DemSystem(const DrumWalls& walls, const ContactTable& table, Vec3 gravity, double dt,
                     double skin, int threads)
    : walls_(walls),
      table_(table),
      gravity_(gravity),
      dt_(dt),
      skin_(skin),
      inv_length_(1.0 / walls.length_m),
      threads_(threads < 1 ? 1 : threads),
      schedule_(threads_) {
  assert(table.validate().empty());
}

void DemSystem::add_particle(Vec3 x, double radius, double density, Vec3 v, Vec3 w) {
  p_.add(x, radius, density, v, w);
  wall_history_.push_back({});
  wall_touch_.push_back(0);
}

void DemSystem::initialise() {
  rebuild();
  compute_forces(0.0);
}

DemState DemSystem::state() const {
  DemState s;
  s.position_m = p_.x;
  s.velocity_m_s = p_.v;
  s.angular_velocity_rad_s = p_.w;
  s.force_n = p_.f;
  s.torque_n_m = p_.t;
  s.radius_m = p_.r;
  s.id = p_.id;
  s.pair_springs = list_.springs();
  s.wall_springs = wall_history_;
  s.wall_touch = wall_touch_;
  return s;
}

void DemSystem::restore(const DemState& s, double density) {
  assert(state_error(s).empty() && p_.size() == 0);
  for (std::size_t i = 0; i < s.position_m.size(); ++i)
    add_particle(s.position_m[i], s.radius_m[i], density, s.velocity_m_s[i],
                 s.angular_velocity_rad_s[i]);
  p_.id = s.id;
  p_.f = s.force_n;
  p_.t = s.torque_n_m;
  wall_history_ = s.wall_springs;
  wall_touch_ = s.wall_touch;
  list_.set_springs(s.position_m.size(), s.pair_springs);
  rebuild();  // carries the springs (and the forces, with the particles) into the new list
}

void DemSystem::step() {
  const std::size_t n = p_.size();
  const double h = 0.5 * dt_;
  Vec3* x = p_.x.data();
  Vec3* v = p_.v.data();
  Vec3* w = p_.w.data();
  const Vec3* f = p_.f.data();
  const Vec3* t = p_.t.data();
  const double* inv_m = p_.inv_m.data();
  const double* inv_i = p_.inv_i.data();
  const Vec3* x0 = x_at_build_.data();
  PairMember* member = members_.data();
  PairReach* reach = reach_.data();
  const double* r = p_.r.data();
  const double dt = dt_;
  const int threads = threads_;
  // A pair outside the list was at least r_i + r_j + skin apart at the build, so it can touch
  // only once |dx_i| + |dx_j| > skin: the two largest displacements since the build decide.
  // Compiled with and without the AVX-512 walk's records (a test per particle cost 2-3 %).
  auto drift = [&](auto with_reach) {
    TopTwo top;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(top_two : top)
    for (std::size_t i = 0; i < n; ++i) {
      v[i] += (h * inv_m[i]) * f[i];
      w[i] += (h * inv_i[i]) * t[i];
      member[i].v = v[i], member[i].w = w[i];
      x[i] += dt * v[i];
      if constexpr (decltype(with_reach)::value) reach[i] = PairReach{x[i].x, x[i].y, x[i].z, r[i]};
      top.add(norm2(x[i] - x0[i]));
    }
    return top;
  };
  const TopTwo top = reach_.empty() ? drift(std::false_type{}) : drift(std::true_type{});
  if (std::sqrt(top.first) + std::sqrt(top.second) > skin_) rebuild();
  compute_forces(h);
  time_ += dt_;
  ++steps_;
}

}  // namespace repose::engine
