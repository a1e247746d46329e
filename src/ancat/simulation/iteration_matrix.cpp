#include "ancat/simulation/iteration_matrix.hpp"

#include <stdexcept>

namespace ancat::simulation {

CatenaryIterationMatrix::CatenaryIterationMatrix(const linalg::SparseMatrix& pattern, const std::vector<char>& held,
                                                 bool symmetric, linalg::FactorPrecision precision) {
  const Index n = pattern.rows();
  position_.assign(static_cast<std::size_t>(n), -1);
  for (Index i = 0; i < n; ++i)
    if (!held[static_cast<std::size_t>(i)]) {
      position_[static_cast<std::size_t>(i)] = static_cast<Index>(moving_.size());
      moving_.push_back(i);
    }
  moving_first_ = moving_.empty() || moving_.back() == static_cast<Index>(moving_.size()) - 1;
  // The pattern restricted to the moving DOFs; rows stay sorted since the map is monotone.
  const int* outer = pattern.outerIndexPtr();
  const int* inner = pattern.innerIndexPtr();
  to_moving_value_.assign(static_cast<std::size_t>(pattern.nonZeros()), -1);
  std::vector<int> moving_outer(moving_.size() + 1, 0), moving_inner;
  for (std::size_t c = 0; c < moving_.size(); ++c) {
    for (int k = outer[moving_[c]]; k < outer[moving_[c] + 1]; ++k) {
      const auto row = static_cast<int>(position_[static_cast<std::size_t>(inner[k])]);
      if (row < 0) continue;
      to_moving_value_[static_cast<std::size_t>(k)] = static_cast<int>(moving_inner.size());
      moving_inner.push_back(row);
    }
    moving_outer[c + 1] = static_cast<int>(moving_inner.size());
  }
  const auto m = static_cast<Index>(moving_.size());
  std::vector<double> zeros(moving_inner.size(), 0.0);
  matrix_ = Eigen::Map<const linalg::SparseMatrix>(m, m, static_cast<Index>(moving_inner.size()),
                                                   moving_outer.data(), moving_inner.data(), zeros.data());
  solver_ = symmetric ? linalg::make_linear_solver(linalg::SolverKind::automatic,
                                                   linalg::MatrixSymmetry::symmetric_positive_definite)
                      : linalg::make_linear_solver(linalg::SolverKind::skyline_lu, linalg::MatrixSymmetry::general);
  if (!solver_->set_factor_precision(precision))
    throw std::logic_error("CatenaryIterationMatrix: the solver " + solver_->name() + " has no single-precision factor");
}

bool CatenaryIterationMatrix::factorize(const std::vector<double>& stiffness_and_mass,
                                        const linalg::SparseMatrix& damping, double c_C) {
  const double* c = damping.valuePtr();
  double* values = matrix_.valuePtr();
  for (std::size_t g = 0; g < to_moving_value_.size(); ++g) {
    const int index = to_moving_value_[g];
    if (index >= 0) values[index] = stiffness_and_mass[g] + c_C * c[g];
  }
  if (!analyzed_) {
    solver_->analyze(matrix_);
    analyzed_ = true;
  }
  return solver_->factorize(matrix_) == linalg::SolverStatus::success;
}

bool CatenaryIterationMatrix::solve_local(const std::vector<std::pair<Index, double>>& b,
                                          linalg::WindowedVector& column) const {
  // Entries below 1e-17 of the largest are left out: two decades under the trimming below, so the
  // trimmed window is the full solve's to round-off.
  constexpr double drop = 1e-17;
  std::vector<std::pair<Index, double>> moving_b;
  for (const auto& [dof, value] : b) {
    if (dof < 0 || dof >= static_cast<Index>(position_.size())) return false;
    const Index i = position_[static_cast<std::size_t>(dof)];
    if (i >= 0) moving_b.emplace_back(i, value);
  }
  linalg::LocalSolution local;
  if (!solver_->solve_local(moving_b, drop, local)) return false;
  if (local.values.empty()) {
    column = linalg::WindowedVector{};
    return true;
  }
  // Back to system DOFs (the DOFs between that do not move are zero), then trimmed.
  const auto count = static_cast<Index>(local.values.size());
  const Index first = moving_[static_cast<std::size_t>(local.begin)];
  const Index last = moving_[static_cast<std::size_t>(local.begin + count - 1)];
  VectorX window = VectorX::Zero(last - first + 1);
  for (Index k = 0; k < count; ++k)
    window(moving_[static_cast<std::size_t>(local.begin + k)] - first) = local.values[static_cast<std::size_t>(k)];
  column = linalg::WindowedVector::trimmed(window);
  column.begin += first;
  return true;
}

void CatenaryIterationMatrix::solve(const VectorX& r, VectorX& dx) const {
  const auto m = static_cast<Index>(moving_.size());
  if (moving_first_) {  // the same kernel on the same values, in dx itself
    dx.head(m) = r.head(m);
    solver_->solve_block(dx.data(), m, 1);
    return;
  }
  rhs_.resize(m);
  for (Index i = 0; i < m; ++i) rhs_(i) = r(moving_[static_cast<std::size_t>(i)]);
  solver_->solve_block(rhs_.data(), m, 1);  // in place: one column is the single solve's kernel
  for (Index i = 0; i < m; ++i) dx(moving_[static_cast<std::size_t>(i)]) = rhs_(i);
}

namespace {
/// block[2i + r] = x_r[moving[i]] for the two vectors x_0, x_1.
void gather_pair(const Index* __restrict moving, Index m, const double* __restrict x0, const double* __restrict x1,
                 double* __restrict block) {
  for (Index i = 0; i < m; ++i) {
    const Index dof = moving[i];
    block[2 * i] = x0[dof];
    block[2 * i + 1] = x1[dof];
  }
}
/// x_r[moving[i]] = block[2i + r].
void scatter_pair(const Index* __restrict moving, Index m, const double* __restrict block, double* __restrict x0,
                  double* __restrict x1) {
  for (Index i = 0; i < m; ++i) {
    const Index dof = moving[i];
    x0[dof] = block[2 * i];
    x1[dof] = block[2 * i + 1];
  }
}
}  // namespace

void CatenaryIterationMatrix::solve_many(const std::vector<const VectorX*>& rhs, const std::vector<VectorX*>& dx,
                                         std::vector<double>& block) const {
  const auto m = static_cast<Index>(moving_.size());
  const auto count = static_cast<Index>(rhs.size());
  // Zero columns up to the block kernels' width (linalg::block_solve_width); without any, every
  // entry of the block is written below.
  const Index k = linalg::block_solve_width(count);
  if (k == count)
    block.resize(static_cast<std::size_t>(m * k));
  else
    block.assign(static_cast<std::size_t>(m * k), 0.0);
  const Index* moving = moving_.data();
  if (count == 2) {  // the Section V batch (two speeds per damping sample): unrolled
    gather_pair(moving, m, rhs[0]->data(), rhs[1]->data(), block.data());
    solver_->solve_block(block.data(), m, k);
    scatter_pair(moving, m, block.data(), dx[0]->data(), dx[1]->data());
    return;
  }
  std::vector<const double*> from(static_cast<std::size_t>(count));
  std::vector<double*> to(static_cast<std::size_t>(count));
  for (std::size_t r = 0; r < from.size(); ++r) {
    from[r] = rhs[r]->data();
    to[r] = dx[r]->data();
  }
  for (Index i = 0; i < m; ++i) {
    const Index dof = moving[i];
    double* row = block.data() + i * k;
    for (Index r = 0; r < count; ++r) row[r] = from[static_cast<std::size_t>(r)][dof];
  }
  solver_->solve_block(block.data(), m, k);
  for (Index i = 0; i < m; ++i) {
    const Index dof = moving[i];
    const double* row = block.data() + i * k;
    for (Index r = 0; r < count; ++r) to[static_cast<std::size_t>(r)][dof] = row[r];
  }
}

}  // namespace ancat::simulation
