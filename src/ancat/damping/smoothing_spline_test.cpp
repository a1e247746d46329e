#include "ancat/damping/smoothing_spline.hpp"

#include <cmath>
#include <random>

#include <algorithm>

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace ancat::damping {
namespace {

/// csaps' functional p·Σ w (y − s)² + (1 − p)·∫ s''², with the exact integral of the piecewise-
/// linear s'' given by the knot values: h/3·(γ_i² + γ_i·γ_{i+1} + γ_{i+1}²) per interval.
double functional(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& w,
                  double p, const std::vector<double>& g, const std::vector<double>& gamma) {
  double data = 0.0, roughness = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) data += w[i] * (y[i] - g[i]) * (y[i] - g[i]);
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    roughness += (x[i + 1] - x[i]) / 3.0 *
                 (gamma[i] * gamma[i] + gamma[i] * gamma[i + 1] + gamma[i + 1] * gamma[i + 1]);
  return p * data + (1.0 - p) * roughness;
}

struct Data {
  std::vector<double> x, y, w;
};

Data random_data(unsigned seed, std::size_t n) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Data d;
  double x = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    x += 0.05 + 0.2 * unit(generator);
    d.x.push_back(x);
    d.y.push_back(std::sin(3.0 * x) + 0.3 * (unit(generator) - 0.5));
    d.w.push_back(0.5 + unit(generator));
  }
  return d;
}

TEST(SmoothingSpline, PEqualOneIsTheNaturalInterpolant) {
  const Data d = random_data(1, 9);
  const SmoothingSpline s(d.x, d.y, d.w, 1.0);
  for (std::size_t i = 0; i < d.x.size(); ++i) EXPECT_NEAR(s(d.x[i]), d.y[i], 1e-12);
  EXPECT_EQ(s.second_derivative(d.x.front()), 0.0);
  EXPECT_EQ(s.second_derivative(d.x.back()), 0.0);
  // C¹ and C² at the interior knots (one-sided differences of the pieces).
  for (std::size_t i = 1; i + 1 < d.x.size(); ++i) {
    const double e = 1e-6, xi = d.x[i];
    const double left = (s(xi) - s(xi - e)) / e, right = (s(xi + e) - s(xi)) / e;
    EXPECT_NEAR(left, right, 1e-4);
    EXPECT_NEAR(s.second_derivative(xi - 1e-9), s.second_derivative(xi + 1e-9), 1e-6);
  }
}

TEST(SmoothingSpline, PEqualZeroIsTheWeightedLeastSquaresLine) {
  const Data d = random_data(2, 12);
  const SmoothingSpline s(d.x, d.y, d.w, 0.0);
  double sw = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < d.x.size(); ++i) {
    sw += d.w[i];
    sx += d.w[i] * d.x[i];
    sy += d.w[i] * d.y[i];
    sxx += d.w[i] * d.x[i] * d.x[i];
    sxy += d.w[i] * d.x[i] * d.y[i];
  }
  const double slope = (sw * sxy - sx * sy) / (sw * sxx - sx * sx), intercept = (sy - slope * sx) / sw;
  for (double x : {d.x.front() - 0.3, d.x[3], 0.5 * (d.x[5] + d.x[6]), d.x.back() + 0.2})
    EXPECT_NEAR(s(x), intercept + slope * x, 1e-10) << x;
}

TEST(SmoothingSpline, MinimisesTheCsapsFunctional) {
  // Any other natural cubic spline on the same knots (fit + ε·φ) has a larger functional, and the
  // first variation vanishes.
  const Data d = random_data(3, 10);
  const double p = 0.7;
  const SmoothingSpline s(d.x, d.y, d.w, p);
  const double best = functional(d.x, d.y, d.w, p, s.fitted(), s.knot_second_derivatives());
  for (unsigned seed : {4u, 5u, 6u}) {
    const Data other = random_data(seed, 10);
    const SmoothingSpline phi(d.x, other.y, {}, 1.0);
    for (double eps : {1e-1, 1e-3, -1e-3, -1e-1}) {
      std::vector<double> g = s.fitted(), gamma = s.knot_second_derivatives();
      for (std::size_t i = 0; i < g.size(); ++i) {
        g[i] += eps * phi.fitted()[i];
        gamma[i] += eps * phi.knot_second_derivatives()[i];
      }
      const double value = functional(d.x, d.y, d.w, p, g, gamma);
      EXPECT_GT(value, best);
      // Quadratic growth: J(s + εφ) − J(s) = O(ε²) since the first variation is zero.
      EXPECT_LT(value - best, 1e3 * eps * eps + 1e-14) << eps;
    }
  }
}

