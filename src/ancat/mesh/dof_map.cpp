#include "ancat/mesh/dof_map.hpp"

#include <algorithm>
#include <numeric>

#include "ancat/core/error.hpp"

namespace ancat::mesh {

DofMap::DofMap(const Mesh& mesh, const std::vector<Index>& order) {
  ANCAT_ASSERT(order.size() == mesh.nodes.size());
  std::array<Index, 6> none;
  none.fill(-1);
  map_.assign(mesh.nodes.size(), none);
  for (const Index node : order) {
    const auto n = static_cast<std::size_t>(node);
    const Node& info = mesh.nodes[n];
    const bool shared = info.shares_position_with >= 0;
    const int count = dofs_per_node(info.kind);
    for (int c = shared ? 3 : 0; c < count; ++c) map_[n][static_cast<std::size_t>(c)] = count_++;
  }
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    const Index master = mesh.nodes[n].shares_position_with;
    if (master < 0) continue;
    ANCAT_ASSERT(mesh.nodes[static_cast<std::size_t>(master)].shares_position_with < 0);
    for (std::size_t c = 0; c < 3; ++c) map_[n][c] = map_[static_cast<std::size_t>(master)][c];
  }
}

DofMap DofMap::renumbered(const std::vector<Index>& new_index) const {
  ANCAT_ASSERT(static_cast<Index>(new_index.size()) == count_);
  std::vector<char> taken(new_index.size(), 0);
  for (const Index i : new_index) {
    ANCAT_ASSERT(i >= 0 && i < count_ && !taken[static_cast<std::size_t>(i)]);
    taken[static_cast<std::size_t>(i)] = 1;
  }
  DofMap out = *this;
  for (auto& node : out.map_)
    for (Index& dof : node)
      if (dof >= 0) dof = new_index[static_cast<std::size_t>(dof)];
  return out;
}

Index DofMap::dof(const DofRef& ref) const {
  const Index index = dof(ref.node, static_cast<int>(ref.component));
  ANCAT_ASSERT(index >= 0);
  return index;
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
    const auto index = static_cast<Index>(n);
    if (node.shares_position_with < 0)
      for (int c = 0; c < 3; ++c) q(dofs.dof(index, c)) = node.position(c);
    if (node.kind == NodeKind::ancf)
      for (int c = 0; c < 3; ++c) q(dofs.dof(index, 3 + c)) = node.slope(c);
  }
  return q;
}

}  // namespace ancat::mesh
