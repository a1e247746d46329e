#include "ancat/linalg/banded_solvers.hpp"

#include <algorithm>

extern "C" {
void dpbtrf_(const char* uplo, const int* n, const int* kd, double* ab, const int* ldab, int* info);
void dpbtrs_(const char* uplo, const int* n, const int* kd, const int* nrhs, const double* ab,
             const int* ldab, double* b, const int* ldb, int* info);
void dgbtrf_(const int* m, const int* n, const int* kl, const int* ku, double* ab, const int* ldab, int* ipiv,
             int* info);
void dgbtrs_(const char* trans, const int* n, const int* kl, const int* ku, const int* nrhs, const double* ab,
             const int* ldab, const int* ipiv, double* b, const int* ldb, int* info);
}

namespace ancat::linalg {

namespace {
bool same_pattern(const SparseMatrix& matrix, int n, Index nonzeros) {
  return matrix.rows() == n && matrix.cols() == n && matrix.nonZeros() == nonzeros;
}
}  // namespace

SolverStatus BandedCholeskySolver::analyze(const SparseMatrix& matrix) {
  factorized_ = false;
  if (matrix.rows() != matrix.cols() || !matrix.isCompressed())
    return status_ = SolverStatus::pattern_mismatch;
  n_ = static_cast<int>(matrix.rows());
  kd_ = static_cast<int>(bandwidth_of(matrix).lower);
  nonzeros_ = matrix.nonZeros();
  const long ldab = kd_ + 1;
  value_to_band_.assign(static_cast<std::size_t>(nonzeros_), -1);
  for (Index col = 0; col < matrix.outerSize(); ++col) {
    for (Index k = matrix.outerIndexPtr()[col]; k < matrix.outerIndexPtr()[col + 1]; ++k) {
      const Index row = matrix.innerIndexPtr()[k];
      if (row >= col) value_to_band_[static_cast<std::size_t>(k)] = (row - col) + col * ldab;
    }
  }
  band_.assign(static_cast<std::size_t>(ldab) * static_cast<std::size_t>(n_), 0.0);
  return status_ = SolverStatus::success;
}

SolverStatus BandedCholeskySolver::factorize(const SparseMatrix& matrix) {
  factorized_ = false;
  if (band_.empty()) return status_ = SolverStatus::not_analyzed;
  if (!same_pattern(matrix, n_, nonzeros_)) return status_ = SolverStatus::pattern_mismatch;
  std::fill(band_.begin(), band_.end(), 0.0);
  const double* values = matrix.valuePtr();
  for (std::size_t k = 0; k < value_to_band_.size(); ++k)
    if (value_to_band_[k] >= 0) band_[static_cast<std::size_t>(value_to_band_[k])] += values[k];
  const char uplo = 'L';
  const int ldab = kd_ + 1;
  int info = 0;
  dpbtrf_(&uplo, &n_, &kd_, band_.data(), &ldab, &info);
  if (info != 0) return status_ = SolverStatus::not_positive_definite;
  factorized_ = true;
  return status_ = SolverStatus::success;
}

SolverStatus BandedCholeskySolver::solve(const VectorX& rhs, VectorX& solution) const {
  if (!factorized_) return SolverStatus::not_analyzed;
  if (rhs.size() != n_) return SolverStatus::pattern_mismatch;
  solution = rhs;
  const char uplo = 'L';
  const int ldab = kd_ + 1;
  const int nrhs = 1;
  int info = 0;
  dpbtrs_(&uplo, &n_, &kd_, &nrhs, band_.data(), &ldab, solution.data(), &n_, &info);
  return info == 0 ? SolverStatus::success : SolverStatus::singular;
}

SolverStatus BandedLuSolver::analyze(const SparseMatrix& matrix) {
  factorized_ = false;
  if (matrix.rows() != matrix.cols() || !matrix.isCompressed())
    return status_ = SolverStatus::pattern_mismatch;
  n_ = static_cast<int>(matrix.rows());
  const Bandwidth band = bandwidth_of(matrix);
  kl_ = static_cast<int>(band.lower);
  ku_ = static_cast<int>(band.upper);
  ldab_ = 2 * kl_ + ku_ + 1;
  nonzeros_ = matrix.nonZeros();
  value_to_band_.assign(static_cast<std::size_t>(nonzeros_), -1);
  for (Index col = 0; col < matrix.outerSize(); ++col) {
    for (Index k = matrix.outerIndexPtr()[col]; k < matrix.outerIndexPtr()[col + 1]; ++k) {
      const Index row = matrix.innerIndexPtr()[k];
      value_to_band_[static_cast<std::size_t>(k)] = (kl_ + ku_ + row - col) + col * ldab_;
    }
  }
  band_.assign(static_cast<std::size_t>(ldab_) * static_cast<std::size_t>(n_), 0.0);
  pivots_.assign(static_cast<std::size_t>(n_), 0);
  return status_ = SolverStatus::success;
}

SolverStatus BandedLuSolver::factorize(const SparseMatrix& matrix) {
  factorized_ = false;
  if (ldab_ == 0) return status_ = SolverStatus::not_analyzed;
  if (!same_pattern(matrix, n_, nonzeros_)) return status_ = SolverStatus::pattern_mismatch;
  std::fill(band_.begin(), band_.end(), 0.0);
  const double* values = matrix.valuePtr();
  for (std::size_t k = 0; k < value_to_band_.size(); ++k)
    band_[static_cast<std::size_t>(value_to_band_[k])] += values[k];
  int info = 0;
  dgbtrf_(&n_, &n_, &kl_, &ku_, band_.data(), &ldab_, pivots_.data(), &info);
  if (info != 0) return status_ = SolverStatus::singular;
  factorized_ = true;
  return status_ = SolverStatus::success;
}

SolverStatus BandedLuSolver::solve(const VectorX& rhs, VectorX& solution) const {
  if (!factorized_) return SolverStatus::not_analyzed;
  if (rhs.size() != n_) return SolverStatus::pattern_mismatch;
  solution = rhs;
  const char trans = 'N';
  const int nrhs = 1;
  int info = 0;
  dgbtrs_(&trans, &n_, &kl_, &ku_, &nrhs, band_.data(), &ldab_, pivots_.data(), solution.data(), &n_, &info);
  return info == 0 ? SolverStatus::success : SolverStatus::singular;
}

}  // namespace ancat::linalg
