#include "model/design.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace repose::model {
namespace {

Observation point(const DesignBox& box, double u_rpm, double u_s, double u_r) {
  Observation o;
  o.drum_diameter_m = box.drum_diameter_m;
  o.froude = froude_from_rpm(box.rpm_lo + u_rpm * (box.rpm_hi - box.rpm_lo), box.drum_diameter_m);
  o.mu_s = box.mu_s_lo + u_s * (box.mu_s_hi - box.mu_s_lo);
  o.mu_r = box.mu_r_lo + u_r * (box.mu_r_hi - box.mu_r_lo);
  return o;
}

// Direction numbers for the first three Sobol dimensions (Joe & Kuo): dimension 1 is the van der
// Corput sequence; dimension 2 has polynomial x + 1 (s = 1, m = {1}); dimension 3 has
// x^2 + x + 1 (s = 2, a = 1, m = {1, 3}).
constexpr int kBits = 32;

std::array<std::uint32_t, kBits> directions(int dim) {
  std::array<std::uint32_t, kBits> v{};
  if (dim == 0) {
    for (int i = 0; i < kBits; ++i) v[i] = 1u << (31 - i);
    return v;
  }
  const int s = dim == 1 ? 1 : 2;
  const std::uint32_t a = dim == 1 ? 0 : 1;
  const std::uint32_t m[2] = {1, 3};
  for (int i = 0; i < s; ++i) v[i] = m[i] << (31 - i);
  for (int i = s; i < kBits; ++i) {
    v[i] = v[i - s] ^ (v[i - s] >> s);
    for (int k = 1; k < s; ++k)
      if ((a >> (s - 1 - k)) & 1u) v[i] ^= v[i - k];
  }
  return v;
}

}  // namespace

std::vector<Observation> paper_grid(double drum_diameter_m) {
  std::vector<Observation> out;
  out.reserve(1600);
  for (double rpm : {5.0, 10.0, 20.0, 30.0})
    for (int i = 1; i <= 20; ++i)
      for (int j = 1; j <= 20; ++j) {
        Observation o;
        o.drum_diameter_m = drum_diameter_m;
        o.froude = froude_from_rpm(rpm, drum_diameter_m);
        o.mu_s = 0.05 * i;
        o.mu_r = 0.05 * j;
        out.push_back(o);
      }
  return out;
}

std::vector<Observation> sobol_design(std::size_t n, const DesignBox& box, std::uint64_t seed) {
  std::array<std::array<std::uint32_t, kBits>, 3> v{directions(0), directions(1), directions(2)};
  std::array<std::uint32_t, 3> shift{0, 0, 0};
  if (seed != 0) {
    std::mt19937_64 rng(seed);
    for (auto& s : shift) s = static_cast<std::uint32_t>(rng());
  }
  std::array<std::uint32_t, 3> x{0, 0, 0};
  std::vector<Observation> out;
  out.reserve(n);
  for (std::size_t i = 1; i <= n; ++i) {
    // Gray-code order: flip the direction number of the lowest zero bit of i - 1.
    int c = 0;
    for (std::size_t k = i - 1; k & 1u; k >>= 1) ++c;
    double u[3];
    for (int d = 0; d < 3; ++d) {
      x[d] ^= v[d][c];
      u[d] = static_cast<double>(x[d] ^ shift[d]) / 4294967296.0;
    }
    out.push_back(point(box, u[0], u[1], u[2]));
  }
  return out;
}

std::vector<Observation> latin_hypercube(std::size_t n, const DesignBox& box, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::array<std::vector<double>, 3> cols;
  for (auto& col : cols) {
    col.resize(n);
    for (std::size_t i = 0; i < n; ++i) col[i] = (static_cast<double>(i) + unit(rng)) / n;
    std::shuffle(col.begin(), col.end(), rng);
  }
  std::vector<Observation> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(point(box, cols[0][i], cols[1][i], cols[2][i]));
  return out;
}

std::vector<Observation> adaptive_next(const Model& model, std::span<const Observation> candidates,
                                       std::size_t k, double noise_sd_deg) {
  if (!(noise_sd_deg > 0)) throw std::invalid_argument("adaptive_next: noise_sd_deg must be > 0");
  const Eigen::Index np = model.params.size();
  Eigen::MatrixXd cov = model.covariance;
  if (!cov.allFinite())
    throw std::invalid_argument("adaptive_next: model covariance is not finite");
  Eigen::MatrixXd grads(np, static_cast<Eigen::Index>(candidates.size()));
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    Eigen::VectorXd g(np);
    evaluate(model.form, std::span<const double>(model.params.data(), static_cast<std::size_t>(np)),
             candidates[i], std::span<double>(g.data(), static_cast<std::size_t>(np)));
    grads.col(static_cast<Eigen::Index>(i)) = g;
  }
  std::vector<bool> taken(candidates.size(), false);
  std::vector<Observation> out;
  const double s2 = noise_sd_deg * noise_sd_deg;
  for (std::size_t step = 0; step < k && step < candidates.size(); ++step) {
    const Eigen::MatrixXd cg = cov * grads;
    std::size_t best = candidates.size();
    double best_var = -1.0;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (taken[i]) continue;
      const double var =
          grads.col(static_cast<Eigen::Index>(i)).dot(cg.col(static_cast<Eigen::Index>(i)));
      if (var > best_var) {
        best_var = var;
        best = i;
      }
    }
    if (best == candidates.size()) break;
    taken[best] = true;
    out.push_back(candidates[best]);
    const Eigen::VectorXd c = cg.col(static_cast<Eigen::Index>(best));
    cov -= c * c.transpose() / (s2 + best_var);
  }
  return out;
}

}  // namespace repose::model
