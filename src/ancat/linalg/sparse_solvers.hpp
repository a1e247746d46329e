#pragma once
/// \file
/// General sparse direct solvers from Eigen (fill-reducing orderings), the reference against which
/// the banded solvers are benchmarked.

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include "ancat/linalg/linear_solver.hpp"

namespace ancat::linalg {

/// Symmetric sparse LDLᵀ (Eigen SimplicialLDLT, AMD ordering), reads the lower triangle.
class SparseLdltSolver final : public LinearSolver {
 public:
  SolverStatus analyze(const SparseMatrix& matrix) override;
  SolverStatus factorize(const SparseMatrix& matrix) override;
  SolverStatus solve(const VectorX& rhs, VectorX& solution) const override;
  SolverStatus status() const override { return status_; }
  std::string name() const override { return "sparse_ldlt"; }

 private:
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> factorization_;
  SolverStatus status_ = SolverStatus::not_analyzed;
  bool analyzed_ = false;
  bool factorized_ = false;
  Index n_ = 0;
};

/// General sparse LU (Eigen SparseLU, COLAMD ordering) with partial pivoting.
class SparseLuSolver final : public LinearSolver {
 public:
  SolverStatus analyze(const SparseMatrix& matrix) override;
  SolverStatus factorize(const SparseMatrix& matrix) override;
  SolverStatus solve(const VectorX& rhs, VectorX& solution) const override;
  SolverStatus status() const override { return status_; }
  std::string name() const override { return "sparse_lu"; }

 private:
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> factorization_;
  SolverStatus status_ = SolverStatus::not_analyzed;
  bool analyzed_ = false;
  bool factorized_ = false;
  Index n_ = 0;
};

}  // namespace ancat::linalg
