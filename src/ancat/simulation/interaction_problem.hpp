#pragma once
/// \file
/// Catenary + pantographs + moving penalty contact as one second-order system for the
/// integrator. Unknowns: the catenary DOFs, then each pantograph's mass displacements (from its
/// unloaded reference). It composes parts with one job each: the catenary formulation (nonlinear
/// or linearised, catenary_formulation.hpp), the pantographs' dense blocks (pantograph_blocks.hpp),
/// the catenary's iteration matrix (iteration_matrix.hpp) and the Woodbury coupling of the contact
/// springs and slack droppers as rank-one changes of the block-diagonal A₀ (woodbury_coupling.hpp,
/// methods.md §3.2).

#include <limits>
#include <memory>
#include <vector>

#include "ancat/assembly/system.hpp"
#include "ancat/contact/contact_wire.hpp"
#include "ancat/dynamics/second_order_problem.hpp"
#include "ancat/pantograph/pantograph.hpp"
#include "ancat/simulation/catenary_formulation.hpp"
#include "ancat/simulation/iteration_matrix.hpp"
#include "ancat/simulation/pantograph_blocks.hpp"
#include "ancat/simulation/shared_iteration_matrix.hpp"
#include "ancat/simulation/woodbury_coupling.hpp"

namespace ancat::simulation {

/// A pantograph on the train.
struct PantographOnTrack {
  pantograph::PantographSpec spec;  ///< model
  double start_x_m = 0.0;           ///< contact position at t = 0 (m)
  double uplift_force_N = 0.0;      ///< static + aerodynamic force at the run speed (N)
  double reference_z_m = 0.0;       ///< height of the unloaded head reference (m)
  /// Contact position (m) from which the pantograph is lowered: its uplift force reverses to the
  /// same magnitude downward, linearly over kLoweringTime_s; +∞: never.
  double lower_at_m = std::numeric_limits<double>::infinity();
};

/// Duration of the uplift-force reversal when a pantograph is lowered (s).
inline constexpr double kLoweringTime_s = 0.2;

/// The coupled system.
class InteractionProblem final : public dynamics::SecondOrderProblem {
 public:
  /// `damping` on the system's pattern; speed in m/s; `q_static` the linearisation point. With
  /// `planar`, the lateral DOFs (y and y' of every node) are held at their values in `held_state`
  /// (default q_static) — the (x, z) reduction, exact for a line without stagger. `also_held`:
  /// further catenary DOFs held at their initial value (e.g. a tensioning device made a fixed end).
  InteractionProblem(const assembly::System& system, const contact::ContactWire& wire,
                     std::vector<PantographOnTrack> pantographs, linalg::SparseMatrix damping, double speed,
                     Formulation formulation = Formulation::nonlinear, const VectorX& q_static = VectorX(),
                     bool planar = false, const VectorX& held_state = VectorX(),
                     Precision precision = Precision::double_precision, const std::vector<Index>& also_held = {});

  /// Solves with the iteration matrix shared by a batch of runs (shared_iteration_matrix.hpp)
  /// whenever the step is the one it was factorised for; the member outlives the problem. Only
  /// piecewise-linear (linearised) formulations share: their A₀ does not depend on the state.
  void share_iteration_matrix(SharedIterationMatrix::Member* member) {
    member_ = member;
    catenary_->share_passes(member);
  }

  Index size() const override { return size_; }
  void force(double t, const VectorX& q, VectorX& f) override;
  void mass_times(const VectorX& x, VectorX& out) const override;
  void damping_times(const VectorX& x, VectorX& out) const override;
  /// One pass over the shared pattern of M, C (and the linear wire stiffness) for the catenary.
  void residual_terms(double t, const VectorX& q, const VectorX& a, const VectorX& v, double c_a, double c_v,
                      double c_f, VectorX& out) override;
  bool factorize(double t, const VectorX& q, double c_K, double c_C, double c_M) override;
  void solve(const VectorX& r, VectorX& dx) const override;
  void constrain(VectorX& x) const override;
  /// True: the catenary solve reads the moving rows of r only and leaves zero in the held rows of dx
  /// (all of them zeroed, or the held tail under a moving-first numbering); the pantograph blocks and
  /// the Woodbury columns have no held entries (interaction_solve.cpp).
  bool solve_keeps_constraints() const override { return true; }
  /// The held catenary DOFs that end the catenary's unknowns (all of the held ones under a
  /// moving-first numbering, dynamic_numbering.hpp).
  std::pair<Index, Index> held_block() const override { return {held_tail_begin_, catenary_size_}; }
  bool step_residual(const dynamics::State& s0, const dynamics::State& s1, double alpha_m, double alpha_f,
                     VectorX& out) override;
  bool predicted_step_residual(const dynamics::State& s0, const VectorX& q1, const dynamics::Predictor& predictor,
                               double alpha_m, double alpha_f, VectorX& out) override;
  bool predicted_step_residual_writing_q1(const dynamics::State& s0, VectorX& q1, const dynamics::Predictor& predictor,
                                          double alpha_m, double alpha_f, VectorX& out) override;
  bool correction_exact(double t, const VectorX& q) const override;

