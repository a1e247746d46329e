#include "ancat/simulation/woodbury_coupling.hpp"

#include <algorithm>

#include <Eigen/Dense>

namespace ancat::simulation {

namespace {
constexpr std::size_t max_cached_columns = 48;  // A₀⁻¹·e_j kept for the DOFs under the pantographs
}

WoodburyCoupling::WoodburyCoupling(Index size, std::size_t pieces, BaseSolve solve)
    : size_(size), solve_(std::move(solve)), piece_columns_(pieces) {}

void WoodburyCoupling::clear() {
  dof_columns_.clear();
  for (auto& column : piece_columns_) column.reset();
}

const linalg::WindowedVector& WoodburyCoupling::dof_column(Index dof) const {
  ++solves_;
  auto found = dof_columns_.find(dof);
  if (found != dof_columns_.end()) {
    found->second.used = solves_;
    return found->second.column;
  }
  if (dof_columns_.size() >= max_cached_columns) {  // drop the least recently used half
    std::vector<long> stamps;
    for (const auto& [key, entry] : dof_columns_) stamps.push_back(entry.used);
    std::nth_element(stamps.begin(), stamps.begin() + static_cast<long>(stamps.size() / 2), stamps.end());
    const long cut = stamps[stamps.size() / 2];
    std::erase_if(dof_columns_, [cut](const auto& entry) { return entry.second.used < cut; });
  }
  VectorX unit = VectorX::Zero(size_), column;
  unit(dof) = 1.0;
  solve_(unit, column);
  CachedColumn& entry = dof_columns_[dof];
  entry.column = linalg::WindowedVector::trimmed(column);
  entry.used = solves_;
  return entry.column;
}

const linalg::WindowedVector& WoodburyCoupling::piece_column(std::size_t id,
                                                            const std::vector<std::pair<Index, double>>& b) const {
  std::unique_ptr<linalg::WindowedVector>& slot = piece_columns_[id];
  if (!slot) {
    VectorX direction = VectorX::Zero(size_), column;
    for (const auto& [dof, value] : b) direction(dof) = value;
    solve_(direction, column);
    slot = std::make_unique<linalg::WindowedVector>(linalg::WindowedVector::trimmed(column));
  }
  return *slot;
}

void WoodburyCoupling::correct(const std::vector<RankOneChange>& changes, VectorX& dx) const {
  if (changes.empty()) return;
  const auto m = static_cast<Index>(changes.size());
  auto z_at = [](const RankOneChange& change, Index i) {
    double value = 0.0;
    for (const auto& [column, c] : change.z) value += c * column->at(i);
    return value;
  };
  Eigen::MatrixXd capacitance(m, m);
  Eigen::VectorXd projected(m);
  for (Index i = 0; i < m; ++i) {
    const RankOneChange& row = changes[static_cast<std::size_t>(i)];
    projected(i) = 0.0;
    for (const auto& [dof, u] : row.u) projected(i) += u * dx(dof);
    for (Index j = 0; j < m; ++j) {
      double value = 0.0;
      for (const auto& [dof, u] : row.u) value += u * z_at(changes[static_cast<std::size_t>(j)], dof);
      capacitance(i, j) = value;
    }
    capacitance(i, i) += 1.0 / row.d;
  }
  const Eigen::VectorXd weights = capacitance.partialPivLu().solve(projected);
  for (Index j = 0; j < m; ++j)
    for (const auto& [column, c] : changes[static_cast<std::size_t>(j)].z) column->add_scaled_to(-weights(j) * c, dx);
}

}  // namespace ancat::simulation
