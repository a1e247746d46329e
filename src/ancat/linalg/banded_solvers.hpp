#pragma once
/// \file
/// Banded direct solvers on LAPACK band storage. The DOF numbering along the track (mesh module)
/// keeps the half-bandwidth of catenary matrices near 20–40, where banded factorisation is
/// O(n·b²) with no fill-in bookkeeping (methods.md §3.3–3.4).

#include <vector>

#include "ancat/linalg/linear_solver.hpp"

namespace ancat::linalg {

/// Symmetric positive definite band solver: LAPACK dpbtrf/dpbtrs on the lower triangle.
class BandedCholeskySolver final : public LinearSolver {
 public:
  SolverStatus analyze(const SparseMatrix& matrix) override;
  SolverStatus factorize(const SparseMatrix& matrix) override;
  SolverStatus solve(const VectorX& rhs, VectorX& solution) const override;
  SolverStatus status() const override { return status_; }
  std::string name() const override { return "banded_cholesky"; }
  /// Half-bandwidth found by analyze().
  Index half_bandwidth() const { return kd_; }

 private:
  SolverStatus status_ = SolverStatus::not_analyzed;
  bool factorized_ = false;
  int n_ = 0;
  int kd_ = 0;
  Index nonzeros_ = 0;
  std::vector<long> value_to_band_;  // CSC value index → band index, −1 for the upper triangle
  std::vector<double> band_;
};

/// General band solver with partial pivoting: LAPACK dgbtrf/dgbtrs.
class BandedLuSolver final : public LinearSolver {
 public:
  SolverStatus analyze(const SparseMatrix& matrix) override;
  SolverStatus factorize(const SparseMatrix& matrix) override;
  SolverStatus solve(const VectorX& rhs, VectorX& solution) const override;
  SolverStatus status() const override { return status_; }
  std::string name() const override { return "banded_lu"; }
  /// Lower and upper half-bandwidths found by analyze().
  Bandwidth bandwidth() const { return {kl_, ku_}; }

 private:
  SolverStatus status_ = SolverStatus::not_analyzed;
  bool factorized_ = false;
  int n_ = 0;
  int kl_ = 0;
  int ku_ = 0;
  int ldab_ = 0;
  Index nonzeros_ = 0;
  std::vector<long> value_to_band_;
  std::vector<double> band_;
  std::vector<int> pivots_;
};

}  // namespace ancat::linalg
