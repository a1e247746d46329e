#include "ancat/damping/stochastic_damping.hpp"

#include <cmath>
#include <numbers>
#include <random>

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

}  // namespace

std::vector<PointCoefficients> sample_point_coefficients(const DampingMeasurements& measurements,
                                                         std::uint64_t seed, std::uint64_t index) {
  std::mt19937_64 engine(splitmix64(splitmix64(seed) ^ index));
  std::vector<PointCoefficients> out;
  for (const MeasurementPoint& p : measurements.points) {
    const double alpha = truncated_normal(engine, mean_deviation(p.alpha));
    const double beta = truncated_normal(engine, mean_deviation(p.beta));
    out.push_back({p.wire, p.eta, alpha, beta});
  }
  return out;
}

}  // namespace ancat::damping
