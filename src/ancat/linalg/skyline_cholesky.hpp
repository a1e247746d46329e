#pragma once
/// \file
/// Profile (skyline) Cholesky factorisation A = L·Lᵀ of a symmetric positive definite matrix.
/// Row i of L is stored from its first nonzero column f_i to the diagonal; the factorisation
/// fills only inside this envelope (George & Liu, Computer Solution of Large Sparse Positive
/// Definite Systems, 1981, ch. 4). On catenary matrices numbered along the track the rows of the
/// finely meshed contact wire are narrow and only the coarser wires' rows are wide, so the
/// envelope is a fraction of the band of the widest row (docs/adr/0003): the per-step solve reads
/// that much less memory. Own code because no Debian library offers an envelope solver.

#include <vector>

#include "ancat/linalg/linear_solver.hpp"

namespace ancat::linalg {

/// SPD envelope solver on the lower triangle.
class SkylineCholeskySolver final : public LinearSolver {
 public:
  SolverStatus analyze(const SparseMatrix& matrix) override;
  SolverStatus factorize(const SparseMatrix& matrix) override;
  SolverStatus solve(const VectorX& rhs, VectorX& solution) const override;
  /// k right-hand sides in one pass over L per kBlockWidth columns, bitwise equal to solve().
  SolverStatus solve_block(double* x, Index n, Index k) const override;
  /// The local solve of envelope_local_solve.hpp (in the factor's storage precision).
  bool solve_local(const std::vector<std::pair<Index, double>>& b, double drop, LocalSolution& x) const override;
  bool set_factor_precision(FactorPrecision precision) override;
  SolverStatus status() const override { return status_; }
  std::string name() const override { return "skyline_cholesky"; }
  /// Number of stored entries of L (the envelope including the diagonal).
  Index envelope_size() const { return static_cast<Index>(values_.size()); }

 private:
  void solve_in_place(double* x) const;  // x ← A⁻¹·x, factorised
  template <class T>
  void solve_with(const T* l, double* x) const;  // the same with L stored as T
  SolverStatus status_ = SolverStatus::not_analyzed;
  bool factorized_ = false;
  Index n_ = 0;
  Index widest_ = 0;  // the largest i − first_[i]
  Index nonzeros_ = 0;
  std::vector<Index> first_;             // first column of row i
  std::vector<Index> row_start_;         // offset of L(i, first_[i]) in values_
  std::vector<long> value_to_envelope_;  // CSC value index → envelope index, −1 above the diagonal
  std::vector<double> values_;
  std::vector<double> inverse_diagonal_;
  FactorPrecision precision_ = FactorPrecision::double_precision;
  std::vector<float> single_values_;     // L rounded to float (single_precision)
};

}  // namespace ancat::linalg
