#include "ancat/linalg/skyline_cholesky.hpp"

#include <algorithm>
#include <cmath>

#include "ancat/linalg/envelope_block.hpp"
#include "ancat/linalg/envelope_kernels.hpp"
#include "ancat/linalg/envelope_local_solve.hpp"

namespace ancat::linalg {

using detail::envelope_dot;

SolverStatus SkylineCholeskySolver::analyze(const SparseMatrix& matrix) {
  factorized_ = false;
  if (matrix.rows() != matrix.cols() || !matrix.isCompressed())
    return status_ = SolverStatus::pattern_mismatch;
  n_ = matrix.rows();
  nonzeros_ = matrix.nonZeros();
  first_ = detail::envelope_first(matrix);
  widest_ = detail::envelope_widest(first_);  // the lower triangle's envelope (pattern symmetric)
  const Index offset = detail::envelope_offsets(first_, row_start_);
  const int* outer = matrix.outerIndexPtr();
  const int* inner = matrix.innerIndexPtr();
  value_to_envelope_.assign(static_cast<std::size_t>(nonzeros_), -1);
  for (Index col = 0; col < n_; ++col)
    for (int k = outer[col]; k < outer[col + 1]; ++k) {
      const Index row = inner[k];
      if (row >= col)
        value_to_envelope_[static_cast<std::size_t>(k)] = row_start_[static_cast<std::size_t>(row)] + col;
    }
  values_.assign(static_cast<std::size_t>(offset), 0.0);
  inverse_diagonal_.assign(static_cast<std::size_t>(n_), 0.0);
  return status_ = SolverStatus::success;
}

SolverStatus SkylineCholeskySolver::factorize(const SparseMatrix& matrix) {
  factorized_ = false;
  if (values_.empty() && n_ > 0) return status_ = SolverStatus::not_analyzed;
  if (matrix.rows() != n_ || matrix.cols() != n_ || matrix.nonZeros() != nonzeros_)
    return status_ = SolverStatus::pattern_mismatch;
  std::fill(values_.begin(), values_.end(), 0.0);
  const double* a = matrix.valuePtr();
  for (std::size_t k = 0; k < value_to_envelope_.size(); ++k)
    if (value_to_envelope_[k] >= 0) values_[static_cast<std::size_t>(value_to_envelope_[k])] += a[k];
  // Row-by-row Crout form: L(i, j) = (A(i, j) − Σ_k L(i, k)·L(j, k)) / L(j, j) over the shared part.
  double* l = values_.data();
  for (Index i = 0; i < n_; ++i) {
    const Index fi = first_[static_cast<std::size_t>(i)];
    double* row_i = l + row_start_[static_cast<std::size_t>(i)];  // row_i[j] = L(i, j)
    for (Index j = fi; j < i; ++j) {
      const Index start = std::max(fi, first_[static_cast<std::size_t>(j)]);
      const double* row_j = l + row_start_[static_cast<std::size_t>(j)];
      row_i[j] = (row_i[j] - envelope_dot(row_i + start, row_j + start, j - start)) *
                 inverse_diagonal_[static_cast<std::size_t>(j)];
    }
    const double pivot = row_i[i] - envelope_dot(row_i + fi, row_i + fi, i - fi);
    if (!(pivot > 0.0)) return status_ = SolverStatus::not_positive_definite;
    row_i[i] = std::sqrt(pivot);
    inverse_diagonal_[static_cast<std::size_t>(i)] = 1.0 / row_i[i];
  }
  if (precision_ == FactorPrecision::single_precision) detail::round_to_single(values_, single_values_);
  factorized_ = true;
  return status_ = SolverStatus::success;
}

bool SkylineCholeskySolver::set_factor_precision(FactorPrecision precision) {
  if (precision != precision_) factorized_ = false;
  precision_ = precision;
  if (precision_ == FactorPrecision::double_precision) std::vector<float>().swap(single_values_);
  return true;
}

SolverStatus SkylineCholeskySolver::solve(const VectorX& rhs, VectorX& solution) const {
  if (!factorized_) return SolverStatus::not_analyzed;
  if (rhs.size() != n_) return SolverStatus::pattern_mismatch;
  solution = rhs;
  solve_in_place(solution.data());
  return SolverStatus::success;
}

void SkylineCholeskySolver::solve_in_place(double* x) const {
  if (precision_ == FactorPrecision::single_precision)
    solve_with(single_values_.data(), x);
  else
    solve_with(values_.data(), x);
}

template <class T>
void SkylineCholeskySolver::solve_with(const T* l, double* x) const {
  // L·y = b, row by row (dot products along the stored rows, the last two terms last).
  for (Index i = 0; i < n_; ++i) {
    const Index fi = first_[static_cast<std::size_t>(i)];
    const T* row_i = l + row_start_[static_cast<std::size_t>(i)];
    x[i] = detail::envelope_row_residual(row_i + fi, x + fi, x[i], i - fi) *
           inverse_diagonal_[static_cast<std::size_t>(i)];
  }
  // Lᵀ·x = y, column by column of Lᵀ (axpy along the same rows). The update of x[i − 1] by row i
  // stays in a register for the next row (same operations in the same order as through memory:
  // it only takes the store and reload off the row-to-row recurrence).
  if (n_ == 0) return;
  double carried = x[n_ - 1];  // x[i] with the updates of every row after i
  for (Index i = n_ - 1; i >= 0; --i) {
    const Index fi = first_[static_cast<std::size_t>(i)];
    const T* row_i = l + row_start_[static_cast<std::size_t>(i)];
    const double xi = carried * inverse_diagonal_[static_cast<std::size_t>(i)];
    x[i] = xi;
    if (i == 0) break;
    for (Index k = fi; k < i - 1; ++k) x[k] -= static_cast<double>(row_i[k]) * xi;
    carried = fi < i ? x[i - 1] - static_cast<double>(row_i[i - 1]) * xi : x[i - 1];
  }
}

SolverStatus SkylineCholeskySolver::solve_block(double* x, Index n, Index k) const {
  if (!factorized_) return SolverStatus::not_analyzed;
  if (n != n_) return SolverStatus::pattern_mismatch;
  if (k == 1) {  // one column: the single solve's kernel (contiguous, no padding)
    solve_in_place(x);
    return SolverStatus::success;
  }
  if (precision_ == FactorPrecision::single_precision)
    detail::envelope_block_solve(
        {n_, first_.data(), row_start_.data(), single_values_.data(), nullptr, inverse_diagonal_.data()}, x, k);
  else
    detail::cholesky_block_solve(
        {n_, first_.data(), row_start_.data(), values_.data(), nullptr, inverse_diagonal_.data()}, x, k);
  return SolverStatus::success;
}

bool SkylineCholeskySolver::solve_local(const std::vector<std::pair<Index, double>>& b, double drop,
                                        LocalSolution& x) const {
  if (!factorized_) return false;
  if (precision_ == FactorPrecision::single_precision)
    return detail::envelope_local_solve(
        detail::EnvelopeFactorSingle{n_, first_.data(), row_start_.data(), single_values_.data(), nullptr,
                                     inverse_diagonal_.data()},
        widest_, b, drop, x);
  return detail::envelope_local_solve(
      detail::EnvelopeFactor{n_, first_.data(), row_start_.data(), values_.data(), nullptr,
                             inverse_diagonal_.data()},
      widest_, b, drop, x);
}

}  // namespace ancat::linalg
