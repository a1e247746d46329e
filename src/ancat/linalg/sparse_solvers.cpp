#include "ancat/linalg/sparse_solvers.hpp"

namespace ancat::linalg {

template <typename Factorization>
SolverStatus EigenSparseSolver<Factorization>::analyze(const SparseMatrix& matrix) {
  factorized_ = false;
  if (matrix.rows() != matrix.cols()) return status_ = SolverStatus::pattern_mismatch;
  factorization_.analyzePattern(matrix);
  analyzed_ = true;
  n_ = matrix.rows();
  return status_ = SolverStatus::success;
}

template <typename Factorization>
SolverStatus EigenSparseSolver<Factorization>::factorize(const SparseMatrix& matrix) {
  factorized_ = false;
  if (!analyzed_) return status_ = SolverStatus::not_analyzed;
  if (matrix.rows() != n_ || matrix.cols() != n_) return status_ = SolverStatus::pattern_mismatch;
  factorization_.factorize(matrix);
  if (factorization_.info() != Eigen::Success) return status_ = SolverStatus::singular;
  if constexpr (requires { factorization_.vectorD(); })
    if ((factorization_.vectorD().array() <= 0.0).any()) return status_ = SolverStatus::not_positive_definite;
  factorized_ = true;
  return status_ = SolverStatus::success;
}

template <typename Factorization>
SolverStatus EigenSparseSolver<Factorization>::solve(const VectorX& rhs, VectorX& solution) const {
  if (!factorized_) return SolverStatus::not_analyzed;
  if (rhs.size() != n_) return SolverStatus::pattern_mismatch;
  solution = factorization_.solve(rhs);
  return SolverStatus::success;
}

template class EigenSparseSolver<Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>>;
template class EigenSparseSolver<Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>>>;

}  // namespace ancat::linalg
