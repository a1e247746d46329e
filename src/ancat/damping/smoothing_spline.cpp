#include "ancat/damping/smoothing_spline.hpp"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Dense>

namespace ancat::damping {

namespace {

/// Q (n × (n−2)) and R ((n−2) × (n−2)) of Reinsch's algorithm for sites x.
void reinsch_matrices(const std::vector<double>& x, Eigen::MatrixXd& q, Eigen::MatrixXd& r) {
  const auto n = static_cast<Eigen::Index>(x.size());
  q = Eigen::MatrixXd::Zero(n, n - 2);
  r = Eigen::MatrixXd::Zero(n - 2, n - 2);
  for (Eigen::Index j = 1; j + 1 < n; ++j) {
    const double h0 = x[static_cast<std::size_t>(j)] - x[static_cast<std::size_t>(j - 1)];
    const double h1 = x[static_cast<std::size_t>(j + 1)] - x[static_cast<std::size_t>(j)];
    q(j - 1, j - 1) = 1.0 / h0;
    q(j, j - 1) = -1.0 / h0 - 1.0 / h1;
    q(j + 1, j - 1) = 1.0 / h1;
    r(j - 1, j - 1) = (h0 + h1) / 3.0;
    if (j + 1 < n - 1) r(j - 1, j) = r(j, j - 1) = h1 / 6.0;
  }
}

std::vector<double> checked_weights(const std::vector<double>& x, std::vector<double> weights) {
  if (weights.empty()) weights.assign(x.size(), 1.0);
  if (weights.size() != x.size()) throw std::invalid_argument("smoothing spline: one weight per data point");
  for (double w : weights)
    if (!(w > 0.0)) throw std::invalid_argument("smoothing spline: weights must be > 0");
  return weights;
}

}  // namespace

double SmoothingSpline::default_smoothing(const std::vector<double>& x, const std::vector<double>& weights) {
  if (x.size() <= 2) return 1.0;
  const std::vector<double> w = checked_weights(x, weights);
  Eigen::MatrixXd q, r;
  reinsch_matrices(x, q, r);
  const Eigen::VectorXd inverse_w =
      Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size())).cwiseInverse();
  const double trace_b = (q.transpose() * inverse_w.asDiagonal() * q).trace();
  return 1.0 / (1.0 + r.trace() / trace_b);
}

SmoothingSpline::SmoothingSpline(std::vector<double> x, std::vector<double> y, std::vector<double> weights,
                                 std::optional<double> smoothing)
    : x_(std::move(x)) {
  const std::size_t n = x_.size();
  if (n < 2 || y.size() != n)
    throw std::invalid_argument("smoothing spline: needs at least 2 points, one y per x");
  for (std::size_t i = 1; i < n; ++i)
    if (!(x_[i] > x_[i - 1])) throw std::invalid_argument("smoothing spline: sites must increase strictly");
  const std::vector<double> w = checked_weights(x_, std::move(weights));
  p_ = smoothing.value_or(default_smoothing(x_, w));
  if (!(p_ >= 0.0 && p_ <= 1.0)) throw std::invalid_argument("smoothing spline: p must be in [0, 1]");
  gamma_.assign(n, 0.0);
  if (n == 2) {  // a line through (or, weighted, between) the two points: with two points it is exact
    g_ = y;
    return;
  }
  Eigen::MatrixXd q, r;
  reinsch_matrices(x_, q, r);
  const Eigen::Map<const Eigen::VectorXd> values(y.data(), static_cast<Eigen::Index>(n));
  const Eigen::VectorXd inverse_w =
      Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(n)).cwiseInverse();
  const Eigen::MatrixXd system = p_ * r + (1.0 - p_) * (q.transpose() * inverse_w.asDiagonal() * q);
  const Eigen::VectorXd u = system.ldlt().solve(q.transpose() * values);
  const Eigen::VectorXd fitted = values - (1.0 - p_) * (inverse_w.asDiagonal() * (q * u));
  g_.assign(fitted.data(), fitted.data() + n);
  for (std::size_t i = 1; i + 1 < n; ++i) gamma_[i] = p_ * u(static_cast<Eigen::Index>(i - 1));
}

std::size_t SmoothingSpline::interval(double x) const {
  const auto upper = std::upper_bound(x_.begin(), x_.end(), x);
  const auto index = static_cast<std::size_t>(std::max<long>(0, upper - x_.begin() - 1));
  return std::min(index, x_.size() - 2);
}

double SmoothingSpline::operator()(double x) const {
  const std::size_t i = interval(x);
  const double h = x_[i + 1] - x_[i];
  if (x < x_.front()) {  // natural ends: the spline continues with its end slope
    const double slope = (g_[1] - g_[0]) / h - h * (2.0 * gamma_[0] + gamma_[1]) / 6.0;
    return g_[0] + slope * (x - x_.front());
  }
  if (x > x_.back()) {
    const double slope = (g_[i + 1] - g_[i]) / h + h * (gamma_[i] + 2.0 * gamma_[i + 1]) / 6.0;
    return g_[i + 1] + slope * (x - x_.back());
  }
  const double a = x - x_[i], b = x_[i + 1] - x;
  return (a * g_[i + 1] + b * g_[i]) / h -
         a * b / 6.0 * ((1.0 + a / h) * gamma_[i + 1] + (1.0 + b / h) * gamma_[i]);
}

double SmoothingSpline::second_derivative(double x) const {
  if (x <= x_.front() || x >= x_.back()) return x <= x_.front() ? gamma_.front() : gamma_.back();
  const std::size_t i = interval(x);
  const double h = x_[i + 1] - x_[i];
  return ((x - x_[i]) * gamma_[i + 1] + (x_[i + 1] - x) * gamma_[i]) / h;
}

}  // namespace ancat::damping
