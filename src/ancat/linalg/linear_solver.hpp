#pragma once
/// \file
/// Linear-solver interface with Eigen's life cycle: analyse the pattern once, factorise whenever
/// the values change, solve many times; every phase reports a status instead of throwing.

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ancat/core/types.hpp"
#include "ancat/linalg/sparse_matrix.hpp"

namespace ancat::linalg {

/// Outcome of a solver phase.
enum class SolverStatus {
  success,                ///< phase completed
  not_analyzed,           ///< factorize() before analyze(), or solve() before factorize()
  pattern_mismatch,       ///< the matrix is not the size/shape analysed
  singular,               ///< zero pivot (LU) or singular matrix
  not_positive_definite,  ///< Cholesky/LDLᵀ met a non-positive pivot
};

/// Human-readable name of a status ("success", "singular", ...).
std::string_view to_string(SolverStatus status);

/// What the caller promises about the matrix. Symmetric solvers read only the lower triangle.
enum class MatrixSymmetry {
  symmetric_positive_definite,  ///< K, M, the Newmark iteration matrix with symmetric C
  general,                      ///< non-symmetric (element-wise Rayleigh damping of the seed paper)
};

/// Available factorisations.
enum class SolverKind {
  banded_cholesky,   ///< LAPACK dpbtrf/dpbtrs on band storage (SPD only)
  skyline_cholesky,  ///< own envelope Cholesky (SPD only)
  skyline_lu,        ///< own envelope LU without pivoting (symmetric pattern, positive definite
                     ///< symmetric part: the iteration matrix with element-wise damping)
  banded_lu,         ///< LAPACK dgbtrf/dgbtrs with partial pivoting (general)
  sparse_ldlt,       ///< Eigen SimplicialLDLT with AMD ordering (symmetric)
  sparse_lu,         ///< Eigen SparseLU with COLAMD ordering (general)
  automatic,         ///< the benchmark winner for the given symmetry (docs/adr/0003)
};

/// Name of a solver kind as used in configuration files ("banded_cholesky", ...).
std::string_view to_string(SolverKind kind);

/// Storage precision of the factor that the solves read.
enum class FactorPrecision {
  double_precision,  ///< the factor as computed (default)
  single_precision,  ///< factorised in double, stored rounded to float; solves widen each entry and
                     ///< sum in double (mixed precision: half the bytes per solve, ADR 0006)
};

/// Right-hand sides one pass of the envelope solvers' block kernels serves (register budget).
inline constexpr int kBlockWidth = 8;

/// The width the envelope block kernels solve `count` right-hand sides in (zero columns added):
/// chunks of eight, and what is left in one pass of two, four or eight columns — whichever is
/// the narrowest that holds it (a pass of two costs about 0.8 of a pass of four, of four about
/// 0.7 of a pass of eight: `BM_LineSolveBlock`). One column stays one (the single solve).
inline constexpr Index block_solve_width(Index count) {
  if (count <= 1) return count;
  const Index rest = count % kBlockWidth;
  const Index tail = rest == 0 ? 0 : rest <= 2 ? 2 : rest <= 4 ? 4 : kBlockWidth;
  return count - rest + tail;
}

/// A solution kept on the window of its significant entries: x[begin + i] = values[i], zero elsewhere.
struct LocalSolution {
  Index begin = 0;             ///< first index of the window
  std::vector<double> values;  ///< the entries on the window
};

/// Square sparse linear solver A·x = b.
class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  /// Analyses the sparsity pattern (ordering, band width, storage); call again if it changes.
  virtual SolverStatus analyze(const SparseMatrix& matrix) = 0;
  /// Factorises the values of a matrix with the analysed pattern.
  virtual SolverStatus factorize(const SparseMatrix& matrix) = 0;
  /// Solves with the current factors; `solution` may alias nothing else. Size of `rhs` = n.
  virtual SolverStatus solve(const VectorX& rhs, VectorX& solution) const = 0;
  /// Solves for k right-hand sides at once, in place: x is n×k row-major (x[i·k + r] is entry i
  /// of right-hand side r; n the analysed size). Each column's result is bitwise that of solve() on it; the envelope
  /// solvers read their factor once per kBlockWidth columns (batched runs, ADR 0006), the others
  /// solve column by column.
  virtual SolverStatus solve_block(double* x, Index n, Index k) const;
  /// x = A⁻¹·b for a b with few nonzeros (index, value), computed only on the window where x
  /// exceeds about `drop` times its largest entry (the envelope solvers: the inverse of a banded,
  /// diagonally dominant matrix decays away from the diagonal; envelope_local_solve.hpp). Returns
  /// false where the solver has none (the caller solves in full).
  virtual bool solve_local(const std::vector<std::pair<Index, double>>& b, double drop, LocalSolution& x) const {
    (void)b, (void)drop, (void)x;
    return false;
  }
  /// Chooses the factor's storage precision, effective from the next factorize(); returns false
  /// (and keeps double) where the solver has no single-precision storage (only the envelope
  /// solvers have it).
  virtual bool set_factor_precision(FactorPrecision precision) {
    return precision == FactorPrecision::double_precision;
  }
  /// Status of the last analyze/factorize call.
  virtual SolverStatus status() const = 0;
  /// Short name for reports, e.g. "banded_cholesky".
  virtual std::string name() const = 0;
};

/// Creates a solver. `automatic` resolves to the fastest measured kind for `symmetry`;
/// asking for a symmetric factorisation of a general matrix is a programming error.
std::unique_ptr<LinearSolver> make_linear_solver(SolverKind kind, MatrixSymmetry symmetry);

}  // namespace ancat::linalg
