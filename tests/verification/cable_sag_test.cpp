// Sag of a tensioned cable under its own weight against the parabolic cable formula
// s = w·L²/(8·H) (Irvine, Cable Structures, 1981, §2.2), H the horizontal tension, and against the
// catenary with the pinned beam-string's boundary layer (ℓ = √(EI/H)) to 2e-6.

#include <cmath>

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
  EXPECT_NEAR(sag, expected, 1e-4 * expected) << "sag " << sag << " m, parabola " << expected << " m";
  // To second order the parabola is corrected by the catenary, s = (H/w)(cosh(wL/2H) − cosh(w(L/2 − x)/H))
  // (+2.6e-5 at mid-span), and by the bending stiffness near the pinned ends, where the beam-string
  // (ℓ = √(EI/H) = 0.1 m) departs from the string by −(wℓ²/H)(1 − cosh((x − L/2)/ℓ)/cosh(L/2ℓ))
  // (−3.2e-5); both together give the model to 2e-8 of the sag at mid-span and the quarter point
  // (against the parabola: −6.5e-6 and −3.6e-5): 2e-6 catches a weight or tension wrong by 0.0002 %.
  const double w = weight_per_length, H = spec.tension_N, ell = std::sqrt(spec.bending_stiffness_Nm2 / H);
  const auto refined = [&](double x) {
    const double catenary = H / w * (std::cosh(w * span / (2 * H)) - std::cosh(w * (span / 2 - x) / H));
    return catenary - w * ell * ell / H * (1.0 - std::cosh((x - span / 2) / ell) / std::cosh(span / (2 * ell)));
  };
  // At each node's own track position (a material point moves along the track as the wire sags).
  const auto x_of = [&](Index node) { return result.q(dofs.dof(node, 0)) - result.q(dofs.dof(0, 0)); };
  const double quarter = -result.q(dofs.dof(last / 4, 2));
  EXPECT_NEAR(sag, refined(x_of(middle)), 2e-6 * expected);
  EXPECT_NEAR(quarter, refined(x_of(last / 4)), 2e-6 * expected);
  // The shape is the parabola also at the quarter point: s(L/4) = 3/4·s(L/2).
  EXPECT_NEAR(quarter, 0.75 * expected, 1e-4 * expected);
}

}  // namespace
}  // namespace ancat
