// Transverse natural frequencies of a pinned, tensioned Euler–Bernoulli beam:
// f_n = (n/2L)·√(T/ρA)·√(1 + (nπ/L)²·EI/T) (e.g. Blevins, Formulas for Natural Frequency and
// Mode Shape, 1979, Table 8-1 with axial load).

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "ancat/mesh/wire_mesh.hpp"
#include "ancat/statics/modal_analysis.hpp"
#include "ancat/statics/newton_solver.hpp"

namespace ancat {
namespace {

TEST(TensionedBeamModal, FirstFiveTransverseFrequencies) {
  model::WireSpec spec;
  spec.span_length_m = 50.0;
  spec.tension_N = 15000.0;
  spec.mass_per_length_kg_per_m = 1.07;
  spec.bending_stiffness_Nm2 = 150.0;
  spec.gravity = false;
  spec.element_count = 100;
  mesh::Mesh mesh = mesh::discretize_wire(spec);
  mesh.fixed.push_back({spec.element_count, mesh::Component::x});  // pinned-pinned
  const mesh::DofMap dofs = mesh::number_dofs_along_track(mesh);
  const assembly::System system(mesh, dofs);
  const statics::StaticResult state = statics::solve_static(system, system.initial_coordinates());
  ASSERT_TRUE(state.converged) << state.message;

  statics::ModalOptions options;
  options.mode_count = 10;  // each transverse mode twice: lateral (y) and vertical (z)
  const statics::ModalResult modal = statics::modal_analysis(system, state.q, options);
  ASSERT_TRUE(modal.converged) << modal.message;

  const double L = spec.span_length_m, T = spec.tension_N, rho_a = spec.mass_per_length_kg_per_m;
  const double EI = spec.bending_stiffness_Nm2;
  for (int n = 1; n <= 5; ++n) {
    const double k = n * std::numbers::pi / L;
    const double expected = n / (2 * L) * std::sqrt(T / rho_a) * std::sqrt(1 + k * k * EI / T);
    for (int direction = 0; direction < 2; ++direction) {
      const double f = modal.frequencies_hz(2 * (n - 1) + direction);
      // The reference is exact for this model (pinned ends, the tension exactly T, no rotary
      // inertia); 100 elements leave ≤ 6e-7 (mode 5). 1e-5 catches a mass wrong by the
      // pre-stretch λ (0.125 %) and the bending term itself (0.05 % at mode 5).
      EXPECT_NEAR(f, expected, 1e-5 * expected) << "mode " << n << ": " << f << " Hz vs " << expected;
    }
  }
  // The bending stiffness on its own: (f₅/f₅,string)² − 1 = k₅²·EI/T = 9.87e-4 (a string model
  // gives 0).
  const double k5 = 5 * std::numbers::pi / L, string5 = 5 / (2 * L) * std::sqrt(T / rho_a);
  const double bending = std::pow(modal.frequencies_hz(8) / string5, 2) - 1.0;
  EXPECT_NEAR(bending, k5 * k5 * EI / T, 0.01 * k5 * k5 * EI / T);
}

}  // namespace
}  // namespace ancat
