#include "ancat/identification/rayleigh_fit.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace ancat::identification {
namespace {

TEST(RayleighFit, ExactDataGiveAlphaAndBeta) {
  const std::vector<double> f{0.9, 1.6, 2.8, 4.1, 7.5, 12.0};
  std::vector<double> zeta;
  for (double fj : f) zeta.push_back(rayleigh_damping_ratio(0.03, 1.2e-4, fj));
  const RayleighFit fit = fit_rayleigh(f, zeta);
  EXPECT_NEAR(fit.alpha_per_s, 0.03, 1e-12);
  EXPECT_NEAR(fit.beta_s, 1.2e-4, 1e-16);
  ASSERT_TRUE(fit.alpha_ci95 && fit.beta_ci95);
  EXPECT_LT(*fit.alpha_ci95, 1e-12);
  EXPECT_EQ(fit.modes, 6);
}

TEST(RayleighFit, TwoModesMatchTheClosedForm) {
  // α = 2ω₁ω₂(ζ₁ω₂ − ζ₂ω₁)/(ω₂² − ω₁²), β = 2(ζ₂ω₂ − ζ₁ω₁)/(ω₂² − ω₁²) (methods.md §4.2).
  const double f1 = 1.3, f2 = 5.2, z1 = 0.004, z2 = 0.003;
  const double w1 = 2 * std::numbers::pi * f1, w2 = 2 * std::numbers::pi * f2;
  const RayleighFit fit = fit_rayleigh({f1, f2}, {z1, z2});
  EXPECT_NEAR(fit.alpha_per_s, 2 * w1 * w2 * (z1 * w2 - z2 * w1) / (w2 * w2 - w1 * w1), 1e-13);
  EXPECT_NEAR(fit.beta_s, 2 * (z2 * w2 - z1 * w1) / (w2 * w2 - w1 * w1), 1e-16);
  EXPECT_FALSE(fit.alpha_ci95.has_value());  // exact fit: no degrees of freedom left
}

TEST(RayleighFit, NegativeCoefficientIsHeldAtZero) {
  // ζ falling steeply with f: the unconstrained β is negative; the constrained fit is α only,
  // α = Σ a z / Σ a² with a = 1/(2ω).
  const std::vector<double> f{1.0, 2.0, 4.0, 8.0};
  const std::vector<double> zeta{0.010, 0.004, 0.0015, 0.0005};
  const RayleighFit fit = fit_rayleigh(f, zeta);
  EXPECT_TRUE(fit.beta_at_bound);
  EXPECT_EQ(fit.beta_s, 0.0);
  double num = 0.0, den = 0.0;
  for (std::size_t j = 0; j < f.size(); ++j) {
    const double a = 1.0 / (4.0 * std::numbers::pi * f[j]);
    num += a * zeta[j];
    den += a * a;
  }
  EXPECT_NEAR(fit.alpha_per_s, num / den, 1e-14);
  EXPECT_TRUE(fit.alpha_ci95.has_value());
  EXPECT_FALSE(fit.beta_ci95.has_value());
}

TEST(RayleighFit, NinetyFivePercentIntervalsCoverTheTruthNinetyFivePercentOfTheTime) {
  // Independent check of the intervals: over many noisy replicates of a Rayleigh law, the
  // t-based 95 % interval contains the true α (and β) in 95 % of the cases.
  const std::vector<double> f{0.8, 1.5, 2.4, 3.9, 6.0, 9.5};
  const double alpha = 0.025, beta = 1e-4;
  std::mt19937_64 engine(7);
  const auto normal = [&] {
    const double u1 = (static_cast<double>(engine() >> 11) + 0.5) / 9007199254740992.0;
    const double u2 = (static_cast<double>(engine() >> 11) + 0.5) / 9007199254740992.0;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  };
  const int trials = 4000;
  int alpha_hits = 0, beta_hits = 0, counted = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> zeta;
    for (double fj : f) zeta.push_back(rayleigh_damping_ratio(alpha, beta, fj) + 2e-4 * normal());
    const RayleighFit fit = fit_rayleigh(f, zeta);
    if (!fit.alpha_ci95 || !fit.beta_ci95) continue;  // a coefficient at its bound (rare here)
    ++counted;
    alpha_hits += std::abs(fit.alpha_per_s - alpha) <= *fit.alpha_ci95;
    beta_hits += std::abs(fit.beta_s - beta) <= *fit.beta_ci95;
  }
  ASSERT_GT(counted, trials * 9 / 10);
  const double sd = std::sqrt(0.95 * 0.05 / counted);  // binomial
  EXPECT_NEAR(static_cast<double>(alpha_hits) / counted, 0.95, 4 * sd);
  EXPECT_NEAR(static_cast<double>(beta_hits) / counted, 0.95, 4 * sd);
}

TEST(RayleighFit, RejectsBadInput) {
  EXPECT_THROW(fit_rayleigh({}, {}), std::invalid_argument);
  EXPECT_THROW(fit_rayleigh({1.0, 2.0}, {0.01}), std::invalid_argument);
  EXPECT_THROW(fit_rayleigh({0.0}, {0.01}), std::invalid_argument);
}

}  // namespace
}  // namespace ancat::identification
