#pragma once
/// \file
/// The interface an integrator sees: M·a + C·v + f(q, t) = 0, with f the internal minus the
/// external force (contact included). It knows nothing of catenaries (MFEM's
/// SecondOrderTimeDependentOperator idea). The problem owns its linear algebra: the integrator asks
/// it to factorise c_K·K + c_C·C + c_M·M and to solve with it.

#include "ancat/core/types.hpp"

namespace ancat::dynamics {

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
};

}  // namespace ancat::dynamics
