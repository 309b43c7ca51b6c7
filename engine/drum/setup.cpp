#include "engine/drum/setup.hpp"

#include <algorithm>
#include <cmath>

namespace repose::engine {

double omega_of(const DrumSpec& s) {
  return s.rpm * 2.0 * M_PI / 60.0;
}

ContactTable contact_table(const DrumSpec& s, double mu_s, double mu_r) {
  double e_pp = s.youngs_modulus_pa, g_pp = s.shear_modulus_pa;
  double e_pw = e_pp, g_pw = g_pp;
  if (s.modulus_convention == ModulusConvention::kPhysical) {
    const double nu = s.poisson_ratio;
    e_pp = s.youngs_modulus_pa / (2.0 * (1.0 - nu * nu));
    g_pp = s.shear_modulus_pa / (2.0 * (2.0 - nu));
    e_pw = 2.0 * e_pp;  // a rigid wall: only the particle deforms
    g_pw = 2.0 * g_pp;
  }
  ContactTable t;
  auto kind = [&s](double e_star, double g_star, double mu_s, double mu_r) {
    return contact_params(e_star, g_star, s.restitution, s.tangential_damping,
                          s.rolling_damping_kg_s, mu_s, mu_r);
  };
  t.particle = kind(e_pp, g_pp, mu_s, mu_r);
  t.cylinder = kind(e_pw, g_pw, s.cylinder_mu_s, s.cylinder_mu_r);
  t.end_wall = kind(e_pw, g_pw, s.end_wall_mu_s, s.end_wall_mu_r);
  return t;
}

DrumWalls walls_of(const DrumSpec& s, double omega) {
  DrumWalls w;
  w.radius_m = 0.5 * s.drum_diameter_m;
  w.length_m = s.drum_length_m;
  w.periodic_axial = s.periodic_axial;
  w.omega_rad_s = omega;
  return w;
}

double skin_of(const SizeDistribution& psd) {
  return 1.1 * psd.min_radius();
}

ContactTable settling_contact_table(const DrumSpec& s) {
  ContactTable table = contact_table(s, s.settle_mu_s, s.settle_mu_r);
  for (ContactParams* p : {&table.particle, &table.cylinder, &table.end_wall})
    p->gamma_t = std::max(p->gamma_t, p->gamma_n);
  return table;
}

DemSystem drum_system(const DrumSpec& spec, double omega, const ContactTable& table,
                      const std::vector<Vec3>& x, const std::vector<double>& r, double density,
                      const SizeDistribution& psd, double dt, int threads) {
  DemSystem sys(walls_of(spec, omega), table, Vec3{0, 0, -spec.gravity_m_s2}, dt, skin_of(psd),
                threads);
  for (std::size_t i = 0; i < r.size(); ++i) sys.add_particle(x[i], r[i], density);
  sys.set_sort_interval(kSortInterval);
  sys.initialise();
  return sys;
}

DemSystem rotating_system(const DrumSpec& spec, const SettledBed& bed, const SizeDistribution& psd,
                          double dt, int threads) {
  return drum_system(spec, omega_of(spec), contact_table(spec, spec.mu_s, spec.mu_r),
                     bed.position_m, bed.radius_m, bed.particle_density_kg_m3, psd, dt, threads);
}

DemSystem rotating_system(const DrumSpec& spec, const FlowState& flow, const SizeDistribution& psd,
                          double dt, int threads) {
  DemSystem sys(walls_of(spec, omega_of(spec)), contact_table(spec, spec.mu_s, spec.mu_r),
                Vec3{0, 0, -spec.gravity_m_s2}, dt, skin_of(psd), threads);
  sys.set_sort_interval(kSortInterval);
  sys.restore(flow.dem, flow.particle_density_kg_m3);
  return sys;
}

}  // namespace repose::engine
