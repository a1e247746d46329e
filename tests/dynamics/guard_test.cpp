// Numerical guards (issue #15 item 5): a run that blows up — deliberately, with negative Rayleigh
// damping (an energy source: every mode grows like e^{|α| t / 2}), or with a NaN in the damping
// matrix — stops with a message saying where (time, position) and why, keeps the series up to the
// last good state, and no recorded value, nor any statistic computed from them, is NaN or infinite.

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "ancat/damping/rayleigh.hpp"
#include "ancat/io/run_statistics.hpp"
#include "ancat/simulation/interaction_run.hpp"
#include "support/short_line.hpp"

namespace ancat {
namespace {

using testing::short_line;

/// Rayleigh damping with a NaN planted in C.
class PoisonedDamping final : public damping::DampingModel {
 public:
  void assemble(const assembly::System& system, const VectorX& q_static, linalg::SparseMatrix& C) const override {
    damping::RayleighDamping(0.1, 1e-4).assemble(system, q_static, C);
    // The vertical DOF of a free node near the middle: moved in every formulation (the planar
    // reduction holds the lateral ones), wherever the numbering puts it.
    Index node = system.dofs().node_count() / 2;
    while (system.fixed_mask()[static_cast<std::size_t>(system.dofs().dof(node, 2))]) ++node;
    const Index dof = system.dofs().dof(node, 2);
    C.coeffRef(dof, dof) = std::numeric_limits<double>::quiet_NaN();
  }
  damping::DampingProfile profile() const override { return damping::RayleighDamping(0.1, 1e-4).profile(); }
};

simulation::RunSpec run_with(std::shared_ptr<const damping::DampingModel> model, simulation::Formulation formulation) {
  simulation::RunSpec run;
  run.speed_kmh = 200.0;
  run.pantographs.push_back({pantograph::en50318_2002(), 60.0});
  run.distance_m = 60.0;
  run.time_step_s = 5e-4;
  run.formulation = formulation;
  run.damping = std::move(model);
  return run;
}

/// Every recorded series of `result` is finite.
void expect_all_finite(const simulation::RunResult& result) {
  const auto finite = [](const std::vector<double>& v) {
    for (double x : v)
      if (!std::isfinite(x)) return false;
    return true;
  };
  EXPECT_TRUE(finite(result.t_s));
  for (const auto& p : result.force_N) EXPECT_TRUE(finite(p)) << "contact force";
  for (const auto& p : result.head_z_m) EXPECT_TRUE(finite(p)) << "head height";
  for (const auto& p : result.x_m) EXPECT_TRUE(finite(p)) << "contact position";
  for (const auto& p : result.support_uplift_m) EXPECT_TRUE(finite(p)) << "support uplift";
  for (const auto& p : result.point_uplift_m) EXPECT_TRUE(finite(p)) << "point uplift";
  for (const auto& p : result.pantograph_displacement_m)
    for (const auto& m : p) {
      EXPECT_TRUE(finite(m)) << "pantograph displacement";
    }
}

/// No number anywhere in `j` is NaN or infinite (nlohmann writes them as null: none either).
void expect_json_finite(const nlohmann::json& j, const std::string& path = "") {
  if (j.is_number()) {
    EXPECT_TRUE(std::isfinite(j.get<double>())) << path;
  }
  if (j.is_structured())
    for (const auto& [key, value] : j.items()) expect_json_finite(value, path + "/" + key);
}

TEST(NumericalGuards, RunawayStopsWithTimeAndPositionAndNothingNonFiniteIsRecorded) {
  const simulation::ShapedCatenary shaped = short_line();
  for (simulation::Formulation formulation : {simulation::Formulation::linearised, simulation::Formulation::nonlinear}) {
    const simulation::RunSpec run = run_with(std::make_shared<damping::RayleighDamping>(-60.0, 0.0), formulation);
    const simulation::RunResult result = simulation::run_interaction(shaped, run);
    ASSERT_FALSE(result.completed) << "negative damping must blow the run up";
    EXPECT_NE(result.message.find("at t = "), std::string::npos) << result.message;
    EXPECT_NE(result.message.find("(x = "), std::string::npos) << result.message;
    EXPECT_NE(result.message.find("last good state"), std::string::npos) << result.message;
    EXPECT_GT(result.steps, 10) << "it blows up over many steps: " << result.message;
    EXPECT_EQ(result.t_s.size(), static_cast<std::size_t>(result.steps) + 1);
    expect_all_finite(result);
    std::vector<double> window;
    expect_json_finite(io::filtered_statistics(result, run, 0, 70.0, 115.0, window));
    std::printf("%s: %s\n", formulation == simulation::Formulation::linearised ? "linearised" : "nonlinear",
                result.message.c_str());
  }
}

TEST(NumericalGuards, ANaNInTheMatricesStopsTheRunAtOnceAndIsNeverRecorded) {
  const simulation::ShapedCatenary shaped = short_line();
  for (simulation::Formulation formulation : {simulation::Formulation::linearised, simulation::Formulation::nonlinear}) {
    const simulation::RunSpec run = run_with(std::make_shared<PoisonedDamping>(), formulation);
    const simulation::RunResult result = simulation::run_interaction(shaped, run);
    ASSERT_FALSE(result.completed);
    EXPECT_NE(result.message.find("non-finite"), std::string::npos) << result.message;
    EXPECT_NE(result.message.find("at t = "), std::string::npos) << result.message;
    EXPECT_LE(result.steps, 1) << result.message;
    expect_all_finite(result);
    std::printf("%s\n", result.message.c_str());
  }
}

TEST(NumericalGuards, ALoweredPantographThatFallsIsNamedWithItsSpringNotTheTimeStep) {
  // DSA380's spring to ground is 0.1 N/m: lowered (its uplift reversed), the frame sinks at about
  // U/c = 70 N / 70 N·s/m = 1 m/s until the guard's 10 × system height (12 m) trips. The message
  // names that pantograph, its mass, its own position and the spring — not the time step.
  const simulation::ShapedCatenary shaped = short_line();
  simulation::RunSpec run;
  run.speed_kmh = 36.0;
  run.pantographs.push_back({pantograph::en50318_2002(), 30.0});
  simulation::PantographPlacement lowered{pantograph::preset("dsa380"), 40.0};
  lowered.lower_at_m = 41.0;
  run.pantographs.push_back(lowered);
  run.distance_m = 140.0;
  run.time_step_s = 2e-3;
  run.formulation = simulation::Formulation::linearised;
  run.damping = std::make_shared<damping::RayleighDamping>(0.1, 1e-4);
  const simulation::RunResult result = simulation::run_interaction(shaped, run);
  ASSERT_FALSE(result.completed) << "the lowered DSA380 must fall through the guard's limit";
  std::printf("%s\n", result.message.c_str());
  EXPECT_NE(result.message.find(", pantograph 1): a displacement of"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("of masses_kg[2] of pantograph 1"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("pantograph 1 was lowered at 41 m and its spring to ground (0.1 N/m) does not hold it up"),
            std::string::npos)
      << result.message;
  EXPECT_EQ(result.message.find("reduce run.time_step_s"), std::string::npos) << result.message;
  // Pantograph 1's own position (it started 10 m behind pantograph 0), between 41 m and the end.
  const std::size_t at = result.message.find("(x = ");
  ASSERT_NE(at, std::string::npos);
  const double x = std::stod(result.message.substr(at + 5));
  EXPECT_NEAR(x, 40.0 + 10.0 * result.t_s.back(), 0.1) << result.message;
}

TEST(NumericalGuards, AStableRunIsNotStopped) {
  // The guard's limit (10 × the system height) is far from any real motion: the ordinary run
  // completes (and the other dynamic tests show its results are unchanged).
  const simulation::ShapedCatenary shaped = short_line();
  const simulation::RunSpec run =
      run_with(std::make_shared<damping::RayleighDamping>(0.1, 1e-4), simulation::Formulation::linearised);
  const simulation::RunResult result = simulation::run_interaction(shaped, run);
  EXPECT_TRUE(result.completed) << result.message;
}

}  // namespace
}  // namespace ancat
