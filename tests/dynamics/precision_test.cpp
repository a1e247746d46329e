// Mixed precision (issue #14 item 2, ADR 0006): the factor of A₀ and the packed M and C stored in
// float (K in double), products and sums in double. Bound on every 20 Hz and 200 Hz statistic and on the
// contact-loss figures: within 0.05 % of the double-precision run (the bound), on a run
// with Cholesky (constant Rayleigh, 3D) and one with LU (spatial damping, planar, contact losses).
// The mixed path must really be in use (the forces are not bitwise the double ones), and a batch of
// mixed runs is bitwise the same runs alone (the single-precision block kernels).

#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "ancat/damping/damping_profile.hpp"
#include "ancat/damping/rayleigh.hpp"
#include "ancat/damping/spatial_damping.hpp"
#include "ancat/io/run_statistics.hpp"
#include "ancat/simulation/batched_runs.hpp"
#include "support/short_line.hpp"

namespace ancat {
namespace {

using testing::short_line;

simulation::RunSpec fast_run(double speed_kmh, double static_force_N, std::shared_ptr<const damping::DampingModel> damping,
                             bool planar, simulation::Precision precision) {
  simulation::RunSpec run;
  run.speed_kmh = speed_kmh;
  pantograph::PantographSpec p = pantograph::en50318_2002();
  p.static_force_N = static_force_N;
  run.pantographs.push_back({p, 60.0});
  run.distance_m = 60.0;
  run.time_step_s = 5e-4;
  run.formulation = simulation::Formulation::linearised;
  run.planar = planar;
  run.precision = precision;
  run.damping = std::move(damping);
  return run;
}

/// Every figure of stats["20Hz"], stats["200Hz"] (and the contact loss) within `bound` relative
/// of the reference's (absolute 1e-9 for figures that are zero).
void expect_within(const nlohmann::json& reference, const nlohmann::json& mixed, double bound, int& compared,
                   double& largest) {
  for (const char* band : {"20Hz", "200Hz"}) {
    ASSERT_TRUE(reference.contains(band)) << band;
    for (const auto& [key, value] : reference[band].items()) {
      if (!value.is_number()) continue;
      const double a = value.get<double>(), b = mixed[band][key].get<double>();
      EXPECT_LE(std::abs(b - a), bound * std::abs(a) + 1e-9) << band << " " << key << ": " << a << " vs " << b;
      if (a != 0.0) largest = std::max(largest, std::abs(b - a) / std::abs(a));
      ++compared;
    }
  }
}

void check_mixed(simulation::RunSpec run) {
  const simulation::ShapedCatenary shaped = short_line();
  run.precision = simulation::Precision::double_precision;
  const simulation::RunResult reference = simulation::run_interaction(shaped, run);
  run.precision = simulation::Precision::mixed;
  const simulation::RunResult mixed = simulation::run_interaction(shaped, run);
  ASSERT_TRUE(reference.completed) << reference.message;
  ASSERT_TRUE(mixed.completed) << mixed.message;
  EXPECT_NE(mixed.force_N, reference.force_N) << "the mixed path is not in use";
  ASSERT_EQ(mixed.events.size(), reference.events.size());
  std::vector<double> window;
  const nlohmann::json a = io::filtered_statistics(reference, run, 0, 70.0, 115.0, window);
  const nlohmann::json b = io::filtered_statistics(mixed, run, 0, 70.0, 115.0, window);
  int compared = 0;
  double largest_statistic = 0.0;
  expect_within(a, b, 5e-4, compared, largest_statistic);
  EXPECT_GE(compared, 16);
  std::printf("largest relative difference of a 20/200 Hz statistic mixed vs double: %.3g\n", largest_statistic);
  // What is measured, for the record: the largest relative difference of the contact force.
  double largest = 0.0;
  for (std::size_t i = 0; i < std::min(reference.force_N[0].size(), mixed.force_N[0].size()); ++i)
    largest = std::max(largest, std::abs(mixed.force_N[0][i] - reference.force_N[0][i]) /
                                    std::max(1.0, std::abs(reference.force_N[0][i])));
  ::testing::Test::RecordProperty("largest_force_difference", std::to_string(largest));
  std::printf("largest relative force difference mixed vs double: %.3g\n", largest);
}

TEST(MixedPrecision, CholeskyPathWithinTheBoundOfDouble) {
  check_mixed(fast_run(250.0, 120.0, std::make_shared<const damping::RayleighDamping>(0.0125, 1.0e-4), false,
                       simulation::Precision::mixed));
}

std::shared_ptr<const damping::DampingModel> spatial() {
  const damping::DampingProfile profile = damping::fit_profile({{damping::Wire::contact, 0.0, 0.01, 5e-5},
                                                                {damping::Wire::contact, 0.5, 0.05, 3e-4},
                                                                {damping::Wire::messenger, 0.0, 0.01, 5e-5},
                                                                {damping::Wire::messenger, 0.5, 0.04, 2e-4}},
                                                               1.0);
  return std::make_shared<const damping::SpatialDamping>(profile, std::vector<double>{0.0, 60.0, 120.0, 180.0});
}

TEST(MixedPrecision, LuPathWithContactLossesWithinTheBoundOfDouble) {
  // 25 N at 250 km/h loses contact: the events' times and the loss figures are bounded too.
  check_mixed(fast_run(250.0, 25.0, spatial(), true, simulation::Precision::mixed));
}

TEST(MixedPrecision, BatchOfMixedRunsIsBitwiseTheRunsAlone) {
  const simulation::ShapedCatenary shaped = short_line();
  const auto damping = spatial();
  std::vector<simulation::RunSpec> specs{fast_run(200.0, 120.0, damping, false, simulation::Precision::mixed),
                                         fast_run(250.0, 25.0, damping, false, simulation::Precision::mixed),
                                         fast_run(280.0, 120.0, damping, false, simulation::Precision::mixed)};
  simulation::BatchCounts counts;
  simulation::BatchOptions options;
  options.counts = &counts;
  const std::vector<simulation::RunResult> batched = simulation::run_batched(shaped, specs, options);
  EXPECT_GT(counts.shared_solves, 0);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const simulation::RunResult alone = simulation::run_interaction(shaped, specs[i]);
    ASSERT_TRUE(batched[i].completed) << batched[i].message;
    EXPECT_EQ(batched[i].force_N, alone.force_N) << specs[i].speed_kmh;
    EXPECT_EQ(batched[i].steps, alone.steps) << specs[i].speed_kmh;
  }
  // Mixed and double runs never share one factor.
  simulation::RunSpec double_run = specs[0];
  double_run.precision = simulation::Precision::double_precision;
  EXPECT_FALSE(simulation::share_iteration_matrix(specs[0], double_run));
}

}  // namespace
}  // namespace ancat
