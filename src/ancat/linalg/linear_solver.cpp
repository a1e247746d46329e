#include "ancat/linalg/linear_solver.hpp"

#include "ancat/core/error.hpp"
#include "ancat/linalg/banded_solvers.hpp"
#include "ancat/linalg/skyline_cholesky.hpp"
#include "ancat/linalg/skyline_lu.hpp"
#include "ancat/linalg/sparse_solvers.hpp"

namespace ancat::linalg {

std::string_view to_string(SolverStatus status) {
  switch (status) {
    case SolverStatus::success:
      return "success";
    case SolverStatus::not_analyzed:
      return "not_analyzed";
    case SolverStatus::pattern_mismatch:
      return "pattern_mismatch";
    case SolverStatus::singular:
      return "singular";
    case SolverStatus::not_positive_definite:
      return "not_positive_definite";
  }
  return "unknown";
}

SolverStatus LinearSolver::solve_block(double* x, Index n, Index k) const {
  VectorX column, solution;
  for (Index r = 0; r < k; ++r) {
    Eigen::Map<VectorX, 0, Eigen::InnerStride<>> view(x + r, n, Eigen::InnerStride<>(k));
    column = view;
    const SolverStatus status = solve(column, solution);
    if (status != SolverStatus::success) return status;
    view = solution;
  }
  return SolverStatus::success;
}

std::string_view to_string(SolverKind kind) {
  switch (kind) {
    case SolverKind::banded_cholesky:
      return "banded_cholesky";
    case SolverKind::skyline_cholesky:
      return "skyline_cholesky";
    case SolverKind::skyline_lu:
      return "skyline_lu";
    case SolverKind::banded_lu:
      return "banded_lu";
    case SolverKind::sparse_ldlt:
      return "sparse_ldlt";
    case SolverKind::sparse_lu:
      return "sparse_lu";
    case SolverKind::automatic:
      return "automatic";
  }
  return "unknown";
}

std::unique_ptr<LinearSolver> make_linear_solver(SolverKind kind, MatrixSymmetry symmetry) {
  const bool symmetric = symmetry == MatrixSymmetry::symmetric_positive_definite;
  if (kind == SolverKind::automatic)
    // Benchmark result (docs/adr/0003-linear-solvers.md): banded factorisation wins on
    // along-track numbered catenary matrices for both symmetric and general matrices.
    kind = symmetric ? SolverKind::skyline_cholesky : SolverKind::banded_lu;
  ANCAT_ASSERT(symmetric || kind == SolverKind::banded_lu || kind == SolverKind::sparse_lu ||
               kind == SolverKind::skyline_lu);
  switch (kind) {
    case SolverKind::banded_cholesky:
      return std::make_unique<BandedCholeskySolver>();
    case SolverKind::skyline_cholesky:
      return std::make_unique<SkylineCholeskySolver>();
    case SolverKind::skyline_lu:
      return std::make_unique<SkylineLuSolver>();
    case SolverKind::banded_lu:
      return std::make_unique<BandedLuSolver>();
    case SolverKind::sparse_ldlt:
      return std::make_unique<SparseLdltSolver>("sparse_ldlt");
    case SolverKind::sparse_lu:
      return std::make_unique<SparseLuSolver>("sparse_lu");
    case SolverKind::automatic:
      break;
  }
  return std::make_unique<BandedLuSolver>();
}

}  // namespace ancat::linalg
