#include "ancat/identification/rayleigh_fit.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <Eigen/Dense>
#include <boost/math/distributions/students_t.hpp>

namespace ancat::identification {

namespace {

/// A candidate fit with the given free coefficients (mask: α, β).
struct Candidate {
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  double rss = std::numeric_limits<double>::infinity();
  bool feasible = false;
};

Candidate solve(const Eigen::MatrixXd& a, const Eigen::VectorXd& z, const Eigen::VectorXd& w, bool use_alpha,
                bool use_beta) {
  Candidate c;
  std::vector<int> free;
  if (use_alpha) free.push_back(0);
  if (use_beta) free.push_back(1);
  if (!free.empty()) {
    Eigen::MatrixXd sub(a.rows(), static_cast<Eigen::Index>(free.size()));
    for (std::size_t k = 0; k < free.size(); ++k) sub.col(static_cast<Eigen::Index>(k)) = a.col(free[k]);
    const Eigen::VectorXd sw = w.cwiseSqrt();
    const Eigen::VectorXd solution = (sw.asDiagonal() * sub).colPivHouseholderQr().solve(sw.asDiagonal() * z);
    for (std::size_t k = 0; k < free.size(); ++k) c.x(free[k]) = solution(static_cast<Eigen::Index>(k));
  }
  c.feasible = c.x(0) >= 0.0 && c.x(1) >= 0.0;
  const Eigen::VectorXd r = z - a * c.x;
  c.rss = (w.array() * r.array().square()).sum();
  return c;
}

}  // namespace

RayleighFit fit_rayleigh(const std::vector<double>& frequency_hz, const std::vector<double>& damping_ratio,
                         const std::vector<double>& weights) {
  const std::size_t m = frequency_hz.size();
  if (m == 0 || damping_ratio.size() != m || (!weights.empty() && weights.size() != m))
    throw std::invalid_argument(
        "Rayleigh fit: need one damping ratio (and weight) per frequency, at least one");
  // Columns scaled to unit mean magnitude for conditioning: ζ = (α·s₁)·a₁ + (β·s₂)·a₂.
  Eigen::MatrixXd a(static_cast<Eigen::Index>(m), 2);
  Eigen::VectorXd z(static_cast<Eigen::Index>(m)), w(static_cast<Eigen::Index>(m));
  double s1 = 0.0, s2 = 0.0;
  for (std::size_t j = 0; j < m; ++j) {
    if (!(frequency_hz[j] > 0.0)) throw std::invalid_argument("Rayleigh fit: frequencies must be > 0");
    const double omega = 2.0 * std::numbers::pi * frequency_hz[j];
    a(static_cast<Eigen::Index>(j), 0) = 1.0 / (2.0 * omega);
    a(static_cast<Eigen::Index>(j), 1) = omega / 2.0;
    s1 += a(static_cast<Eigen::Index>(j), 0) / static_cast<double>(m);
    s2 += a(static_cast<Eigen::Index>(j), 1) / static_cast<double>(m);
    z(static_cast<Eigen::Index>(j)) = damping_ratio[j];
    w(static_cast<Eigen::Index>(j)) = weights.empty() ? 1.0 : weights[j];
    if (!(w(static_cast<Eigen::Index>(j)) > 0.0))
      throw std::invalid_argument("Rayleigh fit: weights must be > 0");
  }
  a.col(0) /= s1;
  a.col(1) /= s2;

  // Best feasible face, more free coefficients first (kept on ties): both (needs two distinct
  // frequencies), α only, β only, neither.
  bool distinct = false;
  for (double f : frequency_hz) distinct = distinct || f != frequency_hz.front();
  Candidate best;
  for (const auto& [use_alpha, use_beta] :
       {std::pair{true, true}, {true, false}, {false, true}, {false, false}}) {
    if (use_alpha && use_beta && !distinct) continue;
    const Candidate c = solve(a, z, w, use_alpha, use_beta);
    if (c.feasible && c.rss < best.rss * (1.0 - 1e-12)) best = c;
  }
  RayleighFit fit;
  fit.modes = static_cast<int>(m);
  fit.alpha_per_s = best.x(0) / s1;
  fit.beta_s = best.x(1) / s2;
  fit.alpha_at_bound = !(best.x(0) > 0.0);
  fit.beta_at_bound = !(best.x(1) > 0.0);
  fit.residual_rms = std::sqrt(best.rss / w.sum());
  std::vector<int> free;
  if (!fit.alpha_at_bound) free.push_back(0);
  if (!fit.beta_at_bound) free.push_back(1);
  const int p = static_cast<int>(free.size());
  const int dof = static_cast<int>(m) - p;
  if (p > 0 && dof > 0) {
    Eigen::MatrixXd sub(a.rows(), p);
    for (int k = 0; k < p; ++k) sub.col(k) = a.col(free[static_cast<std::size_t>(k)]);
    const Eigen::MatrixXd normal = sub.transpose() * w.asDiagonal() * sub;
    const Eigen::MatrixXd covariance = normal.inverse() * (best.rss / dof);
    const double t = boost::math::quantile(boost::math::students_t(dof), 0.975);
    for (int k = 0; k < p; ++k) {
      const double half = t * std::sqrt(std::max(0.0, covariance(k, k)));
      if (free[static_cast<std::size_t>(k)] == 0)
        fit.alpha_ci95 = half / s1;
      else
        fit.beta_ci95 = half / s2;
    }
  }
  return fit;
}

}  // namespace ancat::identification
