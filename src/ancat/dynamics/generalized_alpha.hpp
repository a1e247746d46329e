#pragma once
/// \file
/// The Newmark / HHT-α / generalized-α family as parameter sets of one integrator (Chung & Hulbert,
/// J. Appl. Mech. 60, 1993; Hilber, Hughes & Taylor, EESD 5, 1977; methods.md §3.1):
///   (1−αm)·M·a₁ + αm·M·a₀ + (1−αf)·(C·v₁ + f(q₁, t₁)) + αf·(C·v₀ + f(q₀, t₀)) = 0,
///   q₁ = q₀ + h·v₀ + h²·((½ − β)·a₀ + β·a₁),  v₁ = v₀ + h·((1 − γ)·a₀ + γ·a₁).
/// Each step is solved by modified Newton: the iteration matrix
/// (1−αm)/(β·h²)·M + (1−αf)·γ/(β·h)·C + (1−αf)·K is factorised only when h changes or the
/// iteration converges slowly, since the inertia term dominates it at catenary time steps
/// (methods.md §3.2).

#include <string>

#include "ancat/dynamics/second_order_problem.hpp"

namespace ancat::dynamics {

/// Parameters of the family (Chung–Hulbert convention: x_{n+1−α} = (1 − α)·x_{n+1} + α·x_n).
struct AlphaParameters {
  double alpha_m = 0.0;          ///< inertia weight αm
  double alpha_f = 0.0;          ///< force weight αf
  double beta = 0.25;            ///< Newmark β
  double gamma = 0.5;            ///< Newmark γ
  std::string name = "newmark";  ///< for reports

  /// Trapezoidal Newmark (β = ¼, γ = ½): second order, no numerical damping.
  static AlphaParameters newmark();
  /// HHT-α with α ∈ [−⅓, 0]: αm = 0, αf = −α, γ = ½ − α, β = ¼(1 − α)².
  static AlphaParameters hht(double alpha);
  /// Generalized-α with spectral radius ρ∞ ∈ [0, 1]: αm = (2ρ∞ − 1)/(ρ∞ + 1), αf = ρ∞/(ρ∞ + 1).
  static AlphaParameters generalized_alpha(double rho_infinity);
};

/// Settings of the step solver.
struct StepOptions {
  double tolerance = 1e-7;  ///< ‖Δq‖∞ (m) ending the Newton iteration (k_s·1e-7 m = 5 mN)
  int max_iterations = 25;  ///< Newton iterations per step
  int refactor_after = 6;   ///< refactorise when a step needed more iterations than this
};

/// Outcome of one step.
struct StepReport {
  bool converged = false;     ///< Newton converged
  int iterations = 0;         ///< Newton iterations
  bool refactorized = false;  ///< the iteration matrix was factorised for this step
  bool finite = true;         ///< false when a Newton correction was NaN or infinite
  bool factorized = true;     ///< false when the iteration matrix could not be factorised
};

/// One-step integrator of the family.
class GeneralizedAlpha {
 public:
  /// Integrator with the given parameters and step options.
  GeneralizedAlpha(AlphaParameters parameters, StepOptions options = {});

  /// Consistent initial acceleration a₀ = −M⁻¹(C·v₀ + f(q₀, t₀)) is the caller's business; this
  /// advances `state` by h into `next` (state is unchanged; `state` and `next` must be distinct
  /// objects: the update rereads the state at t₀). The factorisation is kept between calls and
  /// redone when h changes.
  StepReport step(SecondOrderProblem& problem, const State& state, double h, State& next);
  /// The parameters.
  const AlphaParameters& parameters() const { return parameters_; }

 private:
  AlphaParameters parameters_;
  StepOptions options_;
  double factorized_h_ = 0.0;
  VectorX previous_part_, residual_, correction_;
};

}  // namespace ancat::dynamics
