#include "ancat/contact/contact_wire.hpp"

#include <algorithm>

namespace ancat::contact {

ContactWire::ContactWire(const assembly::System& system, std::vector<Index> nodes, std::vector<Index> beams)
    : system_(system), beams_(std::move(beams)) {
  for (Index node : nodes) x_.push_back(system.mesh().nodes[static_cast<std::size_t>(node)].position.x());
}

WirePoint ContactWire::locate(double x) const {
  const auto upper = std::upper_bound(x_.begin(), x_.end(), x);
  std::size_t k = upper == x_.begin() ? 0 : static_cast<std::size_t>(upper - x_.begin()) - 1;
  k = std::min(k, beams_.size() - 1);
  WirePoint point;
  point.beam = beams_[k];
  point.xi = std::clamp((x - x_[k]) / (x_[k + 1] - x_[k]), 0.0, 1.0);
  const Index* dofs = system_.beam_dofs(point.beam);
  for (int i = 0; i < 4; ++i) point.z_dofs[static_cast<std::size_t>(i)] = dofs[3 * i + 2];
  point.shape = system_.mesh().beams[static_cast<std::size_t>(point.beam)].element.shape_values(point.xi);
  return point;
}

double ContactWire::height(const WirePoint& point, const VectorX& q) const {
  double z = 0.0;
  for (std::size_t i = 0; i < 4; ++i) z += point.shape[i] * q(point.z_dofs[i]);
  return z;
}

}  // namespace ancat::contact