TEST(SmoothingSpline, IntermediatePMatchesADenseSolutionOfTheNormalEquations) {
  // Independent route (Green & Silverman 1994, Thm 2.1): the fitted values minimise
  // p·(y − g)ᵀW(y − g) + (1 − p)·gᵀKg with the roughness matrix K = Q·R⁻¹·Qᵀ, i.e.
  // (p·W + (1 − p)·K)·g = p·W·y — solved here with dense matrices and an explicit R⁻¹.
  const Data d = random_data(7, 11);
  const auto n = static_cast<Eigen::Index>(d.x.size());
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n, n - 2), r = Eigen::MatrixXd::Zero(n - 2, n - 2);
  for (Eigen::Index j = 1; j + 1 < n; ++j) {
    const double h0 = d.x[j] - d.x[j - 1], h1 = d.x[j + 1] - d.x[j];
    q(j - 1, j - 1) = 1.0 / h0;
    q(j, j - 1) = -1.0 / h0 - 1.0 / h1;
    q(j + 1, j - 1) = 1.0 / h1;
    r(j - 1, j - 1) = (h0 + h1) / 3.0;
    if (j < n - 2) r(j - 1, j) = r(j, j - 1) = h1 / 6.0;
  }
  const Eigen::MatrixXd k = q * r.inverse() * q.transpose();
  const Eigen::VectorXd w = Eigen::Map<const Eigen::VectorXd>(d.w.data(), n);
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(d.y.data(), n);
  for (double p : {0.05, 0.5, 0.95}) {
    const Eigen::MatrixXd system = p * Eigen::MatrixXd(w.asDiagonal()) + (1.0 - p) * k;
    const Eigen::VectorXd g = system.fullPivLu().solve(p * w.cwiseProduct(y));
    const SmoothingSpline s(d.x, d.y, d.w, p);
    for (Eigen::Index i = 0; i < n; ++i)
      EXPECT_NEAR(s.fitted()[static_cast<std::size_t>(i)], g(i), 1e-10) << p;
  }
}

TEST(SmoothingSpline, DefaultSmoothingOfUniformSitesIsOneOverOnePlusHCubedOverNine) {
  std::vector<double> x, y;
  const double h = 0.1;
  for (int i = 0; i <= 10; ++i) {
    x.push_back(h * i);
    y.push_back(std::cos(7.0 * h * i));
  }
  const SmoothingSpline s(x, y);
  EXPECT_NEAR(s.smoothing(), 1.0 / (1.0 + h * h * h / 9.0), 1e-14);
}

TEST(SmoothingSpline, RejectsBadData) {
  EXPECT_THROW(SmoothingSpline({0.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(SmoothingSpline({0.0, 0.0, 1.0}, {1.0, 2.0, 3.0}), std::invalid_argument);
  EXPECT_THROW(SmoothingSpline({0.0, 1.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(SmoothingSpline({0.0, 1.0, 2.0}, {1.0, 2.0, 3.0}, {1.0, 0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(SmoothingSpline({0.0, 1.0, 2.0}, {1.0, 2.0, 3.0}, {}, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace ancat::damping

#include "ancat/damping/stochastic_damping.hpp"

namespace ancat::damping {
namespace {

TEST(StochasticDamping, SamplesArePureFunctionsOfSeedAndIndexWithTheMeasuredMoments) {
  DampingMeasurements m;
  m.points.push_back({Wire::contact, "SA", 0.0, {0.02, 0.03, 0.025, 0.035}, {1e-4, 1.2e-4, 0.9e-4, 1.1e-4}});
  m.points.push_back({Wire::contact, "D3", 0.4, {0.01, 0.012}, {2e-4, 2.4e-4}});
  const auto a = sample_point_coefficients(m, 42, 7), b = sample_point_coefficients(m, 42, 7);
  const auto c = sample_point_coefficients(m, 42, 8), d = sample_point_coefficients(m, 43, 7);
  EXPECT_EQ(a[0].alpha, b[0].alpha);
  EXPECT_EQ(a[1].beta, b[1].beta);
  EXPECT_NE(a[0].alpha, c[0].alpha);
  EXPECT_NE(a[0].alpha, d[0].alpha);
  // Moments over many samples match the passages' mean and sample σ (truncation is negligible here).
  const MeanDeviation expected = mean_deviation(m.points[0].alpha);
  std::vector<double> values;
  for (std::uint64_t i = 0; i < 20000; ++i) values.push_back(sample_point_coefficients(m, 1, i)[0].alpha);
  const MeanDeviation got = mean_deviation(values);
  EXPECT_NEAR(got.mean, expected.mean, 4.0 * expected.deviation / std::sqrt(20000.0));
  EXPECT_NEAR(got.deviation, expected.deviation, 0.03 * expected.deviation);
  for (double v : values) EXPECT_GE(v, 0.0);
}

TEST(StochasticDamping, LognormalSamplesHaveTheStatedMeanAndDeviation) {
  DampingMeasurements m;
  MeasurementPoint point;
  point.name = "SA";
  point.alpha_stated = MeanDeviation{0.025, 0.012};  // coefficient of variation 0.48: far from normal
  point.beta_stated = MeanDeviation{1e-4, 0.0};      // σ = 0: the mean itself
  m.points.push_back(point);
  std::vector<double> values;
  const std::size_t n = 40000;
  for (std::uint64_t i = 0; i < n; ++i) {
    const auto sample = sample_point_coefficients(m, 5, i, CoefficientDistribution::lognormal);
    values.push_back(sample[0].alpha);
    EXPECT_EQ(sample[0].beta, 1e-4);
  }
  const MeanDeviation got = mean_deviation(values);
  EXPECT_NEAR(got.mean, 0.025, 4.0 * 0.012 / std::sqrt(double(n)));
  EXPECT_NEAR(got.deviation, 0.012, 0.04 * 0.012);
  // Lognormal: the median is m/√(1 + s²/m²), below the mean (a normal's median is the mean).
  std::sort(values.begin(), values.end());
  EXPECT_NEAR(values[n / 2], 0.025 / std::sqrt(1.0 + 0.48 * 0.48), 0.01 * 0.025);
  for (double v : values) EXPECT_GT(v, 0.0);
  // A positive mean is required when σ > 0.
  m.points[0].alpha_stated = MeanDeviation{0.0, 0.01};
  EXPECT_THROW(sample_point_coefficients(m, 5, 0, CoefficientDistribution::lognormal), std::invalid_argument);
}

}  // namespace
}  // namespace ancat::damping
