// The iteration matrix of InteractionProblem: factorisation, the block solve and the rank-one
// changes (contact springs, slack droppers) by the Woodbury identity.

#include <algorithm>
#include <stdexcept>

#include "ancat/simulation/interaction_problem.hpp"

namespace ancat::simulation {

namespace {
constexpr std::size_t max_cached_columns = 48;  // A₀⁻¹·e_j kept for the DOFs under the pantographs
}

void InteractionProblem::build_moving_pattern() {
  moving_.clear();
  std::vector<int> position(static_cast<std::size_t>(catenary_size_), -1);
  for (Index i = 0; i < catenary_size_; ++i)
    if (!held_[static_cast<std::size_t>(i)]) {
      position[static_cast<std::size_t>(i)] = static_cast<int>(moving_.size());
      moving_.push_back(i);
    }
  // The pattern restricted to the moving DOFs; rows stay sorted since the map is monotone.
  const int* outer = mass_.outerIndexPtr();
  const int* inner = mass_.innerIndexPtr();
  to_moving_value_.assign(static_cast<std::size_t>(mass_.nonZeros()), -1);
  std::vector<int> moving_outer(moving_.size() + 1, 0), moving_inner;
  for (std::size_t c = 0; c < moving_.size(); ++c) {
    for (int k = outer[moving_[c]]; k < outer[moving_[c] + 1]; ++k) {
      const int row = position[static_cast<std::size_t>(inner[k])];
      if (row < 0) continue;
      to_moving_value_[static_cast<std::size_t>(k)] = static_cast<int>(moving_inner.size());
      moving_inner.push_back(row);
    }
    moving_outer[c + 1] = static_cast<int>(moving_inner.size());
  }
  const auto m = static_cast<Index>(moving_.size());
  std::vector<double> zeros(moving_inner.size(), 0.0);
  moving_matrix_ = Eigen::Map<const linalg::SparseMatrix>(
      m, m, static_cast<Index>(moving_inner.size()), moving_outer.data(), moving_inner.data(), zeros.data());
}

bool InteractionProblem::factorize(double /*t*/, const VectorX& q, double c_K, double c_C, double c_M) {
  const bool nonlinear = formulation_ == Formulation::nonlinear;
  if (nonlinear) {
    catenary_q_ = q.head(catenary_size_);
    system_.combined_matrix(catenary_q_, c_K, c_M, matrix_);
    if (matrix_.nonZeros() != mass_.nonZeros())
      throw std::logic_error("InteractionProblem: iteration matrix off the system's pattern");
  }
  // c_K·K + c_C·C + c_M·M on the moving DOFs.
  const double* k = nonlinear ? matrix_.valuePtr() : linear_stiffness_.valuePtr();
  const double* m = mass_.valuePtr();
  const double* c = damping_.valuePtr();
  double* values = moving_matrix_.valuePtr();
  for (std::size_t g = 0; g < to_moving_value_.size(); ++g) {
    const int index = to_moving_value_[g];
    if (index < 0) continue;
    values[index] = (nonlinear ? k[g] : c_K * k[g] + c_M * m[g]) + c_C * c[g];
  }
  if (!analyzed_) {
    solver_->analyze(moving_matrix_);
    analyzed_ = true;
  }
  if (solver_->factorize(moving_matrix_) != linalg::SolverStatus::success) return false;
  blocks_.factorize(c_K, c_C, c_M);
  dof_columns_.clear();
  for (auto& column : dropper_columns_) column.reset();
  stiffness_factor_ = c_K;
  return true;
}

void InteractionProblem::solve_blocks(const VectorX& r, VectorX& dx) const {
  const auto m = static_cast<Index>(moving_.size());
  moving_rhs_.resize(m);
  for (Index i = 0; i < m; ++i) moving_rhs_(i) = r(moving_[static_cast<std::size_t>(i)]);
  solver_->solve(moving_rhs_, moving_solution_);
  dx.setZero(size_);
  for (Index i = 0; i < m; ++i) dx(moving_[static_cast<std::size_t>(i)]) = moving_solution_(i);
  blocks_.solve(r, dx);
}

const linalg::WindowedVector& InteractionProblem::dof_column(Index dof) const {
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
  solve_blocks(unit, column);
  CachedColumn& entry = dof_columns_[dof];
  entry.column = linalg::WindowedVector::trimmed(column);
  entry.used = solves_;
  return entry.column;
}

const linalg::WindowedVector& InteractionProblem::dropper_column(std::size_t d) const {
  std::unique_ptr<linalg::WindowedVector>& slot = dropper_columns_[d];
  if (!slot) {
    VectorX b = VectorX::Zero(size_), column;
    for (const auto& [dof, value] : droppers_->direction(d)) b(dof) = value;
    solve_blocks(b, column);
    slot = std::make_unique<linalg::WindowedVector>(linalg::WindowedVector::trimmed(column));
  }
  return *slot;
}

std::vector<InteractionProblem::RankOne> InteractionProblem::active_changes() const {
  std::vector<RankOne> changes;
  const std::vector<char>& fixed = system_.fixed_mask();
  for (std::size_t p = 0; p < pantographs_.size(); ++p) {
    if (!in_contact_[p]) continue;
    // Contact spring c_K·k_s·u·uᵀ, u = S(ξ) on the wire's z DOFs and −1 on the head.
    RankOne change;
    change.d = stiffness_factor_ * pantographs_[p].spec.contact_stiffness_N_per_m;
    const contact::WirePoint& point = contact_point_[p];
    for (std::size_t i = 0; i < 4; ++i) {
      if (fixed[static_cast<std::size_t>(point.z_dofs[i])] || point.shape[i] == 0.0) continue;
      change.u.emplace_back(point.z_dofs[i], point.shape[i]);
      change.z.emplace_back(&dof_column(point.z_dofs[i]), point.shape[i]);
    }
    change.u.emplace_back(blocks_.offset(p), -1.0);
    change.z.emplace_back(&blocks_.head_column(p), -1.0);
    changes.push_back(std::move(change));
  }
  for (std::size_t d = 0; d < slack_.size(); ++d) {
    if (!slack_[d]) continue;
    // A slack dropper removes (1 − r)·EA/L0·b·bᵀ.
    changes.push_back({droppers_->direction(d),
                       stiffness_factor_ * droppers_->slack_stiffness_change(d),
                       {{&dropper_column(d), 1.0}}});
  }
  return changes;
}

void InteractionProblem::solve(const VectorX& r, VectorX& dx) const {
  solve_blocks(r, dx);
  // Woodbury: (A₀ + U·D·Uᵀ)⁻¹r = y − Z·(D⁻¹ + UᵀZ)⁻¹·Uᵀy, y = A₀⁻¹r, Z = A₀⁻¹U.
  const std::vector<RankOne> changes = active_changes();
  if (changes.empty()) return;
  const auto m = static_cast<Index>(changes.size());
  auto z_at = [](const RankOne& change, Index i) {
    double value = 0.0;
    for (const auto& [column, c] : change.z) value += c * column->at(i);
    return value;
  };
  Eigen::MatrixXd capacitance(m, m);
  Eigen::VectorXd projected(m);
  for (Index i = 0; i < m; ++i) {
    const RankOne& row = changes[static_cast<std::size_t>(i)];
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
    for (const auto& [column, c] : changes[static_cast<std::size_t>(j)].z)
      column->add_scaled_to(-weights(j) * c, dx);
}

}  // namespace ancat::simulation
