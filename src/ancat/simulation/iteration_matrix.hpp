#pragma once
/// \file
/// The catenary block of the interaction problem's iteration matrix A₀ = c_K·K + c_C·C + c_M·M on
/// the DOFs the solver moves (neither fixed nor held by the planar reduction), factorised by the
/// envelope solvers (linalg/skyline_*.hpp; ADR 0006).

#include <memory>
#include <vector>

#include "ancat/core/types.hpp"
#include "ancat/linalg/linear_solver.hpp"
#include "ancat/linalg/sparse_matrix.hpp"
#include "ancat/linalg/windowed_vector.hpp"

namespace ancat::simulation {

/// A₀ of the catenary on its moving DOFs.
class CatenaryIterationMatrix {
 public:
  /// On `pattern` (the system's) without the `held` DOFs; Cholesky when `symmetric`, else LU
  /// without pivoting (element-wise damping: non-symmetric with a positive definite symmetric part);
  /// the factor stored in `precision`.
  CatenaryIterationMatrix(const linalg::SparseMatrix& pattern, const std::vector<char>& held, bool symmetric,
                          linalg::FactorPrecision precision = linalg::FactorPrecision::double_precision);
  /// Factorises `stiffness_and_mass` (c_K·K + c_M·M on the pattern's values) + c_C·C; false if singular.
  bool factorize(const std::vector<double>& stiffness_and_mass, const linalg::SparseMatrix& damping, double c_C);
  /// dx = A₀⁻¹·r on the moving DOFs (full-length vectors; the other entries of dx are left alone).
  void solve(const VectorX& r, VectorX& dx) const;
  /// dx[r] = A₀⁻¹·rhs[r] for every r in one pass over the factor (bitwise the solve() of each);
  /// `block` is scratch.
  void solve_many(const std::vector<const VectorX*>& rhs, const std::vector<VectorX*>& dx,
                  std::vector<double>& block) const;
  /// column = A₀⁻¹·b for b given by its nonzeros (system DOFs; those not moving are ignored), on
  /// the window of its significant entries, trimmed at 1e-15 of its largest (as
  /// WindowedVector::trimmed); false where the solver has no local solve.
  bool solve_local(const std::vector<std::pair<Index, double>>& b, linalg::WindowedVector& column) const;
  /// Number of moving DOFs.
  Index moving_size() const { return static_cast<Index>(moving_.size()); }
  /// True when the moving DOFs are the first moving_size() ones (a moving-first numbering,
  /// dynamic_numbering.hpp): the single solve then works in place on dx.
  bool moving_first() const { return moving_first_; }

 private:
  std::vector<Index> moving_;           // the solver's unknowns, ascending
  std::vector<Index> position_;         // each DOF's index among them, or −1
  linalg::SparseMatrix matrix_;         // A₀ on the moving DOFs
  std::vector<int> to_moving_value_;    // value index in matrix_ of each pattern entry, or −1
  std::unique_ptr<linalg::LinearSolver> solver_;
  bool analyzed_ = false;
  bool moving_first_ = false;
  mutable VectorX rhs_, solution_;
};

}  // namespace ancat::simulation
