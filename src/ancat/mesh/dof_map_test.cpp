#include "ancat/mesh/dof_map.hpp"

#include <gtest/gtest.h>

#include "ancat/mesh/wire_mesh.hpp"

namespace ancat::mesh {
namespace {

/// Two parallel wires created one after the other, joined by a bar every 5th node.
Mesh two_wires(int nodes_per_wire) {
  Mesh mesh;
  for (int wire = 0; wire < 2; ++wire)
    for (int i = 0; i < nodes_per_wire; ++i)
      mesh.add_node({NodeKind::ancf, Vec3(0.5 * i, 0.0, 1.2 * wire), Vec3::UnitX(), wire});
  const elements::AncfBeamSection section{1e7, 150.0, 1.0};
  for (int wire = 0; wire < 2; ++wire)
    for (int i = 0; i + 1 < nodes_per_wire; ++i)
      mesh.beams.push_back(
          {elements::AncfBeam(section, 0.5), {wire * nodes_per_wire + i, wire * nodes_per_wire + i + 1}});
  for (int i = 0; i < nodes_per_wire; i += 5)
    mesh.cables.push_back({elements::TensionOnlyCable({1e5, 0.1}, 1.2), {i, nodes_per_wire + i}});
  return mesh;
}

TEST(DofMap, AlongTrackNumberingInterleavesWires) {
  const Mesh mesh = two_wires(40);
  const DofMap along = number_dofs_along_track(mesh);
  EXPECT_EQ(along.dof_count(), 2 * 40 * 6);
  // Node i of wire 0 and node i of wire 1 are neighbours in the numbering.
  EXPECT_EQ(along.dof(40 + 7, 0) - along.dof(7, 0), 6);
  EXPECT_EQ(along.dof({3, Component::slope_z}), along.dof(3, 0) + 5);
  const DofMap in_order = number_dofs_in_node_order(mesh);
  EXPECT_EQ(in_order.dof(40, 0), 240);
}

TEST(DofMap, RenumberedMapsEveryDofThroughThePermutation) {
  const Mesh mesh = two_wires(6);
  const DofMap along = number_dofs_along_track(mesh);
  const Index n = along.dof_count();
  std::vector<Index> reversed(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) reversed[static_cast<std::size_t>(i)] = n - 1 - i;
  const DofMap renumbered = along.renumbered(reversed);
  EXPECT_EQ(renumbered.dof_count(), n);
  for (Index node = 0; node < along.node_count(); ++node)
    for (int c = 0; c < 6; ++c)
      EXPECT_EQ(renumbered.dof(node, c), along.dof(node, c) < 0 ? -1 : n - 1 - along.dof(node, c));
  const VectorX q = initial_coordinates(mesh, along), p = initial_coordinates(mesh, renumbered);
  for (Index i = 0; i < n; ++i) EXPECT_EQ(p(n - 1 - i), q(i));
}

TEST(DofMap, InitialCoordinatesCarryPositionsAndSlopes) {
  const Mesh mesh = two_wires(4);
  const DofMap dofs = number_dofs_along_track(mesh);
  const VectorX q = initial_coordinates(mesh, dofs);
  EXPECT_DOUBLE_EQ(q(dofs.dof(5, 2)), 1.2);
  EXPECT_DOUBLE_EQ(q(dofs.dof(5, 0)), 0.5);
  EXPECT_DOUBLE_EQ(q(dofs.dof(5, 3)), 1.0);
}

TEST(WireMesh, StretchGivesTheDesignTension) {
  const double lambda = stretch_for_tension(15000.0, 1.2e7);
  EXPECT_NEAR(1.2e7 * 0.5 * (lambda * lambda - 1.0) * lambda, 15000.0, 1e-8);
  model::WireSpec spec;
  spec.element_count = 10;
  const Mesh mesh = discretize_wire(spec);
  EXPECT_EQ(mesh.nodes.size(), 11u);
  EXPECT_EQ(mesh.beams.size(), 10u);
  double total_unstrained = 0.0;
  for (const auto& beam : mesh.beams) total_unstrained += beam.element.unstrained_length();
  EXPECT_NEAR(total_unstrained * lambda, spec.span_length_m, 1e-12);
  EXPECT_EQ(wire_node_nearest(spec, 24.0), 5);
}

}  // namespace
}  // namespace ancat::mesh

namespace ancat::mesh {
namespace {

TEST(DofMap, PinnedNodeSharesPositionButNotSlope) {
  Mesh mesh;
  const Index a = mesh.add_node({NodeKind::ancf, Vec3(1, 0, 6), Vec3(1, 0, 0.1), 0});
  Node pinned{NodeKind::ancf, Vec3(1, 0, 6), Vec3(1, 0, -0.2), 1};
  pinned.shares_position_with = a;
  const Index b = mesh.add_node(pinned);
  const DofMap dofs = number_dofs_along_track(mesh);
  EXPECT_EQ(dofs.dof_count(), 9);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(dofs.dof(b, c), dofs.dof(a, c));
  EXPECT_NE(dofs.dof(b, 5), dofs.dof(a, 5));
  const VectorX q = initial_coordinates(mesh, dofs);
  EXPECT_DOUBLE_EQ(q(dofs.dof(b, 5)), -0.2);
  EXPECT_DOUBLE_EQ(q(dofs.dof(a, 5)), 0.1);
}

}  // namespace
}  // namespace ancat::mesh
