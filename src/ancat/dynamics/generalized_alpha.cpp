#include "ancat/dynamics/generalized_alpha.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ancat::dynamics {

namespace {

/// max|x[i]| over n entries, NaN if any entry is not finite. In a loop of its own with four partial
/// maxima: folded into the update loop, the reduction kept that loop from being vectorised (a max
/// is exact in any order, so the value is the same).
double largest_magnitude(const double* x, Index n) {
  double m[4] = {0.0, 0.0, 0.0, 0.0};
  bool nan = false;
  Index i = 0;
  for (; i + 4 <= n; i += 4)
    for (int k = 0; k < 4; ++k) {
      const double a = std::abs(x[i + k]);
      m[k] = m[k] < a ? a : m[k];
      nan = nan || a != a;
    }
  for (; i < n; ++i) {
    const double a = std::abs(x[i]);
    m[0] = m[0] < a ? a : m[0];
    nan = nan || a != a;
  }
  const double largest = std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
  return nan || !std::isfinite(largest) ? std::numeric_limits<double>::quiet_NaN() : largest;
}

/// q₁ −= Δq, then a₁ and v₁ from q₁ (q_b, v_b recomputed from the state at t₀). The seven vectors
/// are distinct (state, next and the correction are different objects), which lets the loop be
/// vectorised: with that many pointers the compiler does not version it for aliasing. `Predicted`:
/// q₁ still holds the predictor (the first iteration), which is recomputed from the state at t₀ by
/// the predictor's own expression instead of read (the same value; one vector fewer to read).
template <bool Predicted>
void correct_state(Index n, const double* __restrict dq, double* __restrict q1, double* __restrict a1,
                   double* __restrict v1, const double* __restrict q0, const double* __restrict v0,
                   const double* __restrict a0, const Predictor p, double inverse_c_q) {
  for (Index i = 0; i < n; ++i) {
    const double base = p.q_base(q0[i], v0[i], a0[i]);
    if constexpr (Predicted)
      q1[i] = (base + p.c_q * a0[i]) - dq[i];
    else
      q1[i] -= dq[i];
    a1[i] = (q1[i] - base) * inverse_c_q;
    v1[i] = p.v_base(v0[i], a0[i]) + p.c_v * a1[i];
  }
}

}  // namespace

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
  // The problem's held block is the same in every state of the run: copied into `next` when its
  // vectors are sized here, left alone otherwise. The sweeps below run over the two ranges around it.
  const auto [held_begin, held_end] = problem.held_block();
  const Index held_count = held_end - held_begin;
  if (next.q.size() != n || next.v.size() != n || next.a.size() != n) {
    next.q.resize(n);
    next.v.resize(n);
    next.a.resize(n);
    next.q.segment(held_begin, held_count) = state.q.segment(held_begin, held_count);
    next.v.segment(held_begin, held_count) = state.v.segment(held_begin, held_count);
    next.a.segment(held_begin, held_count) = state.a.segment(held_begin, held_count);
  }
  const Index ranges[2][2] = {{0, held_begin}, {held_end, n}};
  const double* q0 = state.q.data();
  const double* v0 = state.v.data();
  const double* a0 = state.a.data();
  // The problem may write q₁ in its own first residual's sweep; else it is written here.
  const bool predicted_by_problem =
      problem.predicted_step_residual_writing_q1(state, next.q, predictor, am, af, residual_);
  if (!predicted_by_problem) {
    double* q1 = next.q.data();
    for (const auto& range : ranges)
      for (Index i = range[0]; i < range[1]; ++i) q1[i] = predictor.q_base(q0[i], v0[i], a0[i]) + predictor.c_q * a0[i];
  }
  const double inverse_c_q = 1.0 / (beta * h * h);
  const bool keeps_constraints = problem.solve_keeps_constraints();
  for (int iteration = 1; iteration <= options_.max_iterations; ++iteration) {
    bool evaluated = iteration == 1 && (predicted_by_problem ||
                                        problem.predicted_step_residual(state, next.q, predictor, am, af, residual_));
    if (!evaluated) {
      if (iteration == 1) {  // the predictor's v₁ and a₁
        double* v1 = next.v.data();
        double* a1 = next.a.data();
        for (const auto& range : ranges)
          for (Index i = range[0]; i < range[1]; ++i) {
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
    if (!keeps_constraints) problem.constrain(residual_);
    // The Newton correction is Δq = −A⁻¹·r: the solve takes r as it is and the update subtracts
    // (the same values bit for bit as negating r first: every operation of a linear solve is odd).
    problem.solve(residual_, correction_);
    if (!keeps_constraints) problem.constrain(correction_);
    // q₁ += Δq, then a₁ and v₁ from it (q_b, v_b recomputed from the state at t₀); then max|Δq|.
    double change = 0.0;
    {
      for (const auto& range : ranges) {
        const Index b = range[0], count = range[1] - range[0];
        const double* dq = correction_.data() + b;
        if (iteration == 1)  // q₁ is the predictor's (the problem's residual only reads it)
          correct_state<true>(count, dq, next.q.data() + b, next.a.data() + b, next.v.data() + b, q0 + b, v0 + b,
                              a0 + b, predictor, inverse_c_q);
        else
          correct_state<false>(count, dq, next.q.data() + b, next.a.data() + b, next.v.data() + b, q0 + b, v0 + b,
                               a0 + b, predictor, inverse_c_q);
        const double largest = largest_magnitude(dq, count);
        change = std::isnan(largest) || std::isnan(change) ? std::numeric_limits<double>::quiet_NaN()
                                                           : std::max(change, largest);
      }
    }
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
