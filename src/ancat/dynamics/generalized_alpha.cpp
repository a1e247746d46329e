#include "ancat/dynamics/generalized_alpha.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
    if (!problem.factorize(state.t + h, state.q, c_K, c_C, c_M)) {
      report.factorized = false;
      return report;
    }
    factorized_h_ = h;
    report.refactorized = true;
  }
  bool previous_known = false;  // αm·M·a₀ + αf·(C·v₀ + f(q₀, t₀)), when the problem has no fused residual
  // Predictor: a₁ = a₀ (constant acceleration), q₁ and v₁ from the Newmark formulas. Only q₁ is
  // written here; v₁ and a₁ are written when the problem cannot evaluate the first residual from q₁
  // and the state at t₀ (predicted_step_residual), and the update computes them from the correction.
  // Every entry is computed as the vector expressions would (same operations, same order).
  next.t = state.t + h;
  const Index n = state.q.size();
  const Predictor predictor{h, h * h * (0.5 - beta), h * (1.0 - gamma), beta * h * h, gamma * h};
  next.q.resize(n);
  next.v.resize(n);
  next.a.resize(n);
  const double* q0 = state.q.data();
  const double* v0 = state.v.data();
  const double* a0 = state.a.data();
  {
    double* q1 = next.q.data();
    for (Index i = 0; i < n; ++i) q1[i] = predictor.q_base(q0[i], v0[i], a0[i]) + predictor.c_q * a0[i];
  }
  const double inverse_c_q = 1.0 / (beta * h * h);
  for (int iteration = 1; iteration <= options_.max_iterations; ++iteration) {
    bool evaluated = iteration == 1 && problem.predicted_step_residual(state, next.q, predictor, am, af, residual_);
    if (!evaluated) {
      if (iteration == 1) {  // the predictor's v₁ and a₁
        double* v1 = next.v.data();
        double* a1 = next.a.data();
        for (Index i = 0; i < n; ++i) {
          v1[i] = predictor.v_predicted(v0[i], a0[i]);
          a1[i] = a0[i];
        }
      }
      evaluated = problem.step_residual(state, next, am, af, residual_);
    }
    if (!evaluated) {
      if (!previous_known) {
        problem.residual_terms(state.t, state.q, state.a, state.v, am, af, af, previous_part_);
        previous_known = true;
      }
      problem.residual_terms(next.t, next.q, next.a, next.v, 1.0 - am, 1.0 - af, 1.0 - af, residual_);
      residual_ += previous_part_;
    }
    problem.constrain(residual_);
    // The Newton correction is Δq = −A⁻¹·r: the solve takes r as it is and the update subtracts
    // (the same values bit for bit as negating r first: every operation of a linear solve is odd).
    problem.solve(residual_, correction_);
    problem.constrain(correction_);
    // q₁ += Δq, then a₁ and v₁ from it (q_b, v_b recomputed from the state at t₀), and max|Δq|: one pass.
    double change = 0.0;
    bool finite = true;
    {
      const double* dq = correction_.data();
      double* q1 = next.q.data();
      double* a1 = next.a.data();
      double* v1 = next.v.data();
      for (Index i = 0; i < n; ++i) {
        q1[i] -= dq[i];
        a1[i] = (q1[i] - predictor.q_base(q0[i], v0[i], a0[i])) * inverse_c_q;
        v1[i] = predictor.v_base(v0[i], a0[i]) + predictor.c_v * a1[i];
        change = std::max(change, std::abs(dq[i]));
        finite = finite && std::isfinite(dq[i]);
      }
    }
    if (!finite) change = std::numeric_limits<double>::quiet_NaN();
    report.iterations = iteration;
    report.finite = std::isfinite(change);
    if (!report.finite) return report;
    if (change <= options_.tolerance || problem.correction_exact(next.t, next.q)) {
      report.converged = true;
      break;
    }
  }
  if (report.iterations > options_.refactor_after) factorized_h_ = 0.0;
  return report;
}

}  // namespace ancat::dynamics
