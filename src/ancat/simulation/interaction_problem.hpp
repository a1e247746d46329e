#pragma once
/// \file
/// Catenary + pantographs + moving penalty contact as one second-order system for the
/// integrator. Unknowns: the catenary DOFs, then each pantograph's mass displacements (from its
/// unloaded reference). The iteration matrix is block diagonal — the banded catenary matrix and a
/// small dense block per pantograph; the contact coupling (k_s ≈ 5e4 N/m against inertia terms of
/// 1e8–1e9 N/m) is left to the modified-Newton iteration (methods.md §3.2).

#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "ancat/assembly/system.hpp"
#include "ancat/contact/contact_wire.hpp"
#include "ancat/dynamics/second_order_problem.hpp"
#include "ancat/linalg/linear_solver.hpp"
#include "ancat/pantograph/pantograph.hpp"

namespace ancat::simulation {

/// How the catenary's internal force is evaluated.
enum class Formulation {
  nonlinear,   ///< full nonlinear ANCF model (the reference, as in the seed paper)
  linearised,  ///< wires, steady arms and supports linear about the shape-found state; droppers
               ///< (slack) and contact stay nonlinear (the fast path, methods.md §3.2)
};

/// A pantograph on the train.
struct PantographOnTrack {
  pantograph::PantographSpec spec;  ///< model
  double start_x_m = 0.0;           ///< contact position at t = 0 (m)
  double uplift_force_N = 0.0;      ///< static + aerodynamic force at the run speed (N)
  double reference_z_m = 0.0;       ///< height of the unloaded head reference (m)
};

/// The coupled system.
class InteractionProblem final : public dynamics::SecondOrderProblem {
 public:
  /// `damping` on the system's pattern; speed in m/s; `q_static` the linearisation point.
  InteractionProblem(const assembly::System& system, const contact::ContactWire& wire,
                     std::vector<PantographOnTrack> pantographs, linalg::SparseMatrix damping, double speed,
                     Formulation formulation = Formulation::nonlinear, const VectorX& q_static = VectorX());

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

  /// Track position of pantograph p at time t (m).
  double contact_x(std::size_t p, double t) const { return pantographs_[p].start_x_m + speed_ * t; }
  /// Penetration δ = z_head − z_wire (m) of pantograph p.
  double penetration(std::size_t p, double t, const VectorX& q) const;
  /// Contact force k_s·δ⁺ (N) of pantograph p.
  double contact_force(std::size_t p, double t, const VectorX& q) const;
  /// Head height (m) of pantograph p.
  double head_height(std::size_t p, const VectorX& q) const;
  /// First unknown of pantograph p.
  Index pantograph_offset(std::size_t p) const { return offsets_[p]; }
  /// Number of catenary unknowns.
  Index catenary_size() const { return catenary_size_; }
  /// The pantographs.
  const std::vector<PantographOnTrack>& pantographs() const { return pantographs_; }

 private:
  const assembly::System& system_;
  const contact::ContactWire& wire_;
  std::vector<PantographOnTrack> pantographs_;
  linalg::SparseMatrix damping_;
  linalg::SparseMatrix mass_;
  linalg::SparseMatrix matrix_;
  std::unique_ptr<linalg::LinearSolver> solver_;
  bool analyzed_ = false;
  std::vector<Eigen::MatrixXd> panto_mass_, panto_stiffness_, panto_damping_;
  std::vector<Eigen::PartialPivLU<Eigen::MatrixXd>> panto_lu_;
  std::vector<Index> offsets_;
  // Contact coupling for the solve, cached by force(): the rank-one term c_K·k_s·u·uᵀ of each
  // pantograph in contact (u = S(ξ) on the wire's z DOFs, −1 on the head) enters the solve by the
  // Woodbury identity, with z = A₀⁻¹u recomputed when the contact point moves.
  void solve_blocks(const VectorX& r, VectorX& dx) const;
  void add_pantograph_and_contact_forces(double t, const VectorX& q, double factor, VectorX& f);
  struct Coupling {
    contact::WirePoint point;
    bool active = false;
    bool valid = false;  // z matches point and the current factorisation
    VectorX z;
  };
  mutable std::vector<Coupling> coupling_;
  double stiffness_factor_ = 1.0;
  double speed_;
  Formulation formulation_;
  VectorX q_static_;                     // linearisation point
  linalg::SparseMatrix wire_stiffness_;  // K(q_s) without the droppers
  VectorX linear_offset_;                // R(q_s) − f_droppers(q_s)
  Index catenary_size_;
  Index size_;
  VectorX catenary_q_, catenary_f_;
};

}  // namespace ancat::simulation
