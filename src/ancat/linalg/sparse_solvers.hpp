#pragma once
/// \file
/// General sparse direct solvers from Eigen (fill-reducing orderings), the reference against which
/// the banded solvers are benchmarked: one adapter of Eigen's analyse/factorise/solve interface,
/// instantiated for the symmetric LDLᵀ and the general LU.

#include <string>
#include <utility>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include "ancat/linalg/linear_solver.hpp"

namespace ancat::linalg {

/// LinearSolver over an Eigen sparse factorisation; a factorisation with a pivot diagonal D
/// (LDLᵀ) reports a non-positive pivot as not positive definite.
template <typename Factorization>
class EigenSparseSolver final : public LinearSolver {
 public:
  /// `name`: the solver's name in outputs.
  explicit EigenSparseSolver(std::string name) : name_(std::move(name)) {}
  SolverStatus analyze(const SparseMatrix& matrix) override;
  SolverStatus factorize(const SparseMatrix& matrix) override;
  SolverStatus solve(const VectorX& rhs, VectorX& solution) const override;
  SolverStatus status() const override { return status_; }
  std::string name() const override { return name_; }

 private:
  Factorization factorization_;
  std::string name_;
  SolverStatus status_ = SolverStatus::not_analyzed;
  bool analyzed_ = false;
  bool factorized_ = false;
  Index n_ = 0;
};

/// Symmetric sparse LDLᵀ (Eigen SimplicialLDLT, AMD ordering), reads the lower triangle.
using SparseLdltSolver = EigenSparseSolver<Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>>;
/// General sparse LU (Eigen SparseLU, COLAMD ordering) with partial pivoting.
using SparseLuSolver = EigenSparseSolver<Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>>>;

}  // namespace ancat::linalg
