// Cantilever and bar statics against Euler–Bernoulli beam theory and the exact large-deflection
// elastica (Bisshopp & Drucker, Q. Appl. Math. 3, 1945).

#include <gtest/gtest.h>

#include "ancat/assembly/system.hpp"
#include "ancat/statics/newton_solver.hpp"

namespace ancat {
namespace {

using mesh::Component;

struct Cantilever {
  double length = 2.0;             // m
  double axial_stiffness = 1.5e7;  // N
  double bending_stiffness = 150;  // N·m²
  int elements = 4;
};

/// Straight cantilever along x, clamped at x = 0, no gravity. The clamp fixes the position and the
/// slope direction (r'_y = r'_z = 0); r'_x stays free, or the clamp would also forbid axial
/// stretching at the root.
mesh::Mesh cantilever_mesh(const Cantilever& c) {
  mesh::Mesh mesh;
  mesh.gravity = Vec3::Zero();
  const double h = c.length / c.elements;
  for (int i = 0; i <= c.elements; ++i)
    mesh.add_node({mesh::NodeKind::ancf, Vec3(h * i, 0, 0), Vec3::UnitX(), 0});
  for (int i = 0; i < c.elements; ++i)
    mesh.beams.push_back({elements::AncfBeam({c.axial_stiffness, c.bending_stiffness, 1.0}, h), {i, i + 1}});
  for (Component component :
       {Component::x, Component::y, Component::z, Component::slope_y, Component::slope_z})
    mesh.fixed.push_back({0, component});
  return mesh;
}

statics::StaticResult solve(const mesh::Mesh& mesh, const mesh::DofMap& dofs, int load_steps = 1) {
  const assembly::System system(mesh, dofs);
  statics::NewtonOptions options;
  options.load_steps = load_steps;
  return statics::solve_static(system, system.initial_coordinates(), options);
}

TEST(Cantilever, SmallTipLoadMatchesBeamTheory) {
  const Cantilever c;
  mesh::Mesh mesh = cantilever_mesh(c);
  const double load = 0.05;  // N, deflection ≈ 1e-3 m ≪ L
  mesh.loads.push_back({{c.elements, Component::z}, load, true});
  const mesh::DofMap dofs = mesh::number_dofs_along_track(mesh);
  const statics::StaticResult result = solve(mesh, dofs);
  ASSERT_TRUE(result.converged) << result.message;
  const double expected = load * c.length * c.length * c.length / (3.0 * c.bending_stiffness);
  // Cubic Hermite elements are nodally exact for a tip load; the geometric nonlinearity is of order
  // θ² ≈ 4e-7 here: 1e-5 would catch a bending stiffness wrong by far less than 1 % (measured
  // −2.7e-7 for both).
  EXPECT_NEAR(result.q(dofs.dof(c.elements, 2)), expected, 1e-5 * expected);
  // Tip slope P·L²/(2EI).
  EXPECT_NEAR(result.q(dofs.dof(c.elements, 5)), load * c.length * c.length / (2 * c.bending_stiffness),
              1e-5 * load * c.length * c.length / (2 * c.bending_stiffness));
}

TEST(Cantilever, AxialPullMatchesBarTheory) {
  const Cantilever c;
  mesh::Mesh mesh = cantilever_mesh(c);
  const double load = 1500.0;  // N
  mesh.loads.push_back({{c.elements, Component::x}, load, true});
  const mesh::DofMap dofs = mesh::number_dofs_along_track(mesh);
  const statics::StaticResult result = solve(mesh, dofs);
  ASSERT_TRUE(result.converged) << result.message;
  const double elongation = result.q(dofs.dof(c.elements, 0)) - c.length;
  const double linear = load * c.length / c.axial_stiffness;
  EXPECT_NEAR(elongation, linear, 0.005 * linear);
  // Exactly, for the Green strain: F = EA·½(λ² − 1)·λ.
  const double lambda = 1.0 + elongation / c.length;
  EXPECT_NEAR(c.axial_stiffness * 0.5 * (lambda * lambda - 1.0) * lambda, load, 1e-6 * load);
}

TEST(Cantilever, LargeTipLoadMatchesElastica) {
  // P·L²/EI = 1: tip deflection 0.30172·L, horizontal shortening 0.05643·L (Bisshopp & Drucker).
  Cantilever c;
  c.length = 1.0;
  c.bending_stiffness = 1.0;
  c.axial_stiffness = 1e7;
  c.elements = 32;  // 16: 5.7e-5 from the reference, 32: 4e-7 (64: 8e-7, the reference's rounding)
  mesh::Mesh mesh = cantilever_mesh(c);
  mesh.loads.push_back({{c.elements, Component::z}, 1.0, true});
  const mesh::DofMap dofs = mesh::number_dofs_along_track(mesh);
  const statics::StaticResult result = solve(mesh, dofs, 4);
  ASSERT_TRUE(result.converged) << result.message;
  // The references are given to 5 digits (±5e-6): 1e-5 absolute.
  EXPECT_NEAR(result.q(dofs.dof(c.elements, 2)), 0.30172, 1e-5);
  EXPECT_NEAR(c.length - result.q(dofs.dof(c.elements, 0)), 0.05643, 1e-5);
}

}  // namespace
}  // namespace ancat
