#pragma once
/// \file
/// Cubic smoothing spline with MATLAB csaps' definition (de Boor, A Practical Guide to Splines,
/// routine SMOOTH; methods.md §5): s minimises
///   p·Σ w_i·(y_i − s(x_i))² + (1 − p)·∫ s''(x)² dx   over [x_1, x_n],  p ∈ [0, 1],
/// so p = 1 gives the natural cubic interpolant and p = 0 the weighted least-squares line. Solved
/// in Reinsch's form (Green & Silverman, Nonparametric Regression, 1994, §2.3): with the knot
/// spacing h_i, the second-difference matrix Q and the tridiagonal R,
///   (p·R + (1 − p)·Qᵀ·W⁻¹·Q)·u = Qᵀ·y,  γ = p·u,  g = y − (1 − p)·W⁻¹·Q·u,
/// g the fitted values and γ the second derivatives at the knots (zero at both ends). Default p as
/// csaps: p = 1/(1 + tr(R)/tr(QᵀW⁻¹Q)), i.e. 1/(1 + h³/9) for uniform spacing h. Beyond the end
/// knots the spline continues as its end line (natural end conditions).

#include <optional>
#include <vector>

namespace ancat::damping {

/// A fitted cubic smoothing spline.
class SmoothingSpline {
 public:
  /// Fits the data (x strictly increasing, at least 2 points); weights w_i > 0 (default 1);
  /// smoothing p ∈ [0, 1] (default: csaps' rule). Throws std::invalid_argument on bad data.
  SmoothingSpline(std::vector<double> x, std::vector<double> y, std::vector<double> weights = {},
                  std::optional<double> smoothing = std::nullopt);

  /// Value s(x).
  double operator()(double x) const;
  /// Second derivative s''(x).
  double second_derivative(double x) const;
  /// The smoothing parameter p used.
  double smoothing() const { return p_; }
  /// Fitted values g_i = s(x_i) at the data sites.
  const std::vector<double>& fitted() const { return g_; }
  /// Second derivatives γ_i at the data sites.
  const std::vector<double>& knot_second_derivatives() const { return gamma_; }
  /// csaps' default p for sites x and weights w (1 for n ≤ 2).
  static double default_smoothing(const std::vector<double>& x, const std::vector<double>& weights);

 private:
  std::size_t interval(double x) const;
  std::vector<double> x_, g_, gamma_;
  double p_ = 1.0;
};

}  // namespace ancat::damping
