#include "ancat/damping/spatial_damping.hpp"

#include <algorithm>
#include <stdexcept>

#include "ancat/mesh/catenary_mesh.hpp"

namespace ancat::damping {

Wire wire_of_node(const mesh::Mesh& mesh, Index node) {
  switch (mesh.nodes[static_cast<std::size_t>(node)].wire) {
    case mesh::messenger_wire:
      return Wire::messenger;
    case mesh::stitch_wire:
      return Wire::stitch;
    default:
      return Wire::contact;
  }
}

SpatialDamping::SpatialDamping(DampingProfile profile, std::vector<double> support_x, bool symmetric_part)
    : profile_(std::move(profile)), support_x_(std::move(support_x)), symmetric_part_(symmetric_part) {
  if (support_x_.size() < 2 || !std::is_sorted(support_x_.begin(), support_x_.end()))
    throw std::invalid_argument("SpatialDamping: needs ascending support positions of at least one span");
}

double SpatialDamping::eta(double x) const {
  const auto upper = std::upper_bound(support_x_.begin(), support_x_.end(), x);
  std::size_t k = static_cast<std::size_t>(std::max<long>(0, upper - support_x_.begin() - 1));
  k = std::min(k, support_x_.size() - 2);
  return std::clamp((x - support_x_[k]) / (support_x_[k + 1] - support_x_[k]), 0.0, 1.0);
}

assembly::NodeDamping SpatialDamping::node_damping(const mesh::Mesh& mesh, Index node) const {
  const double x = mesh.nodes[static_cast<std::size_t>(node)].position.x();
  return profile_.of(wire_of_node(mesh, node)).at(eta(x));
}

void SpatialDamping::assemble(const assembly::System& system, const VectorX& q_static,
                              linalg::SparseMatrix& C) const {
  const mesh::Mesh& mesh = system.mesh();
  const auto weights = [&](const assembly::ElementNode& at) { return node_damping(mesh, at.node); };
  system.weighted_damping(q_static, weights, C);
  if (symmetric_part_) {
    const linalg::SparseMatrix transposed = C.transpose();
    const double* t = transposed.valuePtr();  // same symmetric pattern, same value order
    double* c = C.valuePtr();
    for (Index k = 0; k < C.nonZeros(); ++k) c[k] = 0.5 * (c[k] + t[k]);
  }
}

}  // namespace ancat::damping
