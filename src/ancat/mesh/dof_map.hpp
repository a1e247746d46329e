#pragma once
/// \file
/// Global DOF numbering. Numbering nodes in order of their x coordinate (interleaving the wires)
/// keeps every element's DOFs close together, so global matrices are banded (methods.md §3.3).

#include <vector>

#include "ancat/mesh/mesh.hpp"

namespace ancat::mesh {

/// Map from (node, component) to global DOF index.
class DofMap {
 public:
  /// Numbering with nodes taken in `order` (a permutation of all node indices). A node that shares
  /// its position with another gets only its slope DOFs; its position maps to the other's.
  DofMap(const Mesh& mesh, const std::vector<Index>& order);

  /// Global index of a DOF; the component must exist on the node.
  Index dof(const DofRef& ref) const;
  /// Global index of component `component` (0–5) of node `node`.
  Index dof(Index node, int component) const {
    return map_[static_cast<std::size_t>(node)][static_cast<std::size_t>(component)];
  }
  /// Total number of DOFs.
  Index dof_count() const { return count_; }
  /// Number of nodes mapped.
  Index node_count() const { return static_cast<Index>(map_.size()); }
  /// The same DOFs under new indices: DOF i becomes `new_index[i]` (a permutation of 0 … dof_count()−1).
  DofMap renumbered(const std::vector<Index>& new_index) const;

 private:
  std::vector<std::array<Index, 6>> map_;  // −1 where a node has no such component
  Index count_ = 0;
};

/// Numbering along the track: nodes sorted by x (ties by wire, then node index).
DofMap number_dofs_along_track(const Mesh& mesh);

/// Numbering in node-creation order (for comparison in benchmarks and tests).
DofMap number_dofs_in_node_order(const Mesh& mesh);

/// Initial DOF vector from the nodes' reference positions and slopes.
VectorX initial_coordinates(const Mesh& mesh, const DofMap& dofs);

}  // namespace ancat::mesh
