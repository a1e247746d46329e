#pragma once
/// \file
/// The interface an integrator sees: M·a + C·v + f(q, t) = 0, with f the internal minus the
/// external force (contact included). It knows nothing of catenaries (MFEM's
/// SecondOrderTimeDependentOperator idea). The problem owns its linear algebra: the integrator asks
/// it to factorise c_K·K + c_C·C + c_M·M and to solve with it.

#include <utility>

#include "ancat/core/types.hpp"

namespace ancat::dynamics {

/// State of a second-order system.
struct State {
  double t = 0.0;  ///< time (s)
  VectorX q;       ///< positions
  VectorX v;       ///< velocities
  VectorX a;       ///< accelerations
};

/// The Newmark predictor of a step of length h from (q₀, v₀, a₀), with a₁ = a₀:
///   q_b = q₀ + h·v₀ + c_qa·a₀,  v_b = v₀ + c_va·a₀,  q₁ = q_b + c_q·a₁,  v₁ = v_b + c_v·a₁,
/// each entry evaluated in exactly this order (so that a problem computing them on the fly gets the
/// integrator's values bit for bit).
struct Predictor {
  double h = 0.0;     ///< step (s)
  double c_qa = 0.0;  ///< h²·(½ − β)
  double c_va = 0.0;  ///< h·(1 − γ)
  double c_q = 0.0;   ///< β·h²
  double c_v = 0.0;   ///< γ·h
  /// q_b of entry i.
  double q_base(double q0, double v0, double a0) const { return q0 + h * v0 + c_qa * a0; }
  /// v_b of entry i.
  double v_base(double v0, double a0) const { return v0 + c_va * a0; }
  /// v₁ of entry i at the predictor (a₁ = a₀).
  double v_predicted(double v0, double a0) const { return v_base(v0, a0) + c_v * a0; }
  /// The step residual's blended acceleration at the predictor: αm·a₀ + (1 − αm)·a₁ with a₁ = a₀
  /// (a₀ itself when αm = 0), each entry as the vector expression evaluates it.
  static double blended_a(double a0, double alpha_m) {
    return alpha_m != 0.0 ? alpha_m * a0 + (1.0 - alpha_m) * a0 : a0;
  }
  /// The blended velocity at the predictor: αf·v₀ + (1 − αf)·v₁.
  double blended_v(double v0, double a0, double alpha_f) const {
    return alpha_f * v0 + (1.0 - alpha_f) * v_predicted(v0, a0);
  }
};

/// A second-order system in time.
class SecondOrderProblem {
 public:
  virtual ~SecondOrderProblem() = default;
  /// Number of unknowns.
  virtual Index size() const = 0;
  /// f(q, t) = f_int(q) + f_contact(q, t) − f_ext(t) (N); zero on constrained DOFs.
  virtual void force(double t, const VectorX& q, VectorX& f) = 0;
  /// out = M·x.
  virtual void mass_times(const VectorX& x, VectorX& out) const = 0;
  /// out = C·x.
  virtual void damping_times(const VectorX& x, VectorX& out) const = 0;
  /// out = c_a·M·a + c_v·C·v + c_f·f(q, t): the step residual's n+1 part. The default composes
  /// the three calls; a problem may fuse them into one pass over its matrices.
  virtual void residual_terms(double t, const VectorX& q, const VectorX& a, const VectorX& v, double c_a,
                              double c_v, double c_f, VectorX& out) {
    VectorX work;
    mass_times(a, out);
    out *= c_a;
    damping_times(v, work);
    out += c_v * work;
    force(t, q, work);
    out += c_f * work;
  }
  /// Factorises the iteration matrix c_K·K + c_C·C + c_M·M about q (t for time-dependent parts);
  /// returns false if it is singular.
  virtual bool factorize(double t, const VectorX& q, double c_K, double c_C, double c_M) = 0;
  /// Solves the factorised iteration matrix: dx = A⁻¹·r.
  virtual void solve(const VectorX& r, VectorX& dx) const = 0;
  /// Zeroes the entries of constrained DOFs (fixed supports).
  virtual void constrain(VectorX& x) const = 0;
  /// True when solve() reads no constrained entry of r and writes zero to every constrained entry
  /// of dx: the integrator then skips constraining the residual and the correction (two sweeps
  /// over the constrained entries per iteration; a third of all DOFs under a planar reduction).
  virtual bool solve_keeps_constraints() const { return false; }
  /// The unknowns [first, second) that the problem holds at their initial values, with zero velocity
  /// and acceleration, all along (a block of constrained DOFs: the held ones of a moving-first
  /// numbering). The integrator reads none of their rows of the residual (the problem need not
  /// write them: they may hold anything), its solve writes zero there, and it may read their
  /// values in a state, which must stay the initial ones: so the integrator copies them into a
  /// state whose vectors it sizes and never touches them again. Empty by default.
  virtual std::pair<Index, Index> held_block() const { return {size(), size()}; }

  /// Optional fused residual of the family's step equation between s0 and s1 in one pass:
  ///   out = M·(αm·a₀ + (1−αm)·a₁) + αf·(C·v₀ + f(q₀, t₀)) + (1−αf)·(C·v₁ + f(q₁, t₁)).
  /// Returns false if the problem does not provide it (the integrator then composes
  /// residual_terms, keeping the t₀ part between iterations).
  /// The rows of constrained DOFs need not be zero: the integrator constrains the residual.
  virtual bool step_residual(const State& /*s0*/, const State& /*s1*/, double /*alpha_m*/, double /*alpha_f*/,
                             VectorX& /*out*/) {
    return false;
  }
  /// Optional: step_residual with s1 the predictor of s0 (`predictor`, a₁ = a₀), of which only the
  /// positions q1 are given — the problem evaluates v₁, a₁ and the blends on the fly, so that the
  /// first iteration of a step neither writes nor reads those vectors. Returns false if the problem
  /// does not provide it (the integrator then writes the predictor's v₁ and a₁ and calls step_residual).
  virtual bool predicted_step_residual(const State& /*s0*/, const VectorX& /*q1*/, const Predictor& /*predictor*/,
                                       double /*alpha_m*/, double /*alpha_f*/, VectorX& /*out*/) {
    return false;
  }
  /// Optional: predicted_step_residual that also writes the predictor's positions into q1 (sized,
  /// unwritten; every entry predictor.q_base(q0, v0, a0) + predictor.c_q·a0, as the integrator
  /// would) in the sweep over the state at t₀ it makes anyway, so that the integrator's own
  /// predictor sweep is saved. Returns false, q1 untouched, if the problem does not provide it.
  virtual bool predicted_step_residual_writing_q1(const State& /*s0*/, VectorX& /*q1*/,
                                                  const Predictor& /*predictor*/, double /*alpha_m*/,
                                                  double /*alpha_f*/, VectorX& /*out*/) {
    return false;
  }
  /// True when the matrix and corrections used by the last solve() are the exact Jacobian of the
  /// residual all along the way from the point where it was last evaluated to (t, q): a
  /// piecewise-linear problem whose pieces (slack droppers, contact) did not change. The last
  /// Newton correction then solved the step equation exactly and the step is converged.
  virtual bool correction_exact(double /*t*/, const VectorX& /*q*/) const { return false; }
};

}  // namespace ancat::dynamics
