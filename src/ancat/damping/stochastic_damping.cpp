#include "ancat/damping/stochastic_damping.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace ancat::damping {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

namespace {

/// Uniform in (0, 1) from the top 53 bits.
double open_uniform(std::mt19937_64& engine) {
  return (static_cast<double>(engine() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

/// A standard normal draw (Box–Muller, cosine branch).
double standard_normal(std::mt19937_64& engine) {
  const double u1 = open_uniform(engine), u2 = open_uniform(engine);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

/// N(mean, σ) truncated at zero by redrawing; σ = 0 returns the mean.
double truncated_normal(std::mt19937_64& engine, const MeanDeviation& d) {
  if (d.deviation <= 0.0) return std::max(0.0, d.mean);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const double value = d.mean + d.deviation * standard_normal(engine);
    if (value >= 0.0) return value;
  }
  return 0.0;  // mean far below zero: the truncated distribution is concentrated at 0
}

/// Lognormal with mean d.mean and standard deviation d.deviation; σ = 0 returns the mean.
double lognormal(std::mt19937_64& engine, const MeanDeviation& d, const MeasurementPoint& point) {
  if (d.deviation <= 0.0) return std::max(0.0, d.mean);
  if (!(d.mean > 0.0))
    throw std::invalid_argument("point " + point.name + " of the " + to_string(point.wire) +
                                " wire: a lognormal coefficient needs a positive mean");
  const double variance = std::log1p((d.deviation / d.mean) * (d.deviation / d.mean));
  return std::exp(std::log(d.mean) - 0.5 * variance + std::sqrt(variance) * standard_normal(engine));
}

}  // namespace

std::vector<PointCoefficients> sample_point_coefficients(const DampingMeasurements& measurements,
                                                         std::uint64_t seed, std::uint64_t index,
                                                         CoefficientDistribution distribution,
                                                         SplineWeights weights) {
  std::mt19937_64 engine(splitmix64(splitmix64(seed) ^ index));
  const std::vector<std::pair<double, double>> w = spline_weights(measurements, weights);
  std::vector<PointCoefficients> out;
  for (std::size_t i = 0; i < measurements.points.size(); ++i) {
    const MeasurementPoint& p = measurements.points[i];
    const bool normal = distribution == CoefficientDistribution::truncated_normal;
    const double alpha =
        normal ? truncated_normal(engine, p.alpha_moments()) : lognormal(engine, p.alpha_moments(), p);
    const double beta =
        normal ? truncated_normal(engine, p.beta_moments()) : lognormal(engine, p.beta_moments(), p);
    out.push_back({p.wire, p.eta, alpha, beta, w[i].first, w[i].second});
  }
  return out;
}

}  // namespace ancat::damping
