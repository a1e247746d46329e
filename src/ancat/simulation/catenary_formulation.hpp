#pragma once
/// \file
/// How the catenary's part of the interaction problem is evaluated, behind one small interface:
/// the nonlinear ANCF model (the reference, as in the seed paper) or the model linearised about
/// the shape-found state with piecewise-linear (slack) droppers (the fast path, methods.md §3.2).
/// A formulation gives the catenary rows of the residual, the stiffness part of the iteration
/// matrix, and — when piecewise linear — the pieces (slack droppers) as rank-one changes of it.

#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "ancat/assembly/system.hpp"
#include "ancat/core/types.hpp"
#include "ancat/dynamics/second_order_problem.hpp"
#include "ancat/linalg/sparse_matrix.hpp"
#include "ancat/simulation/fused_matrices.hpp"

namespace ancat::simulation {

/// How the catenary's internal force is evaluated.
enum class Formulation {
  nonlinear,   ///< full nonlinear ANCF model (the reference, as in the seed paper)
  linearised,  ///< wires, steady arms and supports linear about the shape-found state; droppers
               ///< piecewise linear (slack) and contact nonlinear: a step is one linear solve
               ///< unless a dropper or contact changes state in it (the fast path, methods.md §3.2)
};

/// Storage precision of the linearised fast path's matrices (issue #14 item 2, ADR 0006).
enum class Precision {
  double_precision,  ///< everything in double (the default and the reference)
  mixed,             ///< the factor of A₀ and the packed M and C stored rounded to float (K stays in
                     ///< double), every product and sum in double: fewer bytes per step; statistics
                     ///< bounded at 0.05 % of double (tests/dynamics/precision_test.cpp); linearised only
};

/// A piece's rank-one change d·u·uᵀ of the catenary stiffness (before the factor c_K).
struct StiffnessPiece {
  std::size_t id = 0;                                   ///< which piece (its cached column)
  const std::vector<std::pair<Index, double>>* u = nullptr;  ///< nonzeros of u (global DOFs)
  double stiffness = 0.0;                               ///< d (N/m)
};

/// The catenary rows of the interaction problem (unknowns 0 … system.dof_count() − 1).
class CatenaryFormulation {
 public:
  virtual ~CatenaryFormulation() = default;
  /// f(q) = f_int − f_ext of the catenary (N) into f (catenary size; q may be longer), the pieces
  /// included; remembers the pieces' state.
  virtual void force(const VectorX& q, VectorX& f) = 0;
  /// out.head = c_f·f(q) + M·a + C·v without the pieces (a, v already scaled; they may be longer).
  virtual void smooth_residual(const VectorX& q, const VectorX& a, const VectorX& v, double c_f,
                               VectorX& out) = 0;
  /// The smooth residual at the blended state w·q0 + (1 − w)·q1 with c_f = 1, in one pass (only
  /// when piecewise_linear(): f is then affine between piece changes).
  virtual void blended_smooth_residual(const VectorX& q0, const VectorX& q1, double w, const VectorX& a,
                                       const VectorX& v, VectorX& out) = 0;
  /// blended_smooth_residual between s0 and its predictor (positions q1, a₁ = a₀; v₁ from
  /// `predictor`) with weights αm, αf: the blends are evaluated inside the pass, entry by entry as
  /// InteractionProblem::step_residual's vectors (bitwise the same residual). Piecewise linear only.
  virtual void predicted_smooth_residual(const dynamics::State& s0, const VectorX& q1,
                                         const dynamics::Predictor& predictor, double alpha_m, double alpha_f,
                                         VectorX& out) = 0;
  /// True when predicted_smooth_residual_writing_q1 is provided (a batch's written-out blends).
  virtual bool writes_predicted_positions() const { return false; }
  /// predicted_smooth_residual that also writes the predictor's positions into q1's catenary
  /// entries (SecondOrderProblem::predicted_step_residual_writing_q1). Only when
  /// writes_predicted_positions().
  virtual void predicted_smooth_residual_writing_q1(const dynamics::State& /*s0*/, VectorX& /*q1*/,
                                                    const dynamics::Predictor& /*predictor*/, double /*alpha_m*/,
                                                    double /*alpha_f*/, VectorX& /*out*/) {
    throw std::logic_error("CatenaryFormulation: the predicted positions are not written by this formulation");
  }
  /// out += factor·(the pieces' force corrections at q); remembers the pieces' state if `remember`.
  virtual void add_pieces(const VectorX& q, double factor, VectorX& out, bool remember) = 0;
  /// True when f is affine in q between changes of the pieces: the step residual may then be
  /// evaluated at blended states and a step whose pieces do not change is solved exactly.
  virtual bool piecewise_linear() const = 0;
  /// True when the pieces at q are those last remembered.
  virtual bool pieces_unchanged(const VectorX& q) const = 0;
  /// The remembered pieces that change the stiffness (e.g. slack droppers), appended to `out`.
  virtual void active_pieces(std::vector<StiffnessPiece>& out) const = 0;
  /// Number of pieces (ids 0 … count − 1).
  virtual std::size_t piece_count() const = 0;
  /// c_K·K(q) + c_M·M on the system's pattern (values array), the pieces at their base state.
  virtual void stiffness_and_mass(const VectorX& q, double c_K, double c_M, std::vector<double>& values) = 0;
  /// True when the smooth residual's matrices are symmetric (symmetric storage and Cholesky).
  virtual bool symmetric() const = 0;

  /// Lets `pass` evaluate the fused residual passes (batched runs; null: evaluate them directly).
  void share_passes(FusedPass* pass) { pass_ = pass; }

  /// Mass matrix M (kg) on the system's pattern.
  const linalg::SparseMatrix& mass() const { return mass_; }
  /// Damping matrix C (N·s/m) on the system's pattern.
  const linalg::SparseMatrix& damping() const { return damping_; }

 protected:
  /// Keeps M and C.
  CatenaryFormulation(linalg::SparseMatrix mass, linalg::SparseMatrix damping)
      : mass_(std::move(mass)), damping_(std::move(damping)) {}
  /// out += M·a + C·v + K·d with `fused`, through the shared pass when there is one.
  void fused_pass(const FusedMatrices& fused, const VectorX& a, const VectorX& v, const VectorX& d, VectorX& out) {
    if (pass_)
      pass_->multiply_add(fused, a, v, d, out);
    else
      fused.multiply_add(a, v, d, out);
  }
  linalg::SparseMatrix mass_;     ///< M
  linalg::SparseMatrix damping_;  ///< C
  FusedPass* pass_ = nullptr;     ///< shared passes, when batched
};

/// The formulation of `system` with damping `damping` (system pattern), about the
/// shape-found state q_static; `held` marks the DOFs the solver does not move (fixed, or lateral
/// under the planar reduction) and `held_state` their values (empty: q_static). `precision` mixed
/// packs the linearised formulation's M and C in float (the nonlinear formulation rejects it).
std::unique_ptr<CatenaryFormulation> make_catenary_formulation(
    Formulation formulation, const assembly::System& system, linalg::SparseMatrix damping, const VectorX& q_static, const std::vector<char>& held,
    const VectorX& held_state, Precision precision = Precision::double_precision);

}  // namespace ancat::simulation
