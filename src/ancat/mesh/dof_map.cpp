#include "ancat/mesh/dof_map.hpp"

#include <algorithm>
#include <numeric>

#include "ancat/core/error.hpp"

namespace ancat::mesh {

DofMap::DofMap(const Mesh& mesh, const std::vector<Index>& order)
    : first_(mesh.nodes.size(), -1), sizes_(mesh.nodes.size(), 0) {
  ANCAT_ASSERT(order.size() == mesh.nodes.size());
  for (const Index node : order) {
    const auto n = static_cast<std::size_t>(node);
    first_[n] = count_;
    sizes_[n] = dofs_per_node(mesh.nodes[n].kind);
    count_ += sizes_[n];
  }
}

Index DofMap::dof(const DofRef& ref) const {
  const int component = static_cast<int>(ref.component);
  ANCAT_ASSERT(component < sizes_[static_cast<std::size_t>(ref.node)]);
  return first_[static_cast<std::size_t>(ref.node)] + component;
}

DofMap number_dofs_along_track(const Mesh& mesh) {
  std::vector<Index> order(mesh.nodes.size());
  std::iota(order.begin(), order.end(), Index{0});
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) {
    const Node& na = mesh.nodes[static_cast<std::size_t>(a)];
    const Node& nb = mesh.nodes[static_cast<std::size_t>(b)];
    if (na.position.x() != nb.position.x()) return na.position.x() < nb.position.x();
    return na.wire < nb.wire;
  });
  return DofMap(mesh, order);
}

DofMap number_dofs_in_node_order(const Mesh& mesh) {
  std::vector<Index> order(mesh.nodes.size());
  std::iota(order.begin(), order.end(), Index{0});
  return DofMap(mesh, order);
}

VectorX initial_coordinates(const Mesh& mesh, const DofMap& dofs) {
  VectorX q(dofs.dof_count());
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    const Node& node = mesh.nodes[n];
    const Index first = dofs.first_dofs()[n];
    q.segment<3>(first) = node.position;
    if (node.kind == NodeKind::ancf) q.segment<3>(first + 3) = node.slope;
  }
  return q;
}

}  // namespace ancat::mesh
