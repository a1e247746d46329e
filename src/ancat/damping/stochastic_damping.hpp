#pragma once
/// \file
/// Stochastic damping (the seed paper's uncertainty model): the α and β of every measurement point
/// are independent Gaussians with the mean and sample standard deviation of that point's passages
/// (or the stated moments), truncated at zero by redrawing (a negative coefficient is not physical;
/// with the example data the probability of a redraw is at most 2.2e-3, messenger S α); a lognormal with the same mean
/// and standard deviation is offered as the alternative for positive quantities. A sample is a pure function
/// of (measurements, campaign seed, sample index): its random stream is seeded by SplitMix64 (Steele, Lea &
/// Flood, OOPSLA 2014) of the seed and index, drawn with std::mt19937_64 and the Box–Muller transform, all
/// fully specified, so a sample is the same on any thread, rank or platform.

#include <cstdint>
#include <vector>

#include "ancat/damping/damping_profile.hpp"

namespace ancat::damping {

/// Distribution of each point's α and β, from its mean m and standard deviation s.
enum class CoefficientDistribution {
  truncated_normal,  ///< N(m, s²) conditioned on ≥ 0 (redrawn; mean slightly above m when s is large)
  lognormal  ///< exp(N(μ, σ²)) with σ² = ln(1 + s²/m²), μ = ln m − σ²/2: exactly mean m, std s
};

/// The per-point coefficients of stochastic sample `index` of a campaign with seed `seed`; the
/// spline weights are those of the measurements (not redrawn). Throws std::invalid_argument for a
/// lognormal coefficient with mean ≤ 0 and σ > 0.
std::vector<PointCoefficients> sample_point_coefficients(
    const DampingMeasurements& measurements, std::uint64_t seed, std::uint64_t index,
    CoefficientDistribution distribution = CoefficientDistribution::truncated_normal,
    SplineWeights weights = SplineWeights::stated);

/// SplitMix64 finaliser of x (a bijection of 64-bit integers with good avalanche).
std::uint64_t splitmix64(std::uint64_t x);

}  // namespace ancat::damping
