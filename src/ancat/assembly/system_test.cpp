#include "ancat/assembly/system.hpp"

#include <algorithm>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

namespace ancat::assembly {
namespace {

using mesh::Component;
using mesh::Mesh;
using mesh::NodeKind;

/// A small catenary-like structure with every element type: two 6-element wires, three droppers,
/// a steady arm, a clamp mass, a support spring, a coupled spring and fixed ends.
Mesh mixed_structure() {
  Mesh mesh;
  const double h = 1.0;
  for (int wire = 0; wire < 2; ++wire)
    for (int i = 0; i <= 6; ++i)
      mesh.add_node({NodeKind::ancf, Vec3(h * i, 0.0, 1.1 * wire), Vec3(1.001, 0, 0), wire});
  const Index arm_root = mesh.add_node({NodeKind::point, Vec3(3.0, 1.0, 0.1), Vec3::UnitX(), 2});
  const elements::AncfBeamSection contact{1.5e7, 195.0, 1.35}, messenger{1.164e7, 131.7, 1.07};
  for (int i = 0; i < 6; ++i) {
    mesh.beams.push_back({elements::AncfBeam(contact, h / 1.001), {i, i + 1}});
    mesh.beams.push_back({elements::AncfBeam(messenger, h / 1.001), {7 + i, 7 + i + 1}});
  }
  for (int i : {1, 3, 5}) mesh.cables.push_back({elements::TensionOnlyCable({1e5, 0.1}, 1.099), {i, 7 + i}});
  mesh.trusses.push_back({elements::Truss({2e6, 1.0}, 1.0), {3, arm_root}});
  mesh.masses.push_back({elements::LumpedMass{0.4}, {3}});
  mesh.ground_springs.push_back({{10, Component::z}, {5e4, 1.1}});
  mesh.coupled_springs.push_back({{2, Component::y}, {9, Component::y}, {1e3, 0.0}});
  for (Index node : {Index{0}, Index{6}, Index{7}, Index{13}})
    for (Component c : {Component::x, Component::y, Component::z}) mesh.fixed.push_back({node, c});
  for (Component c : {Component::x, Component::y, Component::z}) mesh.fixed.push_back({arm_root, c});
  mesh.loads.push_back({{4, Component::z}, 120.0, true});
  return mesh;
}

VectorX perturbed(const System& system, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  VectorX q = system.initial_coordinates();
  for (Index i = 0; i < q.size(); ++i)
    if (!system.fixed_mask()[static_cast<std::size_t>(i)]) q(i) += 0.01 * unit(generator);
  return q;
}

TEST(System, TangentMatchesCentralDifferencesOfResidual) {
  const Mesh mesh = mixed_structure();
  const System system(mesh, mesh::number_dofs_along_track(mesh));
  const VectorX q = perturbed(system, 4);
  VectorX residual;
  linalg::SparseMatrix tangent;
  system.residual_and_tangent(q, 0.7, residual, tangent);
  const Eigen::MatrixXd analytic(tangent);
  Eigen::MatrixXd fd(system.dof_count(), system.dof_count());
  for (Index j = 0; j < system.dof_count(); ++j) {
    VectorX plus = q, minus = q, r_plus, r_minus;
    const double step = 1e-7;
    plus(j) += step;
    minus(j) -= step;
    system.residual(plus, 0.7, r_plus);
    system.residual(minus, 0.7, r_minus);
    fd.col(j) = (r_plus - r_minus) / (2 * step);
    if (system.fixed_mask()[static_cast<std::size_t>(j)]) {  // eliminated DOF: unit column
      fd.col(j).setZero();
      fd(j, j) = 1.0;
    }
  }
  EXPECT_LT((analytic - fd).cwiseAbs().maxCoeff() / analytic.cwiseAbs().maxCoeff(), 1e-6);
}

TEST(System, FixedDofsAreEliminated) {
  const Mesh mesh = mixed_structure();
  const System system(mesh, mesh::number_dofs_along_track(mesh));
  VectorX residual;
  linalg::SparseMatrix tangent;
  system.residual_and_tangent(perturbed(system, 2), 1.0, residual, tangent);
  const Index fixed = system.dofs().dof({0, Component::z});
  EXPECT_EQ(residual(fixed), 0.0);
  EXPECT_EQ(tangent.coeff(fixed, fixed), 1.0);
  EXPECT_EQ(tangent.col(fixed).sum(), 1.0);
}

TEST(System, MassAndGravityGiveTotalWeight) {
  const Mesh mesh = mixed_structure();
  Mesh free_mesh = mesh;
  free_mesh.fixed.clear();
  const System system(free_mesh, mesh::number_dofs_along_track(free_mesh));
  double expected = 0.0;
  for (const auto& beam : mesh.beams)
    expected += beam.element.section().mass_per_length * beam.element.unstrained_length();
  for (const auto& cable : mesh.cables)
    expected += cable.element.section().mass_per_length * cable.element.unstrained_length();
  for (const auto& truss : mesh.trusses)
    expected += truss.element.section().mass_per_length * truss.element.unstrained_length();
  expected += 0.4;
  VectorX translation = VectorX::Zero(system.dof_count());
  for (std::size_t n = 0; n < free_mesh.nodes.size(); ++n)
    translation(system.dofs().dof(static_cast<Index>(n), 2)) = 1.0;
  linalg::SparseMatrix mass;
  system.mass_matrix(mass);
  EXPECT_NEAR(translation.dot(mass * translation), expected, 1e-12 * expected);
  EXPECT_NEAR(translation.dot(system.ramped_load()) - 120.0, -standard_gravity * expected, 1e-9);
}

TEST(System, CombinedMatrixIsLinearInItsFactors) {
  const Mesh mesh = mixed_structure();
  const System system(mesh, mesh::number_dofs_along_track(mesh));
  const VectorX q = perturbed(system, 9);
  linalg::SparseMatrix k, m, combined;
  system.combined_matrix(q, 1.0, 0.0, k);
  system.mass_matrix(m);
  system.combined_matrix(q, 0.25, 4e7, combined);
  const Eigen::MatrixXd expected = 0.25 * Eigen::MatrixXd(k) + 4e7 * Eigen::MatrixXd(m);
  Eigen::MatrixXd difference = Eigen::MatrixXd(combined) - expected;
  for (Index i = 0; i < system.dof_count(); ++i)
    if (system.fixed_mask()[static_cast<std::size_t>(i)]) difference(i, i) = 0.0;  // both set to 1
  EXPECT_LT(difference.cwiseAbs().maxCoeff(), 1e-6);
}

TEST(System, WeightedDampingWithUniformWeightsIsRayleigh) {
  const Mesh mesh = mixed_structure();
  const System system(mesh, mesh::number_dofs_along_track(mesh));
  const VectorX q = perturbed(system, 10);
  linalg::SparseMatrix rayleigh, weighted;
  system.combined_matrix(q, 1e-4, 0.0125, rayleigh);
  system.weighted_damping(q, [](const ElementNode&) { return NodeDamping{0.0125, 1e-4}; }, weighted);
  Eigen::MatrixXd difference = Eigen::MatrixXd(weighted) - Eigen::MatrixXd(rayleigh);
  for (Index i = 0; i < system.dof_count(); ++i)
    if (system.fixed_mask()[static_cast<std::size_t>(i)]) difference(i, i) = 0.0;  // 1 in combined_matrix
  EXPECT_LT(difference.cwiseAbs().maxCoeff(), 1e-9 * Eigen::MatrixXd(rayleigh).cwiseAbs().maxCoeff());
}

TEST(System, WeightedDampingScalesTheRowsOfEachNode) {
  // β only on node slot 1 of the beams (and nothing elsewhere): the rows of every beam's first node
  // get no stiffness-proportional damping from that beam, so a node that is only ever slot 0 (the
  // first node of each wire) has zero rows, while its column still holds the neighbour's terms.
  const Mesh mesh = mixed_structure();
  const System system(mesh, mesh::number_dofs_along_track(mesh));
  const VectorX q = perturbed(system, 11);
  linalg::SparseMatrix damping;
  system.weighted_damping(
      q,
      [](const ElementNode& at) {
        return NodeDamping{0.0, at.kind == ElementKind::beam && at.slot == 1 ? 1.0 : 0.0};
      },
      damping);
  const Eigen::MatrixXd c(damping);
  // Node 1 of wire 0 is slot 1 of beam 0 and slot 0 of beam 2: its rows hold beam 0's K rows only.
  linalg::SparseMatrix stiffness;
  system.combined_matrix(q, 1.0, 0.0, stiffness);
  const Index z1 = system.dofs().dof(1, 2), z2 = system.dofs().dof(2, 2);
  EXPECT_NE(c(z1, z1), 0.0);
  EXPECT_NE(c(z2, z1), 0.0);
  EXPECT_NE(c(z1, z2), c(z2, z1));  // not symmetric
  EXPECT_LT(std::abs(c(z1, z1)), std::abs(Eigen::MatrixXd(stiffness)(z1, z1)));  // half of the assembly
  // Node 0 is only ever slot 0: its free rows are exactly zero.
  int free_rows = 0;
  for (int component = 0; component < 6; ++component) {
    const Index row = system.dofs().dof(0, component);
    if (row < 0 || system.fixed_mask()[static_cast<std::size_t>(row)]) continue;
    ++free_rows;
    EXPECT_EQ(c.row(row).cwiseAbs().maxCoeff(), 0.0) << "component " << component;
  }
  EXPECT_GE(free_rows, 2);
  // The slots split the beams' damping: β on slot 1 plus β on slot 0 is β on every beam node.
  const auto beams_on = [&](int slot) {
    linalg::SparseMatrix out;
    system.weighted_damping(
        q,
        [slot](const ElementNode& at) {
          return NodeDamping{0.0, at.kind == ElementKind::beam && (slot < 0 || at.slot == slot) ? 1.0 : 0.0};
        },
        out);
    return Eigen::MatrixXd(out);
  };
  const Eigen::MatrixXd sum = beams_on(1) + beams_on(0), all = beams_on(-1);
  EXPECT_LT((sum - all).cwiseAbs().maxCoeff(), 1e-12 * all.cwiseAbs().maxCoeff());
}

TEST(System, AlongTrackNumberingIsBanded) {
  const Mesh mesh = mixed_structure();
  const System along(mesh, mesh::number_dofs_along_track(mesh));
  const System in_order(mesh, mesh::number_dofs_in_node_order(mesh));
  const auto band_along = linalg::bandwidth_of(along.pattern());
  const auto band_order = linalg::bandwidth_of(in_order.pattern());
  EXPECT_LE(band_along.lower, 30);
  EXPECT_GT(band_order.lower, band_along.lower);
}

/// Entry for entry equality of two sparse matrices (pattern and values).
void expect_identical(const linalg::SparseMatrix& a, const linalg::SparseMatrix& b) {
  ASSERT_EQ(a.nonZeros(), b.nonZeros());
  ASSERT_EQ(a.outerSize(), b.outerSize());
  for (Index c = 0; c <= a.outerSize(); ++c) ASSERT_EQ(a.outerIndexPtr()[c], b.outerIndexPtr()[c]);
  for (Index k = 0; k < a.nonZeros(); ++k) {
    ASSERT_EQ(a.innerIndexPtr()[k], b.innerIndexPtr()[k]);
    ASSERT_EQ(a.valuePtr()[k], b.valuePtr()[k]);
  }
}

TEST(System, RenumberedIsTheSystemBuiltOnTheRenumberedMapBitwise) {
  // The moving-first numbering of the dynamic phase permutes a built system; every array must be
  // what a system assembled on the renumbered map holds, and every product the same bit for bit.
  Mesh mesh = mixed_structure();
  const mesh::DofMap along = mesh::number_dofs_along_track(mesh);
  System original(mesh, along);
  original.set_beam_length(3, 0.98);  // a changed parameter travels with the mesh copy
  original.refresh_loads();
  const Index n = original.dof_count();
  std::vector<Index> new_index(static_cast<std::size_t>(n));
  std::mt19937 generator(5);
  std::iota(new_index.begin(), new_index.end(), Index{0});
  std::shuffle(new_index.begin(), new_index.end(), generator);
  const System permuted = original.renumbered(new_index);
  const System built(original.mesh(), along.renumbered(new_index));
  expect_identical(permuted.pattern(), built.pattern());
  for (std::size_t s = 0; s < 6; ++s) {
    const auto kind = static_cast<ElementKind>(s);
    EXPECT_EQ(permuted.set(kind).dofs(), built.set(kind).dofs());
    EXPECT_EQ(permuted.set(kind).scatter_map(), built.set(kind).scatter_map());
  }
  EXPECT_EQ(permuted.fixed_mask(), built.fixed_mask());
  for (Index i = 0; i < n; ++i) {
    EXPECT_EQ(permuted.constant_load()(i), built.constant_load()(i));
    EXPECT_EQ(permuted.ramped_load()(i), built.ramped_load()(i));
  }
  const VectorX q = perturbed(original, 3);
  VectorX p(n);
  for (Index i = 0; i < n; ++i) p(new_index[static_cast<std::size_t>(i)]) = q(i);
  linalg::SparseMatrix a, b;
  permuted.mass_matrix(a);
  built.mass_matrix(b);
  expect_identical(a, b);
  permuted.combined_matrix(p, 0.7, 3.0, a);
  built.combined_matrix(p, 0.7, 3.0, b);
  expect_identical(a, b);
  VectorX r_permuted, r_built, r_original;
  permuted.residual(p, 0.8, r_permuted);
  built.residual(p, 0.8, r_built);
  original.residual(q, 0.8, r_original);
  for (Index i = 0; i < n; ++i) {
    EXPECT_EQ(r_permuted(i), r_built(i));
    EXPECT_EQ(r_permuted(new_index[static_cast<std::size_t>(i)]), r_original(i));  // per-DOF sums: the same order
  }
  EXPECT_EQ(permuted.potential_energy(p, 0.8), built.potential_energy(p, 0.8));
}

}  // namespace
}  // namespace ancat::assembly
