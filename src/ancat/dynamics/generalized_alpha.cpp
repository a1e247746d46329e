#include "ancat/dynamics/generalized_alpha.hpp"

#include <cmath>

namespace ancat::dynamics {

AlphaParameters AlphaParameters::newmark() {
  return {0.0, 0.0, 0.25, 0.5, "newmark"};
}

AlphaParameters AlphaParameters::hht(double alpha) {
  return {0.0, -alpha, 0.25 * (1.0 - alpha) * (1.0 - alpha), 0.5 - alpha, "hht"};
}

AlphaParameters AlphaParameters::generalized_alpha(double rho_infinity) {
  const double alpha_m = (2.0 * rho_infinity - 1.0) / (rho_infinity + 1.0);
  const double alpha_f = rho_infinity / (rho_infinity + 1.0);
  const double gamma = 0.5 - alpha_m + alpha_f;
  return {alpha_m, alpha_f, 0.25 * (1.0 - alpha_m + alpha_f) * (1.0 - alpha_m + alpha_f), gamma,
          "generalized_alpha"};
}

GeneralizedAlpha::GeneralizedAlpha(AlphaParameters parameters, StepOptions options)
    : parameters_(std::move(parameters)), options_(options) {}

StepReport GeneralizedAlpha::step(SecondOrderProblem& problem, const State& state, double h, State& next) {
  const double am = parameters_.alpha_m, af = parameters_.alpha_f;
  const double beta = parameters_.beta, gamma = parameters_.gamma;
  StepReport report;
  const double c_M = (1.0 - am) / (beta * h * h);
  const double c_C = (1.0 - af) * gamma / (beta * h);
  const double c_K = 1.0 - af;
  if (factorized_h_ != h) {
    if (!problem.factorize(state.t + h, state.q, c_K, c_C, c_M)) return report;
    factorized_h_ = h;
    report.refactorized = true;
  }
  bool previous_known = false;  // αm·M·a₀ + αf·(C·v₀ + f(q₀, t₀)), when the problem has no fused residual
  // Predictor: a₁ = a₀ (constant acceleration), q₁ and v₁ from the Newmark formulas.
  next.t = state.t + h;
  q_base_ = state.q + h * state.v + (h * h * (0.5 - beta)) * state.a;
  v_base_ = state.v + (h * (1.0 - gamma)) * state.a;
  const VectorX& q_base = q_base_;
  const VectorX& v_base = v_base_;
  next.a = state.a;
  next.q = q_base + (beta * h * h) * next.a;
  next.v = v_base + (gamma * h) * next.a;
  for (int iteration = 1; iteration <= options_.max_iterations; ++iteration) {
    if (!problem.step_residual(state, next, am, af, residual_)) {
      if (!previous_known) {
        problem.residual_terms(state.t, state.q, state.a, state.v, am, af, af, previous_part_);
        previous_known = true;
      }
      problem.residual_terms(next.t, next.q, next.a, next.v, 1.0 - am, 1.0 - af, 1.0 - af, residual_);
      residual_ += previous_part_;
    }
    problem.constrain(residual_);
    residual_ *= -1.0;
    problem.solve(residual_, correction_);
    problem.constrain(correction_);
    next.q += correction_;
    next.a = (next.q - q_base) * (1.0 / (beta * h * h));
    next.v = v_base + (gamma * h) * next.a;
    report.iterations = iteration;
    const double change = correction_.cwiseAbs().maxCoeff();
    if (!std::isfinite(change)) return report;
    if (change <= options_.tolerance || problem.correction_exact(next.t, next.q)) {
      report.converged = true;
      break;
    }
  }
  if (report.iterations > options_.refactor_after) factorized_h_ = 0.0;
  return report;
}

}  // namespace ancat::dynamics
