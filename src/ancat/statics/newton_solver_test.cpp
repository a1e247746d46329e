#include "ancat/statics/newton_solver.hpp"

#include <gtest/gtest.h>

#include "ancat/mesh/wire_mesh.hpp"
#include "ancat/statics/modal_analysis.hpp"

namespace ancat::statics {
namespace {

assembly::System wire_system(const model::WireSpec& spec) {
  mesh::Mesh mesh = mesh::discretize_wire(spec);
  mesh::DofMap dofs = mesh::number_dofs_along_track(mesh);
  return assembly::System(std::move(mesh), std::move(dofs));
}

TEST(NewtonSolver, ConvergesQuadraticallyOnSaggingWire) {
  model::WireSpec spec;
  spec.element_count = 20;
  const assembly::System system = wire_system(spec);
  const StaticResult result = solve_static(system, system.initial_coordinates());
  ASSERT_TRUE(result.converged) << result.message;
  EXPECT_LE(result.iterations, 6);
  EXPECT_LE(result.residual_norm, result.tolerance);
  // Quadratic convergence of the residual scaled by the tension: e_{k+1} ≤ 10·e_k².
  ASSERT_GE(result.history.size(), 2u);
  const double scale = spec.tension_N;
  for (std::size_t k = 1; k < result.history.size(); ++k) {
    const double previous = result.history[k - 1].residual_norm / scale;
    const double next = result.history[k].residual_norm / scale;
    if (next > 1e-12) {
      EXPECT_LE(next, 10.0 * previous * previous) << "iteration " << k + 1;
    }
  }
}

TEST(NewtonSolver, LoadSteppingReachesTheFullLoad) {
  model::WireSpec spec;
  spec.element_count = 20;
  spec.point_load_N = 2.0e4;  // larger than the tension: a strongly nonlinear V shape
  const assembly::System system = wire_system(spec);
  NewtonOptions options;
  options.load_steps = 4;
  const StaticResult result = solve_static(system, system.initial_coordinates(), options);
  ASSERT_TRUE(result.converged) << result.message;
  EXPECT_GE(result.load_increments, 4);
  EXPECT_DOUBLE_EQ(result.load_factor, 1.0);
  // The full load, checked by global equilibrium (not by the solver's own bookkeeping): the
  // horizontal force is the tension T everywhere, each support carries half of P − W, so the wire
  // leaves node 0 at tan θ₀ = (P − W)/(2T) = 0.64918 and arrives at the tensioned end at −tan θ₀
  // (measured 3e-5 off: the bending stiffness near the pinned ends; 3/4 of the load would give 0.483).
  const mesh::DofMap& dofs = system.dofs();
  const double weight = spec.mass_per_length_kg_per_m * spec.span_length_m * standard_gravity;
  const double expected = (spec.point_load_N - weight) / (2.0 * spec.tension_N);
  const Index last = spec.element_count;
  EXPECT_NEAR(result.q(dofs.dof(0, 5)) / result.q(dofs.dof(0, 3)), expected, 2e-4 * expected);
  EXPECT_NEAR(result.q(dofs.dof(last, 5)) / result.q(dofs.dof(last, 3)), -expected, 2e-4 * expected);
}

TEST(NewtonSolver, ReportsFailureOnAnUnsupportedStructure) {
  model::WireSpec spec;
  spec.element_count = 4;
  mesh::Mesh mesh = mesh::discretize_wire(spec);
  mesh.fixed.clear();  // a free-floating wire under gravity has no equilibrium
  mesh::DofMap dofs = mesh::number_dofs_along_track(mesh);
  const assembly::System system(std::move(mesh), std::move(dofs));
  NewtonOptions options;
  options.max_step_cuts = 2;
  const StaticResult result = solve_static(system, system.initial_coordinates(), options);
  EXPECT_FALSE(result.converged);
  EXPECT_NE(result.message.find("failed at load factor"), std::string::npos) << result.message;
}

TEST(ModalAnalysis, RejectsImpossibleModeCount) {
  model::WireSpec spec;
  spec.element_count = 2;
  const assembly::System system = wire_system(spec);
  ModalOptions options;
  options.mode_count = 1000;
  EXPECT_FALSE(modal_analysis(system, system.initial_coordinates(), options).converged);
}

}  // namespace
}  // namespace ancat::statics
