#include "ancat/postprocess/statistics.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace ancat::postprocess {
namespace {

TEST(ForceStatistics, SineAboveDcGivesAnalyticFigures) {
  // F = 120 + 30·sin(2π·3 t) + 10·sin(2π·12 t) + 20·sin(2π·150 t) sampled at 2 kHz for 10 s:
  // the 20 Hz figures see the first two components, the 150 Hz one is filtered out.
  const double rate = 2000.0;
  std::vector<double> f;
  for (int i = 0; i < 20000; ++i) {
    const double t = i / rate;
    f.push_back(120.0 + 30.0 * std::sin(2 * std::numbers::pi * 3 * t) +
                10.0 * std::sin(2 * std::numbers::pi * 12 * t) +
                20.0 * std::sin(2 * std::numbers::pi * 150 * t));
  }
  const ForceStatistics s = force_statistics(f, rate, 20.0, 2000, 18000);
  // The gain of the zero-phase (forward-backward) order-4 digital Butterworth at f, cut-off fc:
  // |H|² = 1/(1 + (tan(πf/f_s)/tan(πf_c/f_s))⁸).
  const auto gain = [&](double frequency, double cutoff) {
    return 1.0 / (1.0 + std::pow(std::tan(std::numbers::pi * frequency / rate) /
                                     std::tan(std::numbers::pi * cutoff / rate), 8));
  };
  const double g3 = gain(3, 20), g12 = gain(12, 20);
  const double expected_std = std::sqrt(0.5 * (30 * g3) * (30 * g3) + 0.5 * (10 * g12) * (10 * g12));
  EXPECT_NEAR(s.mean_N, 120.0, 1e-6);
  EXPECT_NEAR(s.std_N, expected_std, 2e-3 * expected_std);
  EXPECT_NEAR(s.stat_max_N, 120.0 + 3 * s.std_N, 1e-9);
  EXPECT_NEAR(s.stat_min_N, 120.0 - 3 * s.std_N, 1e-9);
  EXPECT_LT(s.max_N, 120.0 + 30.0 * g3 + 10.0 * g12 + 1e-6);
  EXPECT_GT(s.max_N, 120.0 + 30.0 * g3);
  // Bands: the 0–5 Hz σ is the 5 Hz low-pass's (3 Hz at G₅(3) = 0.983, 12 Hz at G₅(12) = 9e-4), the
  // 5–20 Hz σ the difference of the two low-passes' (3 Hz at G₂₀(3) − G₅(3), 12 Hz at G₂₀(12) − G₅(12)):
  // 20.86 and 6.96 N. An order-3 filter (20.27 N) or a single pass (21.04 N) is caught.
  const double low = std::sqrt(0.5 * std::pow(30 * gain(3, 5), 2) + 0.5 * std::pow(10 * gain(12, 5), 2));
  const double band = std::sqrt(0.5 * std::pow(30 * (gain(3, 20) - gain(3, 5)), 2) +
                                0.5 * std::pow(10 * (gain(12, 20) - gain(12, 5)), 2));
  EXPECT_NEAR(s.std_0_5Hz_N, low, 2e-3 * low);
  EXPECT_NEAR(s.std_5_20Hz_N, band, 2e-3 * band);
}

TEST(ContactLoss, ExactFromEventTimesAndClippedToTheWindow) {
  const std::vector<std::pair<double, bool>> events{
      {0.5, true}, {0.52, false}, {1.0, true}, {1.05, false}, {1.9, true}};
  const ContactLoss all = contact_loss(events, 0.0, 2.0);
  EXPECT_EQ(all.count, 3);
  EXPECT_NEAR(all.total_s, 0.02 + 0.05 + 0.1, 1e-12);
  EXPECT_NEAR(all.longest_s, 0.1, 1e-12);
  EXPECT_NEAR(all.percent, 100.0 * 0.17 / 2.0, 1e-9);
  const ContactLoss part = contact_loss(events, 1.02, 1.5);
  EXPECT_EQ(part.count, 1);
  EXPECT_NEAR(part.total_s, 0.03, 1e-12);
}

}  // namespace
}  // namespace ancat::postprocess

#include "ancat/postprocess/resample.hpp"

