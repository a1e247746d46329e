// Mid-span sag of a tensioned cable under its own weight against the parabolic cable formula
// s = w·L²/(8·H) (Irvine, Cable Structures, 1981, §2.2), H the horizontal tension.

#include <gtest/gtest.h>

#include "ancat/mesh/wire_mesh.hpp"
#include "ancat/statics/newton_solver.hpp"

namespace ancat {
namespace {

TEST(CableSag, FiftyMetreCableMatchesParabolicSag) {
  model::WireSpec spec;  // 50 m, 15 kN, 1.07 kg/m, EA 1.2e7 N, EI 150 N·m², 100 elements
  spec.span_length_m = 50.0;
  spec.tension_N = 15000.0;
  spec.mass_per_length_kg_per_m = 1.07;
  mesh::Mesh mesh = mesh::discretize_wire(spec);
  const mesh::DofMap dofs = mesh::number_dofs_along_track(mesh);
  const assembly::System system(mesh, dofs);
  const statics::StaticResult result = statics::solve_static(system, system.initial_coordinates());
  ASSERT_TRUE(result.converged) << result.message;

  const Index last = spec.element_count;
  const Index middle = last / 2;
  const double span = result.q(dofs.dof(last, 0)) - result.q(dofs.dof(0, 0));
  const double sag = -result.q(dofs.dof(middle, 2));
  const double weight_per_length = spec.mass_per_length_kg_per_m * standard_gravity;
  const double expected = weight_per_length * span * span / (8.0 * spec.tension_N);
  EXPECT_NEAR(sag, expected, 0.005 * expected) << "sag " << sag << " m, parabola " << expected << " m";
  // The shape is the parabola also at the quarter point: s(L/4) = 3/4·s(L/2).
  const double quarter = -result.q(dofs.dof(last / 4, 2));
  EXPECT_NEAR(quarter, 0.75 * expected, 0.005 * expected);
}

}  // namespace
}  // namespace ancat
