#pragma once
/// \file
/// Envelope (skyline) LU factorisation A = L·U without pivoting, for matrices with a symmetric
/// pattern whose symmetric part is positive definite — the iteration matrix c_M·M + c_C·C + c_K·K
/// with the element-wise (non-symmetric) Rayleigh damping of the seed paper. For such matrices
/// every leading principal minor is nonzero, so the factorisation exists without pivoting
/// (Golub & Van Loan, Matrix Computations, 4th ed., §4.4), and it fills only the envelope as the
/// skyline Cholesky does (docs/adr/0003). L (unit diagonal) is stored by rows, U by columns, both
/// from the first nonzero of the row/column to the diagonal.

#include <vector>

#include "ancat/linalg/linear_solver.hpp"

namespace ancat::linalg {

/// Envelope LU on a structurally symmetric pattern.
class SkylineLuSolver final : public LinearSolver {
 public:
  SolverStatus analyze(const SparseMatrix& matrix) override;
  SolverStatus factorize(const SparseMatrix& matrix) override;
  SolverStatus solve(const VectorX& rhs, VectorX& solution) const override;
  /// k right-hand sides in one pass over L and U per kBlockWidth columns, bitwise equal to solve().
  SolverStatus solve_block(double* x, Index n, Index k) const override;
  /// The local solve of envelope_local_solve.hpp (in the factor's storage precision).
  bool solve_local(const std::vector<std::pair<Index, double>>& b, double drop, LocalSolution& x) const override;
  bool set_factor_precision(FactorPrecision precision) override;
  SolverStatus status() const override { return status_; }
  std::string name() const override { return "skyline_lu"; }

 private:
  void solve_in_place(double* x) const;  // x ← A⁻¹·x, factorised
  template <class T>
  void solve_with(const T* lower, const T* upper, double* x) const;  // the same with L, U stored as T
  SolverStatus status_ = SolverStatus::not_analyzed;
  bool factorized_ = false;
  Index n_ = 0;
  Index widest_ = 0;  // the largest i − first_[i]
  Index nonzeros_ = 0;
  std::vector<Index> first_;           // first column of row i (= first row of column i)
  std::vector<Index> start_;           // offset of row/column i, minus first_[i]
  std::vector<long> value_to_lower_;   // CSC value index → L(i, j) (i > j) slot, or −1
  std::vector<long> value_to_upper_;   // CSC value index → U(i, j) (i ≤ j) slot, or −1
  std::vector<double> lower_, upper_;  // L rows (diagonal slot unused), U columns
  FactorPrecision precision_ = FactorPrecision::double_precision;
  std::vector<float> single_lower_, single_upper_;  // L, U rounded to float (single_precision)
};

}  // namespace ancat::linalg