namespace ancat::postprocess {
namespace {

TEST(Resample, LinearDataIsReproducedOnTheUniformGrid) {
  const std::vector<double> t{0.0, 0.1, 0.13, 0.4, 0.5};
  std::vector<double> y;
  for (double v : t) y.push_back(3.0 * v - 1.0);
  const auto [grid, values] = resample_uniform(t, y, 0.05);
  ASSERT_EQ(grid.size(), 11u);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    EXPECT_NEAR(grid[i], 0.05 * static_cast<double>(i), 1e-12);
    EXPECT_NEAR(values[i], 3.0 * grid[i] - 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace ancat::postprocess

#include "ancat/postprocess/en50367.hpp"

namespace ancat::postprocess {
namespace {

TEST(En50367, FlagsCompareAgainstTheTargetCurveAndLimits) {
  ForceStatistics s;
  s.mean_N = 150.0;
  s.max_N = 340.0;
  s.stat_min_N = 5.0;
  const En50367Flags at300 = en50367_flags(s, 300.0);  // target 0.00097·300² + 70 = 157.3 N
  EXPECT_NEAR(at300.mean_target_N, 157.3, 1e-9);
  EXPECT_TRUE(at300.mean_within_target);
  EXPECT_TRUE(at300.max_within_limit);
  EXPECT_TRUE(at300.stat_min_positive);
  const En50367Flags at250 = en50367_flags(s, 250.0);  // target 130.6 N
  EXPECT_FALSE(at250.mean_within_target);
  s.max_N = 351.0;
  s.stat_min_N = -1.0;
  EXPECT_FALSE(en50367_flags(s, 300.0).max_within_limit);
  EXPECT_FALSE(en50367_flags(s, 300.0).stat_min_positive);
}

TEST(RawForceStatistics, TimeWeightedOverTheStretchWithItsLosses) {
  // Variable steps at 10 m/s; the force is 100 N but 130 N on [0.4, 0.6] s, and the stretch
  // [2, 8] m holds the steps from 0.2 to 0.8 s.
  const std::vector<double> t{0.0, 0.2, 0.4, 0.5, 0.6, 0.8, 1.0};
  std::vector<double> x;
  for (double ti : t) x.push_back(10.0 * ti);
  const std::vector<double> f{100.0, 100.0, 100.0, 130.0, 100.0, 100.0, 100.0};
  const std::vector<LocatedEvent> events{{0.3, 3.0, true}, {0.32, 3.2, false}, {0.9, 9.0, true}};
  const RawForceStatistics s = raw_force_statistics(t, x, f, events, 2.0, 8.0);
  // Steps [0.2,0.4] 100 N; [0.4,0.5] and [0.5,0.6] trapezoids 115 N; [0.6,0.8] 100 N; weight 0.6 s.
  const double mean = (100.0 * 0.2 + 115.0 * 0.2 + 100.0 * 0.2) / 0.6;
  const double squares = (1e4 * 0.2 + 0.5 * (1e4 + 16900.0) * 0.2 + 1e4 * 0.2) / 0.6;
  EXPECT_NEAR(s.mean, mean, 1e-12);
  EXPECT_NEAR(s.std, std::sqrt(squares - mean * mean), 1e-9);
  EXPECT_EQ(s.max, 130.0);
  EXPECT_EQ(s.min, 100.0);
  EXPECT_EQ(s.losses, 1);  // the separation at 9 m lies outside
  EXPECT_NEAR(s.loss_percent, 100.0 * 0.02 / 0.6, 1e-9);
  // A stretch the run never reaches.
  const RawForceStatistics none = raw_force_statistics(t, x, f, events, 20.0, 30.0);
  EXPECT_EQ(none.mean, 0.0);
  EXPECT_EQ(none.losses, 0);
}

// A loss that straddles an end of the stretch counts for its time inside it (before: a loss begun
// inside and ending after it was counted with no time, one begun before it not at all).
TEST(RawForceStatistics, LossesStraddlingTheStretchCountForTheirTimeInside) {
  const std::vector<double> t{0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
  std::vector<double> x;
  for (double ti : t) x.push_back(10.0 * ti);
  const std::vector<double> f(t.size(), 100.0);
  // Lost 0.1–0.3 s (begun before the stretch [2, 8] m = [0.2, 0.8] s) and 0.7 s to the end.
  const std::vector<LocatedEvent> events{{0.1, 1.0, true}, {0.3, 3.0, false}, {0.7, 7.0, true}};
  const RawForceStatistics s = raw_force_statistics(t, x, f, events, 2.0, 8.0);
  EXPECT_EQ(s.losses, 2);
  EXPECT_NEAR(s.loss_percent, 100.0 * (0.1 + 0.1) / 0.6, 1e-9);
  // The first sample of the stretch is a candidate for the extremes too.
  const std::vector<double> g{100.0, 150.0, 100.0, 100.0, 100.0, 100.0};
  EXPECT_EQ(raw_force_statistics(t, x, g, {}, 2.0, 8.0).max, 150.0);
}

}  // namespace
}  // namespace ancat::postprocess
