#pragma once
/// \file
/// Rank-one changes of a factorised iteration matrix A₀, applied in the solve by the Woodbury
/// identity (methods.md §3.2):
///   (A₀ + U·D·Uᵀ)⁻¹r = y − Z·(D⁻¹ + UᵀZ)⁻¹·Uᵀy,  y = A₀⁻¹r,  Z = A₀⁻¹U.
/// The contact springs and the slack droppers are such changes; the columns A₀⁻¹·e_j (DOFs under
/// the pantographs) and A₀⁻¹·b_d (dropper directions) are cached per factorisation.

#include <functional>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

#include "ancat/core/types.hpp"
#include "ancat/linalg/windowed_vector.hpp"

namespace ancat::simulation {

/// A rank-one change d·u·uᵀ with z = A₀⁻¹u as a sum of cached columns.
struct RankOneChange {
  std::vector<std::pair<Index, double>> u;                          ///< nonzeros of u
  double d = 0.0;                                                   ///< weight (N/m, times c_K)
  std::vector<std::pair<const linalg::WindowedVector*, double>> z;  ///< z = Σ c·column
};

/// Cached columns of A₀⁻¹ and the Woodbury correction of a solve.
class WoodburyCoupling {
 public:
  /// dx = A₀⁻¹·r (full length, overwritten).
  using BaseSolve = std::function<void(const VectorX& r, VectorX& dx)>;
  /// dx[i] = A₀⁻¹·r[i] for several right-hand sides in one pass (bitwise BaseSolve's results).
  using BlockSolve = std::function<void(const std::vector<const VectorX*>& r, const std::vector<VectorX*>& dx)>;
  /// column = A₀⁻¹·b for b given by its nonzeros, on the window of its significant entries
  /// (CatenaryIterationMatrix::solve_local); false where there is none (then `BaseSolve` serves).
  using LocalSolve = std::function<bool(const std::vector<std::pair<Index, double>>& b, linalg::WindowedVector& column)>;
  /// For `size` unknowns and `pieces` piece directions, solving with `solve` (and `block` for
  /// prefetch(); empty: one by one), and with `local` first where given.
  WoodburyCoupling(Index size, std::size_t pieces, BaseSolve solve, BlockSolve block = {}, LocalSolve local = {});
  /// Forgets the columns (A₀ was factorised anew).
  void clear();
  /// A₀⁻¹·e_dof (least-recently-used cache of at most 48 columns).
  const linalg::WindowedVector& dof_column(Index dof) const;
  /// True when A₀⁻¹·e_dof is cached.
  bool has_dof_column(Index dof) const { return dof_columns_.count(dof) > 0; }
  /// Computes the columns A₀⁻¹·e_dof of `dofs` not yet cached in one block solve — the DOFs a
  /// pantograph is about to reach, so that their columns cost a fraction of single solves.
  void prefetch(const std::vector<Index>& dofs) const;
  /// A₀⁻¹·b of piece `id` with direction b (nonzeros).
  const linalg::WindowedVector& piece_column(std::size_t id, const std::vector<std::pair<Index, double>>& b) const;
  /// dx ← (A₀ + Σ d·u·uᵀ)⁻¹·r, given dx = A₀⁻¹·r.
  void correct(const std::vector<RankOneChange>& changes, VectorX& dx) const;

 private:
  struct CachedColumn {
    linalg::WindowedVector column;
    long used = 0;
  };
  void make_room(std::size_t count) const;  // evicts least-recently-used columns for `count` new ones
  bool solve_local(const std::vector<std::pair<Index, double>>& b, linalg::WindowedVector& column) const;
  Index size_;
  BaseSolve solve_;
  BlockSolve block_solve_;
  LocalSolve local_solve_;
  mutable std::unordered_map<Index, CachedColumn> dof_columns_;
  mutable std::vector<std::unique_ptr<linalg::WindowedVector>> piece_columns_;
  mutable long solves_ = 0;
};

}  // namespace ancat::simulation
