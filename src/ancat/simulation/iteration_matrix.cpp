#include "ancat/simulation/iteration_matrix.hpp"

#include <stdexcept>

namespace ancat::simulation {

CatenaryIterationMatrix::CatenaryIterationMatrix(const linalg::SparseMatrix& pattern, const std::vector<char>& held,
                                                 bool symmetric, linalg::FactorPrecision precision) {
  const Index n = pattern.rows();
  std::vector<int> position(static_cast<std::size_t>(n), -1);
  for (Index i = 0; i < n; ++i)
    if (!held[static_cast<std::size_t>(i)]) {
      position[static_cast<std::size_t>(i)] = static_cast<int>(moving_.size());
      moving_.push_back(i);
    }
  // The pattern restricted to the moving DOFs; rows stay sorted since the map is monotone.
  const int* outer = pattern.outerIndexPtr();
  const int* inner = pattern.innerIndexPtr();
  to_moving_value_.assign(static_cast<std::size_t>(pattern.nonZeros()), -1);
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

void CatenaryIterationMatrix::solve(const VectorX& r, VectorX& dx) const {
  const auto m = static_cast<Index>(moving_.size());
  rhs_.resize(m);
  for (Index i = 0; i < m; ++i) rhs_(i) = r(moving_[static_cast<std::size_t>(i)]);
  solver_->solve_block(rhs_.data(), m, 1);  // in place: one column is the single solve's kernel
  for (Index i = 0; i < m; ++i) dx(moving_[static_cast<std::size_t>(i)]) = rhs_(i);
}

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
  for (Index i = 0; i < m; ++i) {
    const Index dof = moving_[static_cast<std::size_t>(i)];
    for (Index r = 0; r < count; ++r)
      block[static_cast<std::size_t>(i * k + r)] = (*rhs[static_cast<std::size_t>(r)])(dof);
  }
  solver_->solve_block(block.data(), m, k);
  for (Index i = 0; i < m; ++i) {
    const Index dof = moving_[static_cast<std::size_t>(i)];
    for (Index r = 0; r < count; ++r)
      (*dx[static_cast<std::size_t>(r)])(dof) = block[static_cast<std::size_t>(i * k + r)];
  }
}

}  // namespace ancat::simulation
