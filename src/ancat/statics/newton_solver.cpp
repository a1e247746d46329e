#include "ancat/statics/newton_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace ancat::statics {

namespace {

/// Factorises the tangent; a symmetric solver that meets an indefinite tangent (e.g. a slack,
/// buckling state) is replaced by the general LU of the same family.
class TangentSolver {
 public:
  TangentSolver(linalg::SolverKind kind) : kind_(kind) {
    solver_ = linalg::make_linear_solver(kind, linalg::MatrixSymmetry::symmetric_positive_definite);
  }
  linalg::SolverStatus factorize(const linalg::SparseMatrix& tangent) {
    if (!analyzed_) {
      solver_->analyze(tangent);
      analyzed_ = true;
    }
    linalg::SolverStatus status = solver_->factorize(tangent);
    if (status == linalg::SolverStatus::not_positive_definite && !general_) {
      const bool sparse = kind_ == linalg::SolverKind::sparse_ldlt;
      solver_ =
          linalg::make_linear_solver(sparse ? linalg::SolverKind::sparse_lu : linalg::SolverKind::banded_lu,
                                     linalg::MatrixSymmetry::general);
      general_ = true;
      solver_->analyze(tangent);
      status = solver_->factorize(tangent);
    }
    return status;
  }
  linalg::SolverStatus solve(const VectorX& rhs, VectorX& x) const { return solver_->solve(rhs, x); }
  std::string name() const { return solver_->name(); }

 private:
  linalg::SolverKind kind_;
  std::unique_ptr<linalg::LinearSolver> solver_;
  bool analyzed_ = false;
  bool general_ = false;
};

/// Line search on the directional derivative of the potential, g(s) = Δqᵀ·R(q + s·Δq)
/// (Crisfield, Non-linear Finite Element Analysis of Solids and Structures, Vol. 1, §9.3):
/// the full step is kept when |g(1)| ≤ 0.8·|g(0)|, else the root of g in (0, 1) is bracketed by
/// the Illinois method. Unlike a search on ‖R‖, it is not misled by stiff axial DOFs.
double line_search(const assembly::System& system, const VectorX& q, const VectorX& step,
                   const VectorX& residual, double load_factor, const VectorX& extra_load, VectorX& trial,
                   VectorX& trial_residual) {
  const double g0 = step.dot(residual);
  if (!(g0 < 0.0)) return 1.0;  // not a descent direction (indefinite tangent): plain Newton
  auto g = [&](double s) {
    trial = q + s * step;
    system.residual(trial, load_factor, trial_residual, extra_load);
    const double value = step.dot(trial_residual);
    return std::isfinite(value) ? value : std::numeric_limits<double>::max();
  };
  const double tolerance = 0.8 * std::abs(g0);
  double high = 1.0;
  double g_high = g(high);
  if (std::abs(g_high) <= tolerance || g_high < 0.0) return 1.0;
  double low = 0.0;
  double g_low = g0;
  double best = 1.0;
  int side = 0;
  for (int iteration = 0; iteration < 10; ++iteration) {
    const double s = (low * g_high - high * g_low) / (g_high - g_low);
    const double gs = g(s);
    best = s;
    if (std::abs(gs) <= tolerance) break;
    if (gs > 0.0) {
      high = s;
      g_high = gs;
      if (side == -1) g_low *= 0.5;
      side = -1;
    } else {
      low = s;
      g_low = gs;
      if (side == 1) g_high *= 0.5;
      side = 1;
    }
  }
  return std::max(best, 1e-3);
}

/// Largest |K_ii| over the free DOFs (N/m).
double largest_diagonal(const linalg::SparseMatrix& tangent) {
  return tangent.diagonal().cwiseAbs().maxCoeff();
}

}  // namespace

StaticResult solve_static(const assembly::System& system, const VectorX& q_start, const NewtonOptions& options,
                          const VectorX& extra_load) {
  StaticResult result;
  result.q = q_start;
  const double reference =
      std::max({infinity_norm(system.constant_load()), infinity_norm(system.ramped_load()), 1.0});
  result.tolerance = options.relative_tolerance * reference;

  TangentSolver solver(options.solver);
  linalg::SparseMatrix tangent = system.pattern();
  VectorX residual, trial_residual, step, trial;
  // Round-off floor of the residual: about 100 ε·max|K_ii|·max(‖q‖∞, 1 m), which exceeds a
  // load-relative tolerance when the loads are small against EA (e.g. a cantilever tip load).
  system.residual_and_tangent(result.q, 0.0, residual, tangent, extra_load);
  result.tolerance =
      std::max(result.tolerance, 1e-14 * largest_diagonal(tangent) * std::max(1.0, infinity_norm(result.q)));

  double load_factor = 0.0;
  double increment = 1.0 / std::max(1, options.load_steps);
  int cuts = 0;
  while (load_factor < 1.0) {
    const double target = std::min(1.0, load_factor + increment);
    VectorX q = result.q;
    bool converged = false;
    std::string failure;
    system.residual_and_tangent(q, target, residual, tangent, extra_load);
    double norm = infinity_norm(residual);
    converged = norm <= result.tolerance;
    for (int iteration = 1; !converged && iteration <= options.max_iterations; ++iteration) {
      const linalg::SolverStatus status = solver.factorize(tangent);
      if (status != linalg::SolverStatus::success) {
        failure = "tangent factorisation failed (" + std::string(linalg::to_string(status)) + ")";
        break;
      }
      solver.solve(-residual, step);
      const double length =
          options.line_search ? line_search(system, q, step, residual, target, extra_load, trial, trial_residual)
                              : 1.0;
      q += length * step;
      system.residual_and_tangent(q, target, residual, tangent, extra_load);
      norm = infinity_norm(residual);
      ++result.iterations;
      result.history.push_back({target, iteration, norm, length});
      if (!std::isfinite(norm)) {
        failure = "residual is not finite";
        break;
      }
      if (norm <= result.tolerance) {
        converged = true;
        break;
      }
    }
    if (converged) {
      result.q = q;
      load_factor = target;
      result.load_factor = load_factor;
      ++result.load_increments;
      result.residual_norm = norm;
      continue;
    }
    if (failure.empty())
      failure = "no convergence in " + std::to_string(options.max_iterations) + " iterations";
    if (++cuts > options.max_step_cuts) {
      result.residual_norm = norm;
      result.message = "static solve failed at load factor " + std::to_string(target) + ": " + failure +
                       ", residual " + std::to_string(norm) + " N after " + std::to_string(cuts - 1) +
                       " step cuts";
      result.linear_solver = solver.name();
      return result;
    }
    increment *= 0.5;
  }
  result.converged = true;
  result.linear_solver = solver.name();
  result.message = "converged in " + std::to_string(result.iterations) + " iterations, " +
                   std::to_string(result.load_increments) + " load increments";
  return result;
}

}  // namespace ancat::statics
