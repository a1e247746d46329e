#pragma once
/// \file
/// The pantographs' part of the interaction problem: each pantograph's lumped masses are a small
/// dense block (M_p, C_p, K_p) of the unknowns after the catenary's, factorised with the
/// iteration matrix's coefficients; its head column A_p⁻¹·e_head serves the contact spring's
/// rank-one change (methods.md §3.2).

#include <vector>

#include <Eigen/Dense>

#include "ancat/core/types.hpp"
#include "ancat/linalg/windowed_vector.hpp"
#include "ancat/pantograph/pantograph.hpp"

namespace ancat::simulation {

/// The dense blocks of the pantographs, placed one after the other from unknown `first`.
class PantographBlocks {
 public:
  /// Blocks of `specs`, the first one's unknowns starting at `first`.
  PantographBlocks(const std::vector<pantograph::PantographSpec>& specs, Index first);
  /// Number of pantographs.
  std::size_t count() const { return offsets_.size(); }
  /// Unknowns of all blocks.
  Index unknowns() const { return unknowns_; }
  /// First unknown of pantograph p (its head).
  Index offset(std::size_t p) const { return offsets_[p]; }
  /// Unknowns of pantograph p.
  int size(std::size_t p) const { return static_cast<int>(mass_[p].rows()); }
  /// f_p += factor·K_p·q_p (spring forces of pantograph p).
  void add_spring_force(std::size_t p, const VectorX& q, double factor, VectorX& f) const;
  /// out_p += c_a·(M_p·a_p) + c_v·(C_p·v_p) for every pantograph.
  void add_inertia(const VectorX& a, const VectorX& v, double c_a, double c_v, VectorX& out) const;
  /// out_p += M_p·a_p + C_p·v_p for every pantograph (blended vectors of a step residual).
  void add_inertia(const VectorX& a, const VectorX& v, VectorX& out) const;
  /// out_p = M_p·x_p.
  void mass_times(const VectorX& x, VectorX& out) const;
  /// out_p = C_p·x_p.
  void damping_times(const VectorX& x, VectorX& out) const;
  /// Factorises c_K·K_p + c_C·C_p + c_M·M_p of every block and its head column.
  void factorize(double c_K, double c_C, double c_M);
  /// dx_p = A_p⁻¹·r_p for every block.
  void solve(const VectorX& r, VectorX& dx) const;
  /// A_p⁻¹·e_head of the last factorisation, on the global unknowns.
  const linalg::WindowedVector& head_column(std::size_t p) const { return head_columns_[p]; }

 private:
  std::vector<Eigen::MatrixXd> mass_, stiffness_, damping_;
  std::vector<Eigen::PartialPivLU<Eigen::MatrixXd>> lu_;
  std::vector<linalg::WindowedVector> head_columns_;
  std::vector<Index> offsets_;
  Index unknowns_ = 0;
};

}  // namespace ancat::simulation
