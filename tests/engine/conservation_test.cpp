// Conservation laws of the integrator and contact forces: energy with e = 1 and no friction;
// linear and angular momentum with friction and rolling resistance (no walls, no gravity).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/dem_system.hpp"
#include "free_space.hpp"

namespace repose::engine {
namespace {

// A loose cloud of n spheres with random velocities and spins in a cube of side `box`.
void add_cloud(DemSystem& sys, int n, double box, unsigned seed, double speed, double r = 1e-3) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  int added = 0;
  while (added < n) {
    const Vec3 x{u(rng) * box, u(rng) * box, u(rng) * box};
    bool free = true;
    for (const Vec3& y : sys.particles().x) free = free && norm(x - y) > 2.05 * r;
    if (!free) continue;
    sys.add_particle(x, r * (0.8 + 0.4 * (u(rng) + 0.5)), testing::kDensity,
                     speed * Vec3{u(rng), u(rng), u(rng)},
                     (100 * speed) * Vec3{u(rng), u(rng), u(rng)});
    ++added;
  }
}

TEST(Conservation, EnergyWithElasticFrictionlessContacts) {
  ContactTable table;
  table.particle = testing::pp_params(1.0, 0.0, 0.0);
  table.end_wall = table.particle;
  table.cylinder = table.particle;
  const double dt = rayleigh_time(0.8e-3, testing::kDensity, 4e5, 0.4) * 0.05;
  DrumWalls can;  // a closed frictionless can: cylinder of radius 12 mm, plates 20 mm apart
  can.radius_m = 0.012;
  can.length_m = 0.02;
  DemSystem sys(can, table, Vec3{}, dt, 2e-4, 1);
  add_cloud(sys, 150, 0.014, 3, 0.6);
  sys.initialise();
  const double e0 = sys.kinetic_energy() + sys.elastic_energy();
  for (int s = 0; s < 40000; ++s) sys.step();
  const double e1 = sys.kinetic_energy() + sys.elastic_energy();
  EXPECT_GT(sys.rebuilds(), 1);
  EXPECT_NEAR(e1 / e0, 1.0, 1e-3);
}

TEST(Conservation, MomentumWithFrictionAndRolling) {
  ContactTable table;
  table.particle = testing::pp_params(0.5, 0.5, 0.3);
  const double dt = rayleigh_time(0.8e-3, testing::kDensity, 4e5, 0.4) * 0.2;
  DemSystem sys(testing::free_space(), table, Vec3{}, dt, 2e-4, 1);
  add_cloud(sys, 150, 0.015, 5, 1.0);
  sys.initialise();
  auto angular = [&sys]() {
    const auto& p = sys.particles();
    Vec3 l{};
    for (std::size_t i = 0; i < p.size(); ++i)
      l += p.m[i] * cross(p.x[i], p.v[i]) + (1.0 / p.inv_i[i]) * p.w[i];
    return l;
  };
  const Vec3 p0 = sys.momentum(), l0 = angular();
  const double e0 = sys.kinetic_energy();
  for (int s = 0; s < 10000; ++s) sys.step();
  const Vec3 p1 = sys.momentum(), l1 = angular();
  // Dissipation happened (so contacts were real), momentum did not change.
  EXPECT_LT(sys.kinetic_energy(), 0.99 * e0);
  const double scale_p = 150 * 2.7e-6 * 0.5, scale_l = scale_p * 0.015;
  EXPECT_LT(norm(p1 - p0), 1e-12 * scale_p);
  EXPECT_LT(norm(l1 - l0), 1e-9 * scale_l);
}

}  // namespace
}  // namespace repose::engine
