#include "ancat/statics/modal_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include "ancat/linalg/linear_solver.hpp"

namespace ancat::statics {

namespace {

using linalg::SparseMatrix;

/// Restriction of a matrix to the free DOFs (rows and columns in `free` order).
SparseMatrix restrict_to(const SparseMatrix& matrix, const std::vector<Index>& free, Index n) {
  std::vector<int> reduced(static_cast<std::size_t>(n), -1);
  for (std::size_t k = 0; k < free.size(); ++k)
    reduced[static_cast<std::size_t>(free[k])] = static_cast<int>(k);
  std::vector<Eigen::Triplet<double, int>> entries;
  entries.reserve(static_cast<std::size_t>(matrix.nonZeros()));
  for (Index col = 0; col < matrix.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(matrix, col); it; ++it) {
      const int r = reduced[static_cast<std::size_t>(it.row())];
      const int c = reduced[static_cast<std::size_t>(col)];
      if (r >= 0 && c >= 0) entries.emplace_back(r, c, it.value());
    }
  SparseMatrix out(static_cast<Index>(free.size()), static_cast<Index>(free.size()));
  out.setFromTriplets(entries.begin(), entries.end());
  out.makeCompressed();
  return out;
}

/// y = (K − σM)⁻¹·x with our banded factorisation (Spectra's shift-invert operator concept).
class ShiftInvertOperator {
 public:
  using Scalar = double;
  ShiftInvertOperator(const SparseMatrix& stiffness, const SparseMatrix& mass)
      : stiffness_(stiffness), mass_(mass) {}
  Index rows() const { return stiffness_.rows(); }
  Index cols() const { return stiffness_.cols(); }
  void set_shift(double sigma) {
    const SparseMatrix shifted = stiffness_ - sigma * mass_;
    // K − σM is indefinite when σ lies above the lowest eigenvalue, so use LU.
    solver_ = linalg::make_linear_solver(linalg::SolverKind::automatic, linalg::MatrixSymmetry::general);
    solver_->analyze(shifted);
    if (solver_->factorize(shifted) != linalg::SolverStatus::success)
      throw std::runtime_error("K - sigma*M is singular at the chosen shift");
  }
  void perform_op(const double* in, double* out) const {
    const VectorX x = Eigen::Map<const VectorX>(in, rows());
    VectorX y;
    solver_->solve(x, y);
    Eigen::Map<VectorX>(out, rows()) = y;
  }

 private:
  const SparseMatrix& stiffness_;
  const SparseMatrix& mass_;
  std::unique_ptr<linalg::LinearSolver> solver_;
};

}  // namespace

ModalResult modal_analysis(const assembly::System& system, const VectorX& q_static,
                           const ModalOptions& options) {
  ModalResult result;
  const std::vector<Index> free = system.free_dofs();
  const auto n = static_cast<Index>(free.size());
  if (options.mode_count < 1 || options.mode_count >= n) {
    result.message = "mode_count must be in [1, number of free DOFs - 1]";
    return result;
  }
  SparseMatrix full_stiffness, full_mass;
  system.combined_matrix(q_static, 1.0, 0.0, full_stiffness);
  system.mass_matrix(full_mass);
  const SparseMatrix stiffness = restrict_to(full_stiffness, free, system.dof_count());
  const SparseMatrix mass = restrict_to(full_mass, free, system.dof_count());

  // A shift slightly below the target keeps K − σM non-singular for a rigid-body-free structure.
  const double omega = 2.0 * std::numbers::pi * options.shift_hz;
  const double sigma = omega * omega - 1e-3;
  ShiftInvertOperator op(stiffness, mass);
  Spectra::SparseSymMatProd<double, Eigen::Lower, Eigen::ColMajor, int> mass_op(mass);
  const Index nev = options.mode_count;
  const Index ncv = std::min<Index>(n, std::max<Index>(2 * nev + 1, 20));
  try {
    Spectra::SymGEigsShiftSolver<ShiftInvertOperator, decltype(mass_op), Spectra::GEigsMode::ShiftInvert>
        eigs(op, mass_op, nev, ncv, sigma);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, options.max_restarts, options.tolerance,
                 Spectra::SortRule::SmallestAlge);
    if (eigs.info() != Spectra::CompInfo::Successful) {
      result.message = "eigenvalue iteration did not converge";
      return result;
    }
    const Eigen::VectorXd lambda = eigs.eigenvalues();
    const Eigen::MatrixXd vectors = eigs.eigenvectors();
    result.frequencies_hz.resize(nev);
    result.modes = Eigen::MatrixXd::Zero(system.dof_count(), nev);
    for (Index k = 0; k < nev; ++k) {
      result.frequencies_hz(k) = std::sqrt(std::max(lambda(k), 0.0)) / (2.0 * std::numbers::pi);
      for (Index i = 0; i < n; ++i) result.modes(free[static_cast<std::size_t>(i)], k) = vectors(i, k);
    }
  } catch (const std::exception& error) {
    result.message = std::string("modal analysis failed: ") + error.what();
    return result;
  }
  result.converged = true;
  return result;
}

}  // namespace ancat::statics