  /// Track position of pantograph p at time t (m).
  double contact_x(std::size_t p, double t) const { return pantographs_[p].start_x_m + speed_ * t; }
  /// Penetration δ = z_head − z_wire (m) of pantograph p.
  double penetration(std::size_t p, double t, const VectorX& q) const;
  /// Contact force k_s·δ⁺ (N) of pantograph p.
  double contact_force(std::size_t p, double t, const VectorX& q) const;
  /// Head height (m) of pantograph p.
  double head_height(std::size_t p, const VectorX& q) const;
  /// First unknown of pantograph p.
  Index pantograph_offset(std::size_t p) const { return blocks_.offset(p); }
  /// Number of catenary unknowns.
  Index catenary_size() const { return catenary_size_; }
  /// Number of catenary unknowns the solver works on (neither fixed nor held).
  Index moving_size() const { return matrix_.moving_size(); }
  /// The pantographs.
  const std::vector<PantographOnTrack>& pantographs() const { return pantographs_; }

 private:
  void add_pantograph_and_contact_forces(double t, const VectorX& q, double factor, VectorX& f);
  void add_pieces_at_both_ends(const dynamics::State& s0, double t1, const VectorX& q1, double alpha_f, VectorX& out);
  /// The pantographs' part of the predicted step residual, and the pieces and contact at both ends.
  void finish_predicted_residual(const dynamics::State& s0, const VectorX& q1, const dynamics::Predictor& predictor,
                                 double alpha_m, double alpha_f, VectorX& out);
  void solve_blocks(const VectorX& r, VectorX& dx) const;
  void solve_blocks_many(const std::vector<const VectorX*>& r, const std::vector<VectorX*>& dx) const;
  // A₀⁻¹·b on its window for b on catenary DOFs (false otherwise: the coupling solves in full).
  bool solve_local(const std::vector<std::pair<Index, double>>& b, linalg::WindowedVector& column) const;
  void prefetch_columns(std::size_t p) const;  // A₀⁻¹·e_j of the wire DOFs pantograph p will reach
  std::vector<RankOneChange> active_changes() const;

  const assembly::System& system_;
  const contact::ContactWire& wire_;
  std::vector<PantographOnTrack> pantographs_;
  double speed_;
  Index catenary_size_;
  std::vector<char> held_;        // fixed, or lateral under `planar`
  std::vector<Index> held_list_;  // their indices
  Index held_tail_begin_;         // the held DOFs from here to the catenary's end (held_tail_begin)
  std::unique_ptr<CatenaryFormulation> catenary_;
  linalg::FactorPrecision factor_precision_;  // of A₀'s factor (single under Precision::mixed)
  PantographBlocks blocks_;  // the pantographs' dense blocks (unknowns after the catenary's)
  Index size_;
  CatenaryIterationMatrix matrix_;          // this run's own A₀ (alone, or off the shared step)
  SharedIterationMatrix::Member* member_ = nullptr;  // batch membership, when sharing
  WoodburyCoupling coupling_;
  std::vector<double> stiffness_and_mass_;  // c_K·K + c_M·M of the last factorisation
  double stiffness_factor_ = 1.0;           // its c_K
  // Contact state at the last residual evaluation (it selects the rank-one changes).
  std::vector<contact::WirePoint> contact_point_;
  std::vector<double> contact_x_;  // their track positions (m)
  std::vector<char> in_contact_;
  VectorX catenary_f_, blend_a_, blend_v_, scaled_a_, scaled_v_;
  mutable std::vector<StiffnessPiece> pieces_;  // scratch of active_changes()
  mutable std::vector<double> block_;           // scratch of block solves
};

}  // namespace ancat::simulation
