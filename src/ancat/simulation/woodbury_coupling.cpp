#include "ancat/simulation/woodbury_coupling.hpp"

#include <algorithm>
#include <limits>

#include <Eigen/Dense>

namespace ancat::simulation {

namespace {
constexpr std::size_t max_cached_columns = 48;  // A₀⁻¹·e_j kept for the DOFs under the pantographs
}

WoodburyCoupling::WoodburyCoupling(Index size, std::size_t pieces, BaseSolve solve, BlockSolve block, LocalSolve local)
    : size_(size),
      solve_(std::move(solve)),
      block_solve_(std::move(block)),
      local_solve_(std::move(local)),
      piece_columns_(pieces) {}

bool WoodburyCoupling::solve_local(const std::vector<std::pair<Index, double>>& b,
                                   linalg::WindowedVector& column) const {
  return local_solve_ && local_solve_(b, column);
}

void WoodburyCoupling::make_room(std::size_t count) const {
  if (dof_columns_.size() + count <= max_cached_columns) return;
  // Drop the least recently used half (at least `count`).
  std::vector<long> stamps;
  for (const auto& [key, entry] : dof_columns_) stamps.push_back(entry.used);
  const std::size_t keep = std::min(stamps.size() / 2, max_cached_columns - std::min(count, max_cached_columns));
  std::nth_element(stamps.begin(), stamps.begin() + static_cast<long>(stamps.size() - keep), stamps.end());
  const long cut = keep == 0 ? std::numeric_limits<long>::max() : stamps[stamps.size() - keep];
  std::erase_if(dof_columns_, [cut](const auto& entry) { return entry.second.used < cut; });
}

void WoodburyCoupling::prefetch(const std::vector<Index>& dofs) const {
  std::vector<Index> missing;
  for (Index dof : dofs)
    if (!has_dof_column(dof) && std::find(missing.begin(), missing.end(), dof) == missing.end())
      missing.push_back(dof);
  if (missing.empty()) return;
  if (local_solve_ || !block_solve_ || missing.size() == 1) {  // a local solve costs its window only
    for (Index dof : missing) dof_column(dof);
    return;
  }
  missing.resize(std::min(missing.size(), max_cached_columns / 2));
  make_room(missing.size());
  std::vector<VectorX> units(missing.size(), VectorX::Zero(size_)), columns(missing.size());
  std::vector<const VectorX*> rhs;
  std::vector<VectorX*> out;
  for (std::size_t i = 0; i < missing.size(); ++i) {
    units[i](missing[i]) = 1.0;
    rhs.push_back(&units[i]);
    out.push_back(&columns[i]);
  }
  block_solve_(rhs, out);
  for (std::size_t i = 0; i < missing.size(); ++i) {
    CachedColumn& entry = dof_columns_[missing[i]];
    entry.column = linalg::WindowedVector::trimmed(columns[i]);
    entry.used = ++solves_;
  }
}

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
  make_room(1);
  CachedColumn& entry = dof_columns_[dof];
  entry.used = solves_;
  if (solve_local({{dof, 1.0}}, entry.column)) return entry.column;
  VectorX unit = VectorX::Zero(size_), column;
  unit(dof) = 1.0;
  solve_(unit, column);
  entry.column = linalg::WindowedVector::trimmed(column);
  return entry.column;
}

const linalg::WindowedVector& WoodburyCoupling::piece_column(std::size_t id,
                                                            const std::vector<std::pair<Index, double>>& b) const {
  std::unique_ptr<linalg::WindowedVector>& slot = piece_columns_[id];
  if (!slot) {
    linalg::WindowedVector local;
    if (solve_local(b, local)) {
      slot = std::make_unique<linalg::WindowedVector>(std::move(local));
      return *slot;
    }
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
