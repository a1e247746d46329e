#pragma once
/// \file
/// Catenary + pantographs + moving penalty contact as one second-order system for the
/// integrator. Unknowns: the catenary DOFs, then each pantograph's mass displacements (from its
/// unloaded reference). The iteration matrix A₀ is block diagonal — the banded catenary matrix and
/// a small dense block per pantograph. The contact springs (and, in the linearised formulation,
/// the slack droppers) are rank-one changes of it, applied in the solve by the Woodbury identity
/// with the columns A₀⁻¹·e_j cached per factorisation (methods.md §3.2).

#include <limits>
#include <memory>
#include <unordered_map>
#include <vector>

#include <Eigen/Dense>

#include "ancat/assembly/system.hpp"
#include "ancat/contact/contact_wire.hpp"
#include "ancat/dynamics/second_order_problem.hpp"
#include "ancat/linalg/linear_solver.hpp"
#include "ancat/linalg/windowed_vector.hpp"
#include "ancat/pantograph/pantograph.hpp"
#include "ancat/simulation/fused_matrices.hpp"
#include "ancat/simulation/linear_droppers.hpp"
#include "ancat/simulation/pantograph_blocks.hpp"

namespace ancat::simulation {

/// How the catenary's internal force is evaluated.
enum class Formulation {
  nonlinear,   ///< full nonlinear ANCF model (the reference, as in the seed paper)
  linearised,  ///< wires, steady arms and supports linear about the shape-found state; droppers
               ///< piecewise linear (slack) and contact nonlinear: a step is one linear solve
               ///< unless a dropper or contact changes state in it (the fast path, methods.md §3.2)
};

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
  /// (default q_static) — the (x, z) reduction, exact for a line without stagger.
  InteractionProblem(const assembly::System& system, const contact::ContactWire& wire,
                     std::vector<PantographOnTrack> pantographs, linalg::SparseMatrix damping, double speed,
                     Formulation formulation = Formulation::nonlinear, const VectorX& q_static = VectorX(),
                     bool planar = false, const VectorX& held_state = VectorX());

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
  bool step_residual(const dynamics::State& s0, const dynamics::State& s1, double alpha_m, double alpha_f,
                     VectorX& out) override;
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
  Index moving_size() const { return static_cast<Index>(moving_.size()); }
  /// The pantographs.
  const std::vector<PantographOnTrack>& pantographs() const { return pantographs_; }

 private:
  /// Rank-one change d·u·uᵀ of the iteration matrix, with z = A₀⁻¹u as a sum of cached columns.
  struct RankOne {
    std::vector<std::pair<Index, double>> u;                          // nonzeros of u
    double d = 0.0;                                                   // weight (N/m, times c_K)
    std::vector<std::pair<const linalg::WindowedVector*, double>> z;  // z = Σ c·column
  };
  void add_pantograph_and_contact_forces(double t, const VectorX& q, double factor, VectorX& f);
  void solve_blocks(const VectorX& r, VectorX& dx) const;
  void build_moving_pattern();
  const linalg::WindowedVector& dof_column(Index dof) const;
  const linalg::WindowedVector& dropper_column(std::size_t d) const;
  std::vector<RankOne> active_changes() const;

  const assembly::System& system_;
  const contact::ContactWire& wire_;
  std::vector<PantographOnTrack> pantographs_;
  PantographBlocks blocks_;  // the pantographs' dense blocks (unknowns after the catenary's)
  linalg::SparseMatrix damping_;
  linalg::SparseMatrix mass_;
  linalg::SparseMatrix matrix_;
  FusedMatrices fused_;  // M, C (and K_lin) for the residual pass
  std::unique_ptr<linalg::LinearSolver> solver_;
  bool analyzed_ = false;
  // State of the pieces at the last residual evaluation (they select the rank-one changes).
  std::vector<contact::WirePoint> contact_point_;
  std::vector<char> in_contact_;
  std::vector<char> slack_;
  double stiffness_factor_ = 1.0;
  // Columns A₀⁻¹·e_j and A₀⁻¹·b_d of the current factorisation.
  struct CachedColumn {
    linalg::WindowedVector column;
    long used = 0;
  };
  mutable std::unordered_map<Index, CachedColumn> dof_columns_;
  mutable std::vector<std::unique_ptr<linalg::WindowedVector>> dropper_columns_;
  mutable long solves_ = 0;
  double speed_;
  Formulation formulation_;
  VectorX q_static_;                       // linearisation point
  linalg::SparseMatrix linear_stiffness_;  // K(q_s) with the droppers' taut axial stiffness only
  VectorX static_residual_;                // R(q_s)
  std::unique_ptr<LinearDroppers> droppers_;
  std::vector<char> held_;              // fixed, or lateral under `planar`
  std::vector<Index> held_list_;        // their indices
  std::vector<Index> moving_;           // the other catenary DOFs: the solver's unknowns
  linalg::SparseMatrix moving_matrix_;  // iteration matrix on the moving DOFs
  std::vector<int> to_moving_value_;    // value index in moving_matrix_ of each pattern entry, or −1
  mutable VectorX moving_rhs_, moving_solution_;
  Index catenary_size_;
  Index size_;
  VectorX catenary_q_, catenary_f_, blend_a_, blend_v_, blend_q_;
};

}  // namespace ancat::simulation
