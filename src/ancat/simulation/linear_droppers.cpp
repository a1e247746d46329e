#include "ancat/simulation/linear_droppers.hpp"

#include <stdexcept>

#include <Eigen/SparseCore>

namespace ancat::simulation {

LinearDroppers::LinearDroppers(const assembly::System& system, const VectorX& q_static) {
  const std::vector<char>& fixed = system.fixed_mask();
  for (Index k = 0; k < static_cast<Index>(system.mesh().cables.size()); ++k) {
    const elements::TensionOnlyCable& cable = system.mesh().cables[static_cast<std::size_t>(k)].element;
    const elements::AxialBar::Vector e = system.cable_coordinates(k, q_static);
    const Vec3 axis = e.segment<3>(3) - e.segment<3>(0);
    const Vec3 n = axis / axis.norm();
    Dropper d;
    for (int i = 0; i < 6; ++i) {
      d.dofs[static_cast<std::size_t>(i)] = system.cable_dofs(k)[i];
      d.b[static_cast<std::size_t>(i)] = i < 3 ? -n(i) : n(i - 3);
      d.q_static[static_cast<std::size_t>(i)] = e(i);
      if (!fixed[static_cast<std::size_t>(d.dofs[static_cast<std::size_t>(i)])])
        d.direction.emplace_back(d.dofs[static_cast<std::size_t>(i)], d.b[static_cast<std::size_t>(i)]);
    }
    d.strain_static = cable.strain(e);
    d.inverse_length = 1.0 / cable.unstrained_length();
    d.axial_stiffness = cable.section().axial_stiffness;
    d.slack_ratio = cable.slack_stiffness_ratio();
    d.slack_change = (d.slack_ratio - 1.0) * d.axial_stiffness * d.inverse_length;
    droppers_.push_back(std::move(d));
  }
}

double LinearDroppers::strain(std::size_t index, const VectorX& q) const {
  const Dropper& d = droppers_[index];
  double stretch = 0.0;
  for (std::size_t i = 0; i < 6; ++i) stretch += d.b[i] * (q(d.dofs[i]) - d.q_static[i]);
  return d.strain_static + stretch * d.inverse_length;
}

void LinearDroppers::add_taut_stiffness(linalg::SparseMatrix& matrix) const {
  std::vector<Eigen::Triplet<double>> entries;
  for (const Dropper& d : droppers_) {
    const double k = d.axial_stiffness * d.inverse_length;
    for (const auto& [row, b_row] : d.direction)
      for (const auto& [col, b_col] : d.direction) entries.emplace_back(row, col, k * b_row * b_col);
  }
  linalg::SparseMatrix stiffness(matrix.rows(), matrix.cols());
  stiffness.setFromTriplets(entries.begin(), entries.end());
  const Index before = matrix.nonZeros();
  matrix += stiffness;
  if (matrix.nonZeros() != before)
    throw std::logic_error("LinearDroppers: a dropper coupling is not in the system's pattern");
}

void LinearDroppers::add_slack_corrections(const VectorX& q, double factor, VectorX& out,
                                           std::vector<char>& slack) const {
  slack.resize(droppers_.size());
  for (std::size_t index = 0; index < droppers_.size(); ++index) {
    const double eps = strain(index, q);
    slack[index] = eps <= 0.0;
    if (!slack[index]) continue;
    const Dropper& d = droppers_[index];
    const double correction = factor * (d.slack_ratio - 1.0) * d.axial_stiffness * eps;
    for (const auto& [dof, b] : d.direction) out(dof) += correction * b;
  }
}

}  // namespace ancat::simulation
