#pragma once
/// \file
/// Static equilibrium f_int(q) = f_constant + λ·f_ramped by Newton's method with load stepping
/// (λ from 0 to 1, increments halved on failure) and a line search on the potential.

#include <string>
#include <vector>

#include "ancat/assembly/system.hpp"
#include "ancat/linalg/linear_solver.hpp"

namespace ancat::statics {

/// Settings of the static Newton solver.
struct NewtonOptions {
  /// An increment converges when ‖R‖∞ ≤ max(tol·max(‖f_ext‖∞, 1 N), round-off floor), the floor
  /// being 1e-14·max|K_ii|·max(‖q‖∞, 1 m).
  double relative_tolerance = 1e-9;
  int max_iterations = 30;  ///< Newton iterations per load increment
  int load_steps = 1;       ///< initial number of equal load increments
  int max_step_cuts = 10;   ///< halvings of a failed increment before giving up
  bool line_search = true;  ///< line search on Δqᵀ·R(q + s·Δq) (Crisfield)
  linalg::SolverKind solver = linalg::SolverKind::automatic;  ///< linear solver
};

/// One Newton iteration, for convergence reports.
struct NewtonIterate {
  double load_factor = 0.0;    ///< λ of the increment
  int iteration = 0;           ///< 1-based within the increment
  double residual_norm = 0.0;  ///< ‖R‖∞ after the update (N)
  double step_length = 1.0;    ///< accepted line-search factor s
};

/// Result of a static solve.
struct StaticResult {
  VectorX q;                           ///< final DOF vector (converged or last iterate)
  bool converged = false;              ///< λ = 1 reached with the tolerance met
  std::string message;                 ///< why it stopped (always set)
  int iterations = 0;                  ///< Newton iterations in total
  int load_increments = 0;             ///< accepted load increments
  double load_factor = 0.0;            ///< last converged λ
  double residual_norm = 0.0;          ///< final ‖R‖∞ (N)
  double tolerance = 0.0;              ///< the absolute tolerance used (N)
  std::string linear_solver;           ///< name of the factorisation used
  std::vector<NewtonIterate> history;  ///< every iteration
};

/// Solves the static equilibrium of `system` starting from `q_start`.
StaticResult solve_static(const assembly::System& system, const VectorX& q_start,
                          const NewtonOptions& options = {}, const VectorX& extra_load = VectorX());

}  // namespace ancat::statics
