#include "ancat/linalg/skyline_lu.hpp"

#include <algorithm>
#include <cmath>

#include "ancat/linalg/envelope_block.hpp"
#include "ancat/linalg/envelope_kernels.hpp"
#include "ancat/linalg/envelope_local_solve.hpp"

namespace ancat::linalg {

using detail::envelope_dot;

SolverStatus SkylineLuSolver::analyze(const SparseMatrix& matrix) {
  factorized_ = false;
  if (matrix.rows() != matrix.cols() || !matrix.isCompressed())
    return status_ = SolverStatus::pattern_mismatch;
  n_ = matrix.rows();
  nonzeros_ = matrix.nonZeros();
  first_ = detail::envelope_first(matrix);
  widest_ = detail::envelope_widest(first_);
  const Index offset = detail::envelope_offsets(first_, start_);
  const int* outer = matrix.outerIndexPtr();
  const int* inner = matrix.innerIndexPtr();
  value_to_lower_.assign(static_cast<std::size_t>(nonzeros_), -1);
  value_to_upper_.assign(static_cast<std::size_t>(nonzeros_), -1);
  for (Index col = 0; col < n_; ++col)
    for (int k = outer[col]; k < outer[col + 1]; ++k) {
      const Index row = inner[k];
      if (row > col)
        value_to_lower_[static_cast<std::size_t>(k)] = start_[static_cast<std::size_t>(row)] + col;
      else
        value_to_upper_[static_cast<std::size_t>(k)] = start_[static_cast<std::size_t>(col)] + row;
    }
  lower_.assign(static_cast<std::size_t>(offset), 0.0);
  upper_.assign(static_cast<std::size_t>(offset), 0.0);
  return status_ = SolverStatus::success;
}

SolverStatus SkylineLuSolver::factorize(const SparseMatrix& matrix) {
  factorized_ = false;
  if (upper_.empty() && n_ > 0) return status_ = SolverStatus::not_analyzed;
  if (matrix.rows() != n_ || matrix.cols() != n_ || matrix.nonZeros() != nonzeros_)
    return status_ = SolverStatus::pattern_mismatch;
  std::fill(lower_.begin(), lower_.end(), 0.0);
  std::fill(upper_.begin(), upper_.end(), 0.0);
  const double* a = matrix.valuePtr();
  for (std::size_t k = 0; k < value_to_lower_.size(); ++k) {
    if (value_to_lower_[k] >= 0) lower_[static_cast<std::size_t>(value_to_lower_[k])] = a[k];
    if (value_to_upper_[k] >= 0) upper_[static_cast<std::size_t>(value_to_upper_[k])] = a[k];
  }
  double* l = lower_.data();
  double* u = upper_.data();
  for (Index i = 0; i < n_; ++i) {
    const Index fi = first_[static_cast<std::size_t>(i)];
    double* row_i = l + start_[static_cast<std::size_t>(i)];  // row_i[j] = L(i, j)
    double* col_i = u + start_[static_cast<std::size_t>(i)];  // col_i[j] = U(j, i)
    for (Index j = fi; j < i; ++j) {
      const Index s = std::max(fi, first_[static_cast<std::size_t>(j)]);
      const double* row_j = l + start_[static_cast<std::size_t>(j)];
      const double* col_j = u + start_[static_cast<std::size_t>(j)];
      col_i[j] -= envelope_dot(row_j + s, col_i + s, j - s);                         // U(j, i)
      row_i[j] = (row_i[j] - envelope_dot(row_i + s, col_j + s, j - s)) / col_j[j];  // L(i, j)
    }
    col_i[i] -= envelope_dot(row_i + fi, col_i + fi, i - fi);  // U(i, i)
    if (!std::isfinite(col_i[i]) || col_i[i] == 0.0) return status_ = SolverStatus::singular;
  }
  if (precision_ == FactorPrecision::single_precision) {
    detail::round_to_single(lower_, single_lower_);
    detail::round_to_single(upper_, single_upper_);
  }
  factorized_ = true;
  return status_ = SolverStatus::success;
}

bool SkylineLuSolver::set_factor_precision(FactorPrecision precision) {
  if (precision != precision_) factorized_ = false;
  precision_ = precision;
  if (precision_ == FactorPrecision::double_precision) {
    std::vector<float>().swap(single_lower_);
    std::vector<float>().swap(single_upper_);
  }
  return true;
}

SolverStatus SkylineLuSolver::solve(const VectorX& rhs, VectorX& solution) const {
  if (!factorized_) return SolverStatus::not_analyzed;
  if (rhs.size() != n_) return SolverStatus::pattern_mismatch;
  solution = rhs;
  solve_in_place(solution.data());
  return SolverStatus::success;
}

void SkylineLuSolver::solve_in_place(double* x) const {
  if (precision_ == FactorPrecision::single_precision)
    solve_with(single_lower_.data(), single_upper_.data(), x);
  else
    solve_with(lower_.data(), upper_.data(), x);
}

template <class T>
void SkylineLuSolver::solve_with(const T* lower, const T* upper, double* x) const {
  for (Index i = 0; i < n_; ++i) {  // L·y = b, unit diagonal (the last two terms last)
    const Index fi = first_[static_cast<std::size_t>(i)];
    x[i] = detail::envelope_row_residual(lower + start_[static_cast<std::size_t>(i)] + fi, x + fi, x[i], i - fi);
  }
  // U·x = y, by columns; the update of x[i − 1] by column i stays in a register for the next one
  // (the same operations in the same order, without the store and reload on the recurrence).
  if (n_ == 0) return;
  double carried = x[n_ - 1];
  for (Index i = n_ - 1; i >= 0; --i) {
    const Index fi = first_[static_cast<std::size_t>(i)];
    const T* col_i = upper + start_[static_cast<std::size_t>(i)];
    const double xi = carried / static_cast<double>(col_i[i]);
    x[i] = xi;
    if (i == 0) break;
    for (Index k = fi; k < i - 1; ++k) x[k] -= static_cast<double>(col_i[k]) * xi;
    carried = fi < i ? x[i - 1] - static_cast<double>(col_i[i - 1]) * xi : x[i - 1];
  }
}

SolverStatus SkylineLuSolver::solve_block(double* x, Index n, Index k) const {
  if (!factorized_) return SolverStatus::not_analyzed;
  if (n != n_) return SolverStatus::pattern_mismatch;
  if (k == 1) {  // one column: the single solve's kernel (contiguous, no padding)
    solve_in_place(x);
    return SolverStatus::success;
  }
  if (precision_ == FactorPrecision::single_precision)
    detail::envelope_block_solve(
        {n_, first_.data(), start_.data(), single_lower_.data(), single_upper_.data(), nullptr}, x, k);
  else
    detail::lu_block_solve({n_, first_.data(), start_.data(), lower_.data(), upper_.data(), nullptr}, x, k);
  return SolverStatus::success;
}

bool SkylineLuSolver::solve_local(const std::vector<std::pair<Index, double>>& b, double drop,
                                  LocalSolution& x) const {
  if (!factorized_) return false;
  if (precision_ == FactorPrecision::single_precision)
    return detail::envelope_local_solve(
        detail::EnvelopeFactorSingle{n_, first_.data(), start_.data(), single_lower_.data(),
                                     single_upper_.data(), nullptr},
        widest_, b, drop, x);
  return detail::envelope_local_solve(
      detail::EnvelopeFactor{n_, first_.data(), start_.data(), lower_.data(), upper_.data(), nullptr},
      widest_, b, drop, x);
}

}  // namespace ancat::linalg
