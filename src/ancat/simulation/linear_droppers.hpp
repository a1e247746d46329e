#pragma once
/// \file
/// Droppers of the linearised formulation: tension-only axial springs along their direction at
/// the shape-found state q_s. With b = [−n_s, n_s] and the linear strain
///   ε_lin = ε_s + bᵀ·(e − e_s)/L0,
/// the force is N·b with N = EA·ε_lin when ε_lin > 0 and N = r·EA·ε_lin when slack (r the slack
/// stiffness ratio). The force is continuous and piecewise linear in q, so a step whose slack set
/// does not change is solved exactly by one linear solve (methods.md §3.2). The droppers'
/// geometric stiffness N_s/l·(I − n nᵀ) (a pendulum term of ~100 N/m) is left out, so that a slack
/// dropper carries no force at all.

#include <array>
#include <utility>
#include <vector>

#include "ancat/assembly/system.hpp"

namespace ancat::simulation {

/// The droppers of a system, linearised about q_s.
class LinearDroppers {
 public:
  /// Droppers of `system` about the state q_s.
  LinearDroppers(const assembly::System& system, const VectorX& q_static);

  /// Number of droppers.
  std::size_t size() const { return droppers_.size(); }
  /// Linear strain ε_lin of dropper d at q (dimensionless).
  double strain(std::size_t d, const VectorX& q) const;
  /// True when dropper d is slack at q (ε_lin ≤ 0).
  bool slack(std::size_t d, const VectorX& q) const { return strain(d, q) <= 0.0; }
  /// Adds the taut stiffness (EA/L0)·b bᵀ of every dropper to `matrix` (the system's pattern).
  void add_taut_stiffness(linalg::SparseMatrix& matrix) const;
  /// Adds factor·(r − 1)·EA·ε_lin·b for every slack dropper at q — the difference between the
  /// slack force and the taut linear force already in K·(q − q_s) — and sets slack[d] (N).
  void add_slack_corrections(const VectorX& q, double factor, VectorX& out, std::vector<char>& slack) const;
  /// Free entries (global DOF, value) of b of dropper d.
  const std::vector<std::pair<Index, double>>& direction(std::size_t d) const {
    return droppers_[d].direction;
  }
  /// (r − 1)·EA/L0 (N/m): the change of the stiffness along b when dropper d is slack.
  double slack_stiffness_change(std::size_t d) const { return droppers_[d].slack_change; }

 private:
  struct Dropper {
    std::array<Index, 6> dofs{};
    std::array<double, 6> b{};
    std::array<double, 6> q_static{};
    std::vector<std::pair<Index, double>> direction;  // free entries of b
    double strain_static = 0.0;
    double inverse_length = 0.0;   // 1/L0 (1/m)
    double axial_stiffness = 0.0;  // EA (N)
    double slack_ratio = 0.0;
    double slack_change = 0.0;
  };
  std::vector<Dropper> droppers_;
};

}  // namespace ancat::simulation
