#include "ancat/linalg/sparse_solvers.hpp"

namespace ancat::linalg {

SolverStatus SparseLdltSolver::analyze(const SparseMatrix& matrix) {
  factorized_ = false;
  if (matrix.rows() != matrix.cols()) return status_ = SolverStatus::pattern_mismatch;
  factorization_.analyzePattern(matrix);
  analyzed_ = true;
  n_ = matrix.rows();
  return status_ = SolverStatus::success;
}

SolverStatus SparseLdltSolver::factorize(const SparseMatrix& matrix) {
  factorized_ = false;
  if (!analyzed_) return status_ = SolverStatus::not_analyzed;
  if (matrix.rows() != n_ || matrix.cols() != n_) return status_ = SolverStatus::pattern_mismatch;
  factorization_.factorize(matrix);
  if (factorization_.info() != Eigen::Success) return status_ = SolverStatus::singular;
  if ((factorization_.vectorD().array() <= 0.0).any()) return status_ = SolverStatus::not_positive_definite;
  factorized_ = true;
  return status_ = SolverStatus::success;
}

SolverStatus SparseLdltSolver::solve(const VectorX& rhs, VectorX& solution) const {
  if (!factorized_) return SolverStatus::not_analyzed;
  if (rhs.size() != n_) return SolverStatus::pattern_mismatch;
  solution = factorization_.solve(rhs);
  return SolverStatus::success;
}

SolverStatus SparseLuSolver::analyze(const SparseMatrix& matrix) {
  factorized_ = false;
  if (matrix.rows() != matrix.cols()) return status_ = SolverStatus::pattern_mismatch;
  factorization_.analyzePattern(matrix);
  analyzed_ = true;
  n_ = matrix.rows();
  return status_ = SolverStatus::success;
}

SolverStatus SparseLuSolver::factorize(const SparseMatrix& matrix) {
  factorized_ = false;
  if (!analyzed_) return status_ = SolverStatus::not_analyzed;
  if (matrix.rows() != n_ || matrix.cols() != n_) return status_ = SolverStatus::pattern_mismatch;
  factorization_.factorize(matrix);
  if (factorization_.info() != Eigen::Success) return status_ = SolverStatus::singular;
  factorized_ = true;
  return status_ = SolverStatus::success;
}

SolverStatus SparseLuSolver::solve(const VectorX& rhs, VectorX& solution) const {
  if (!factorized_) return SolverStatus::not_analyzed;
  if (rhs.size() != n_) return SolverStatus::pattern_mismatch;
  solution = factorization_.solve(rhs);
  return SolverStatus::success;
}

}  // namespace ancat::linalg
